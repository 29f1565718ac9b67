// The report's notes on where and why its protocol or data differ from the paper's, as typed
// values: one struct per kind of note with the numbers and ids it needs, computed by the analysis
// (build_report, explain_differences). report/vocabulary.h writes their English.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "report/non_finite_metric.h"
#include "report/study_aggregates.h"
#include "stats/bootstrap.h"
#include "stats/scores.h"

namespace codelevel::report {

// A study in the store whose definition does not parse, so its [report] explains is not read.
struct UnparsedStudyNote {
  std::string study;  // registered study name
  std::string error;  // the parser's one-line message
};

// A study declares it explains a cell this study lacks.
struct ExplainsMissingCellNote {
  std::string study;  // the declaring study
  std::string cell;   // the cell it names
};

// The paper's printed AAI/ACLI value differs from the one its own rounded means give (by >= 1).
struct MisprintedMetricNote {
  std::string env;          // task
  std::string metric;       // "aai" or "acli"
  double printed = 0.0;     // the paper's printed value [score]
  double recomputed = 0.0;  // from the paper's printed (rounded) means [score]
};

// The store's study was run with fewer agents, steps, tasks or algorithms than its file.
struct ReducedOverridesNote {
  std::string source;           // the study file
  int agents = 0;               // agents per cell as run (0: not fewer than the file)
  int file_agents = 0;          // agents per cell in the file
  std::int64_t steps = 0;       // env steps per agent as run (0: not fewer than the file)
  std::int64_t file_steps = 0;  // env steps per agent in the file
  bool fewer_envs = false;      // fewer tasks than the file
  bool fewer_algos = false;     // fewer algorithms than the file
};

// The study itself is declared reduced (fewer agents and/or steps than the paper).
struct ReducedStudyNote {};

// The paper does not state its per-agent score; the report's choice.
struct ScoreUnstatedNote {
  stats::Score score = stats::Score::final5;  // the score the tables use
};

// One score definition's agreement with the paper.
struct ScoreAgreement {
  stats::Score score = stats::Score::final5;  // the definition
  int consistent = 0;                         // cells whose CI overlaps the paper's
  int compared = 0;                           // cells compared
};

// The agreement with the paper by score definition, on the same agents.
struct ScoreAgreementNote {
  std::vector<ScoreAgreement> scores;  // definitions with a compared cell, in declared order
  bool differ = false;                 // the consistent counts are not all equal
};

// Some cells have fewer agents than the paper per estimate.
struct FewerAgentsNote {
  std::size_t agents = 0;    // the smallest number of agents behind a CI
  std::string paper_agents;  // the paper's agents per estimate, as stated (">= 80")
};

// Cells with a mean of 1 agent and no CI.
struct SingleAgentCellsNote {
  std::vector<std::string> cells;  // cell names, in summary order
};

// A cell left out of the comparisons (a diverged run stored as finished).
struct ExcludedCellNote {
  std::string cell;         // cell name
  CellExclusion exclusion;  // CellSummary::excluded
};

// No aggregates across tasks.
struct NoAggregatesNote {
  AggregateWhy reason;  // StudyAggregates::reason
};

// The CIs use another bootstrap method than the paper's percentile one.
struct CiMethodNote {
  stats::CiMethod method = stats::CiMethod::percentile;  // the report's method
};

// One distinct foreign run kind in a cell.
struct ForeignRun {
  std::string algo;         // runs.algo (its own name)
  std::string env;          // runs.env (its own task)
  std::string version;      // its numerics version ("foreign...")
  long long env_steps = 0;  // env steps of its last iteration (0: none)
};

// A cell holds runs another implementation trained.
struct ForeignRunsNote {
  std::string cell;              // cell name
  std::vector<ForeignRun> runs;  // one per agent (duplicates possible)
};

// A cell's agents ran more than one configuration.
struct MixedConfigsNote {
  std::string cell;         // cell name
  std::size_t configs = 0;  // distinct configuration hashes
};

// A cell's agents ran more than one numerics version.
struct MixedNumericsNote {
  std::string cell;                   // cell name
  std::vector<std::string> versions;  // distinct numerics versions, sorted
};

// A cell's finished agents without a score (no episode finished).
struct UnscoredAgentsNote {
  std::string cell;                           // cell name
  int agents = 0;                             // finished agents without a score
  stats::Score score = stats::Score::final5;  // the score they lack
};

// The store has runs of this study in cells its definition does not list.
struct ExtraCellsNote {
  std::vector<std::string> cells;  // stored cell names
};

// One note of a report.
using Note = std::variant<UnparsedStudyNote, ExplainsMissingCellNote, MisprintedMetricNote,
                          ReducedOverridesNote, ReducedStudyNote, ScoreUnstatedNote,
                          ScoreAgreementNote, FewerAgentsNote, SingleAgentCellsNote,
                          ExcludedCellNote, NoAggregatesNote, CiMethodNote, ForeignRunsNote,
                          MixedConfigsNote, MixedNumericsNote, UnscoredAgentsNote, ExtraCellsNote>;

}  // namespace codelevel::report
