// Registered hypotheses tested on agents trained after they were registered (a confirmatory test
// of a pattern noticed in earlier agents; report/hypothesis_declaration.h declares them).
//
// Per cell of a hypothesis, its finished agents split by replicate into those that suggested it
// (replicates before held_out_from), the held-out agents (held_out_from .. held_out_from +
// held_out_agents - 1) and later ones. The test uses the held-out agents only, once every cell
// has all of them with a score: per cell, Welch's comparison of their mean with the paper's mean
// (its standard error from the paper's CI and stated agent count, as the regression check does)
// and its one-sided p in the declared direction (stats/combined_evidence.h); per hypothesis,
// Stouffer's combination of its cells' p. A contrast hypothesis (test = "contrast") is instead
// tested on the difference of its two cells' held-out means against the paper's difference of
// the same cells (Welch with the four arms, stats::contrast_arm): that one-sided p is its
// combined p; its cells are shown beside it. The hypotheses with the same declared `family` are one
// family: once all of them are testable, each combined p is Holm-adjusted over the family (stats/
// multiple_testing.h) and a hypothesis is confirmed if its adjusted p < alpha. The other agents
// are shown beside the test, never in it. A held-out agent that failed (or finished without a
// finite score) makes its hypothesis not testable: the registration fixed its agents, and neither
// waiting nor replacing them would be the registered test.
#pragma once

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

// Where a hypothesis stands.
enum class HypothesisStatus {
  pending,         // some cell lacks held-out agents, or another of the family is pending
  confirmed,       // Holm-adjusted combined p < alpha
  not_confirmed,   // tested: adjusted p >= alpha
  not_comparable,  // the study's budget differs from the paper's
  not_testable     // a held-out agent failed or has no finite score: the registered test
                   // cannot run; it leaves its family (the others are adjusted without it)
};

// One hypothesis and its test.
struct HypothesisResult {
  HypothesisDeclaration declaration;
  std::vector<HypothesisCell> cells;           // in declared order
  std::optional<HypothesisContrast> contrast;  // a contrast hypothesis's difference
  // Present once every cell has all its held-out agents (and the budget is the paper's).
  std::optional<stats::StoufferResult> combined;
  std::optional<double> adjusted_p;  // Holm over the family, once all of it has `combined`
  int family = 0;                    // hypotheses in its family
  double alpha = 0.05;               // family-wise level
  HypothesisStatus status = HypothesisStatus::pending;
  std::string reason;  // why pending or not comparable ("" otherwise)
  // Mean over cells of (group mean / paper mean - 1), when every cell has the group (for a
  // contrast: (its difference - the paper's) / |the paper's|): the direction and size of the
  // pattern among the agents that suggested it and the held-out ones.
  std::optional<double> suggested_relative;
  std::optional<double> held_out_relative;
};

// The name of a status as the report prints it ("confirmed", "not confirmed", ...).
const char* hypothesis_status_name(HypothesisStatus status);

// Tests every declared hypothesis of `results` on its held-out agents against `paper`, at
// family-wise level `alpha`; a study budget unlike paper.steps makes every hypothesis not
// comparable. Throws InputError naming the study if a cell has no paper value.
std::vector<HypothesisResult> test_hypotheses(const StudyResults& results,
                                              const std::vector<HypothesisDeclaration>& declared,
                                              const stats::PaperTable& paper, double alpha);

}  // namespace codelevel::report
