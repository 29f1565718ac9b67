// rliable-style aggregates of a study across its tasks (stats/aggregates.h): per algorithm, the
// IQM and the mean of the normalised scores of all agents of all tasks with stratified
// bootstrap CIs, the performance profile (fraction of agents whose normalised score exceeds
// each threshold) with a stratified bootstrap band, and the probability of improvement for the
// paper's pairs (TRPO+ vs TRPO, PPO vs PPO-M, PPO-NoClip vs PPO-M) where both cells exist.
// Only cells without grid axes enter; an algorithm enters only if every task has >= 2 agents
// and no excluded cell. Normalised score = score / one(task): `one` is the paper's PPO mean on
// the task when the study has a paper table with it, otherwise the best algorithm mean of the
// study on that task (0 stays 0: a return of 0 maps to 0).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "report/stored_results.h"
#include "stats/bootstrap.h"
#include "stats/paper_reference.h"

namespace codelevel::report {

// The aggregates of one algorithm over the study's tasks.
struct AlgoAggregate {
  std::string algo;                   // algorithm id
  std::optional<stats::StatCi> iqm;   // IQM of normalised scores, tasks pooled
  std::optional<stats::StatCi> mean;  // mean of normalised scores, tasks pooled
  std::vector<double> profile;        // per threshold: fraction of agents above it
  std::vector<double> profile_lo;     // per threshold: lower end of the bootstrap band
  std::vector<double> profile_hi;     // per threshold: upper end of the bootstrap band
  int agents = 0;                     // agents over all tasks
  std::string reason;                 // why the aggregates are absent ("" if present)
};

// Probability of improvement of x over y, averaged over tasks.
struct ImprovementPair {
  std::string x;                     // algorithm id of X
  std::string y;                     // algorithm id of Y
  std::optional<stats::StatCi> poi;  // P(X > Y) with its CI (absent: see reason)
  std::string reason;                // why it is absent ("" if present)
};

// Every aggregate of a study.
struct StudyAggregates {
  std::vector<std::string> envs;        // tasks aggregated, study order
  std::vector<double> one;              // per task: the score that normalises to 1
  std::vector<std::string> one_source;  // per task: where `one` comes from
  std::vector<double> thresholds;       // performance-profile thresholds (normalised score)
  std::vector<AlgoAggregate> algos;     // per algorithm of the study, study order
  std::vector<ImprovementPair> pairs;   // the paper's pairs present in the study
  std::string reason;                   // why there are no aggregates at all ("" otherwise)
};

// The aggregates of `summaries` (of `study`); every bootstrap uses `params` with its own seed
// cell_seed(params.seed, "iqm/<algo>" | "mean/<algo>" | "profile/<algo>" | "poi/<x>/<y>").
StudyAggregates build_aggregates(const std::vector<CellSummary>& summaries, const Study& study,
                                 const std::optional<stats::PaperTable>& paper,
                                 const stats::BootstrapParams& params);

}  // namespace codelevel::report
