// Registered hypotheses tested on agents trained after they were registered (a confirmatory test
// of a pattern noticed in earlier agents; report/hypothesis_declaration.h declares them).
//
// Per cell of a hypothesis, its finished agents split by replicate into those that suggested it
// (replicates before held_out_from), the held-out agents (held_out_from .. held_out_from +
// held_out_agents - 1) and later ones. The test uses the held-out agents only, once every cell
// has all of them with a score: per cell, Welch's comparison of their mean with the paper's mean
// (its standard error from the paper's CI and stated agent count, as the regression check does)
// and its one-sided p in the declared direction (stats/combined_evidence.h). Per hypothesis of
// several cells: the statement holds only if it holds in each cell, so its p is the largest of
// its cells' p (the intersection-union test), unless the registration declared Stouffer's
// combination (combine = "stouffer"). A contrast hypothesis (test = "contrast") is instead
// tested on the difference of its two cells' held-out means against the paper's difference of
// the same cells (Welch with the four arms, stats::contrast_arm): that one-sided p is its p; its
// cells are shown beside it.
//
// Families: the study's hypotheses are one family, Holm-adjusted together (stats/
// multiple_testing.h; valid whatever the dependence between them, e.g. shared held-out agents).
// A hypothesis's declared `family` separates it only if the registration shows it was made
// before any held-out agent of it, or of a hypothesis not registered after it, was started:
// its registered_at is earlier than every such agent's started_at in the store. Without a
// registered_at, with such an agent started earlier, or with one whose start the store does not
// record, the declaration is not honoured and the hypothesis joins the study's family (the result
// says why). Once all of a family is testable, each p is Holm-adjusted over it and a hypothesis is
// confirmed if its adjusted p < the family's level: its registrations' alpha (the smallest, if a
// family joined the study's with another), never the report's --confidence. The other agents are
// shown beside the test, never in it. A held-out agent that failed (or finished without a finite
// score), or that the store shows started before the registration, makes its hypothesis not
// testable: the registration fixed its agents, and neither waiting nor replacing them would be
// the registered test.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/hypothesis_declaration.h"
#include "report/stored_results.h"
#include "stats/combined_evidence.h"
#include "stats/paper_reference.h"
#include "stats/power.h"

namespace codelevel::report {

// The scored agents of one group of replicates in one cell.
struct AgentGroup {
  int n = 0;                   // agents with a finite score
  std::optional<double> mean;  // their mean score (absent if n = 0), score units
};

// When one started run of the study was first started, as the store records it
// (runs.started_at; run_starts reads them from a loaded study).
struct RunStart {
  std::string cell;        // "<algo>/<env>"
  int replicate = 0;       // agent index within the cell
  std::string started_at;  // UTC "YYYY-MM-DDTHH:MM:SSZ"; "" if the store has no time for it
};

// One cell of a hypothesis.
struct HypothesisCell {
  std::string cell;                       // "<algo>/<env>"
  stats::PaperCell paper;                 // the paper's value
  AgentGroup suggested;                   // replicates before held_out_from
  AgentGroup held_out;                    // the test's replicates
  AgentGroup later;                       // replicates from held_out_from + held_out_agents on
  std::optional<stats::WelchPower> test;  // held-out agents vs the paper (when testable)
  std::optional<double> p;  // one-sided p in the declared direction (for the second cell of a
                            // contrast, the opposite one: the direction it moves the difference)
};

// The difference cells[0] - cells[1] of a contrast hypothesis, per group of agents.
struct HypothesisContrast {
  std::string label;                      // "PPO - PPO-M Walker2d-v2"
  double paper = 0.0;                     // the paper's difference of the two means, score units
  std::optional<double> suggested;        // ours among the agents that suggested it (both cells)
  std::optional<double> held_out;         // ours among the held-out agents
  std::optional<double> later;            // ours among later agents
  std::optional<stats::WelchPower> test;  // held-out difference vs the paper's (when testable)
  std::optional<double> p;                // one-sided p in the declared direction
};

// A hypothesis's one-sided p before adjustment, and how it came from its cells.
struct HypothesisEvidence {
  double p = 0.0;  // one-sided p of the hypothesis
  int k = 0;       // one-sided p it is made of: its cells (1 for a contrast)
  CellCombination combine = CellCombination::all;  // how (for a cells test)
  double stouffer_z = 0.0;  // Stouffer's Z, for combine = stouffer (0 otherwise)
};

// Where a hypothesis stands.
enum class HypothesisStatus {
  pending,         // some cell lacks held-out agents, or another of the family is pending
  confirmed,       // Holm-adjusted p < the family's level
  not_confirmed,   // tested: adjusted p >= alpha
  not_comparable,  // the study's budget differs from the paper's
  not_testable     // a held-out agent failed, has no finite score or started before the
                   // registration: the registered test cannot run; it leaves its family (the
                   // others are adjusted without it)
};

// Why a hypothesis's declared family is not honoured.
enum class FamilyNoteKind {
  none,              // no family declared, or it is honoured
  no_registered_at,  // the registration has no registered_at
  started_before,    // a held-out agent started before the registration
  unknown_starts,    // some trained held-out agents have no start time on record
};

// Why its declared family is not honoured, with the agent or count that decides it.
struct FamilyNote {
  FamilyNoteKind kind = FamilyNoteKind::none;
  std::string family;         // the declared family
  std::string registered_at;  // its registration time (UTC, as declared)
  std::string cell;           // started_before: the earliest held-out agent's cell
  int replicate = 0;          // started_before: its replicate
  std::string started_at;     // started_before: its start (UTC, as stored)
  int unknown = 0;            // unknown_starts: trained held-out agents without a start time
};

// Why a hypothesis is pending, not comparable or not testable.
enum class HypothesisReason {
  none,                // tested (or no reason)
  budget_differs,      // the study's env-step budget is not the paper's
  agents_lost,         // held-out agents failed or have no finite score
  started_before,      // a held-out agent started before the registration
  waiting_for_agents,  // cells still lack held-out agents
  waiting_for_family,  // tested, but its family waits for another hypothesis's agents
};

// A held-out agent that cannot enter the test.
struct LostAgent {
  std::string cell;     // "algo/env"
  int replicate = 0;    // its replicate
  bool failed = false;  // true: its run failed; false: finished without a finite score
};

// A cell still waiting for held-out agents.
struct ShortCell {
  std::string cell;  // "algo/env"
  int has = 0;       // held-out agents with a score
  int needs = 0;     // held-out agents registered
};

// The numbers behind a HypothesisReason.
struct HypothesisWhy {
  HypothesisReason kind = HypothesisReason::none;
  std::int64_t study_steps = 0;        // budget_differs: the study's env steps per agent
  std::int64_t paper_steps = 0;        // budget_differs: the paper's
  int from = 0;                        // held-out replicates from (inclusive)
  int to = 0;                          // held-out replicates to (exclusive)
  std::vector<LostAgent> lost;         // agents_lost
  std::string cell;                    // started_before: the agent's cell
  int replicate = 0;                   // started_before: its replicate
  std::string started_at;              // started_before: its start (UTC, as stored)
  std::string registered_at;           // started_before: the registration time
  std::vector<ShortCell> short_cells;  // waiting_for_agents
};

// One hypothesis and its test.
struct HypothesisResult {
  HypothesisDeclaration declaration;
  std::vector<HypothesisCell> cells;           // in declared order
  std::optional<HypothesisContrast> contrast;  // a contrast hypothesis's difference
  // Present once every cell has all its held-out agents (and the budget is the paper's).
  std::optional<HypothesisEvidence> combined;
  std::optional<double> adjusted_p;  // Holm over the family, once all of it has `combined`
  int family = 0;                    // hypotheses in its family
  std::string family_name;           // its declared family if honoured, "" (the study's) if not
  FamilyNote family_note;            // why its declared family is not honoured (kind none: it is)
  double alpha = 0.05;               // family-wise level: its family's registered alpha
  HypothesisStatus status = HypothesisStatus::pending;
  HypothesisWhy reason;  // why pending, not comparable or not testable (kind none otherwise)
  // Mean over cells of (group mean / paper mean - 1), when every cell has the group (for a
  // contrast: (its difference - the paper's) / |the paper's|): the direction and size of the
  // pattern among the agents that suggested it and the held-out ones.
  std::optional<double> suggested_relative;
  std::optional<double> held_out_relative;
};

// The name of a status as the report prints it ("confirmed", "not confirmed", ...).
const char* hypothesis_status_name(HypothesisStatus status);

// Tests every declared hypothesis of `results` on its held-out agents against `paper`, each
// family at its registered level; `starts` holds the store's start time of the study's started
// runs (run_starts; a finished or failed agent absent from it counts as started at an unknown
// time; of two runs of one agent, the earlier start, unknown if either is). A study budget unlike
// paper.steps makes every hypothesis not comparable. Throws InputError naming the study if a cell
// has no paper value.
std::vector<HypothesisResult> test_hypotheses(const StudyResults& results,
                                              const std::vector<HypothesisDeclaration>& declared,
                                              const stats::PaperTable& paper,
                                              const std::vector<RunStart>& starts);

// The start of every run of `results`' grid-free cells that was started, as the store recorded
// it: each run with a started_at, and each running, finished or failed run without one (started
// at a time the store does not know, ""); a pending run with no started_at was never started.
std::vector<RunStart> run_starts(const StudyResults& results);

}  // namespace codelevel::report
