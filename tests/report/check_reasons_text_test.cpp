// The regression check's typed reasons, protocol differences and notes as report/vocabulary.h
// writes them: every CheckReason, OmnibusReason and ProtocolNoteKind against its sentence, for a
// check against the paper and one against a reference store.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "report/regression_check.h"
#include "report/vocabulary.h"

namespace codelevel::report {
namespace {

RegressionCheck paper_check() {
  RegressionCheck c;
  c.against = CheckReference::paper;
  c.reference_name = "Table 2";
  return c;
}

RegressionCheck store_check() {
  RegressionCheck c;
  c.against = CheckReference::store;
  c.reference_name = "ref.db";
  c.permutation = true;
  return c;
}

CheckWhy why(CheckReason kind) {
  CheckWhy w;
  w.kind = kind;
  return w;
}

TEST(CheckReasonsText, TheReferenceIsNamedByItsKind) {
  EXPECT_EQ(check_reference_text(paper_check()), "the paper (Table 2)");
  EXPECT_EQ(check_reference_text(store_check()), "reference store ref.db");
  EXPECT_EQ(check_reference_short_text(paper_check()), "paper");
  EXPECT_EQ(check_reference_short_text(store_check()), "reference");
  EXPECT_EQ(check_outcome_text(CheckOutcome::regression), "REGRESSION");
  EXPECT_EQ(check_outcome_text(CheckOutcome::inconclusive), "INCONCLUSIVE");
  EXPECT_EQ(check_outcome_text(CheckOutcome::consistent), "consistent");
}

TEST(CheckReasonsText, OurSideAlone) {
  const RegressionCheck c = paper_check();
  EXPECT_EQ(check_reason_text(c, why(CheckReason::none)), "");
  CheckWhy w = why(CheckReason::diverged);
  w.excluded.runs = {{"r2", 2, {NonFiniteSeries::mean_return, "", NAN, 4}}};
  EXPECT_EQ(check_reason_text(c, w),
            "diverged: run r2 (replicate 2) has mean_return = NaN at iteration 4");
  w = why(CheckReason::diverged_failed);
  w.agents = 1;
  w.replicates = {3};
  w.failures = {"non-finite policy_loss (nan) at iteration 7"};
  EXPECT_EQ(check_reason_text(c, w),
            "diverged: 1 failed run (replicate 3): non-finite policy_loss (nan) at iteration 7");
  w.agents = 2;
  w.replicates = {0, 1};
  w.failures = {"non-finite a (inf) at iteration 1", "non-finite b (nan) at iteration 2"};
  EXPECT_EQ(check_reason_text(c, w),
            "diverged: 2 failed runs (replicates 0, 1): non-finite a (inf) at iteration 1, "
            "non-finite b (nan) at iteration 2");
  w = why(CheckReason::all_failed);
  w.agents = 4;
  w.failures = {"", "killed"};
  EXPECT_EQ(check_reason_text(c, w), "no finished agent, 4 failed (no reason recorded; killed)");
  w = why(CheckReason::none_finished);
  w.agents = 3;
  EXPECT_EQ(check_reason_text(c, w), "no finished agent yet (3 pending or running)");
  EXPECT_EQ(check_reason_text(c, why(CheckReason::no_runs)), "no runs in the store");
  w = why(CheckReason::too_few_scores);
  w.agents = 1;
  EXPECT_EQ(check_reason_text(c, w), "fewer than 2 agents with a score (1)");
}

TEST(CheckReasonsText, NotComparable) {
  RegressionCheck paper = paper_check();
  EXPECT_EQ(check_reason_text(paper, why(CheckReason::no_paper_value)),
            "the paper has no value for this cell");
  paper.protocol_differences.push_back({204800, 1000000});
  EXPECT_EQ(check_reason_text(paper, why(CheckReason::protocol_differs)),
            "not comparable: budget 204800 env steps per agent, the paper's 1000000");
  const RegressionCheck store = store_check();
  EXPECT_EQ(check_reason_text(store, why(CheckReason::no_reference_agents)),
            "the reference store has no agents in this cell");
  CheckWhy w = why(CheckReason::reference_excluded);
  w.excluded.runs = {{"r0", 0, {NonFiniteSeries::episode_return, "", INFINITY, 1}}};
  EXPECT_EQ(
      check_reason_text(store, w),
      "the reference cell is excluded: run r0 (replicate 0) has episode return = +infinity in "
      "the 1th-last episode");
  w = why(CheckReason::configuration_differs);
  w.ours_hashes = {"aa", "bb"};
  w.reference_hashes = {"cc"};
  EXPECT_EQ(check_reason_text(store, w),
            "not comparable: the configuration differs (config hash aa, bb here, cc in the "
            "reference)");
  w = why(CheckReason::too_few_reference);
  w.agents = 1;
  EXPECT_EQ(check_reason_text(store, w), "the reference cell has fewer than 2 agents (1)");
  w.agents = 0;
  w.left_out = 32;
  EXPECT_EQ(check_reason_text(store, w),
            "the reference cell has fewer than 2 agents (0) besides the 32 with our runs or their "
            "seeds");
}

TEST(CheckReasonsText, ComparedCells) {
  const RegressionCheck c = store_check();
  CheckWhy w = why(CheckReason::beyond_tolerance);
  w.lower = true;
  EXPECT_EQ(check_reason_text(c, w),
            "ours lower, and the CI of the difference is not within the tolerance");
  w.lower = false;
  EXPECT_EQ(check_reason_text(c, w),
            "ours higher, and the CI of the difference is not within the tolerance");
  EXPECT_EQ(check_reason_text(c, why(CheckReason::within_tolerance)),
            "no difference beyond the tolerance, adequately powered");
  EXPECT_EQ(check_reason_text(c, why(CheckReason::underpowered)),
            "underpowered: these agents cannot detect the tolerance with 80% power");
  EXPECT_EQ(check_reason_text(c, why(CheckReason::none_detected)),
            "no difference beyond the tolerance detected");
}

TEST(CheckReasonsText, AllCellsTogether) {
  OmnibusCheck o;
  o.reason = OmnibusReason::no_spread;
  EXPECT_EQ(omnibus_reason_text(o), "no cell has a spread of scores to test");
  o.reason = OmnibusReason::beyond_tolerance;
  o.lower = true;
  EXPECT_EQ(omnibus_reason_text(o),
            "ours lower in all cells together, and the CI of the common shift is not within the "
            "tolerance");
  o.lower = false;
  EXPECT_EQ(omnibus_reason_text(o).rfind("ours higher in all cells together", 0), 0u);
  o.reason = OmnibusReason::within_tolerance;
  EXPECT_EQ(omnibus_reason_text(o), "no common shift beyond the tolerance, adequately powered");
  o.reason = OmnibusReason::underpowered;
  EXPECT_EQ(omnibus_reason_text(o),
            "underpowered: these agents cannot detect every cell shifted by the tolerance with 80% "
            "power");
}

TEST(CheckReasonsText, ProtocolDifferencesAndNotesNameTheirReference) {
  const RegressionCheck paper = paper_check();
  const RegressionCheck store = store_check();
  EXPECT_EQ(protocol_difference_text(store, {204800, 102400}),
            "budget 204800 env steps per agent, the reference's 102400");
  EXPECT_EQ(protocol_difference_text(paper, {204800, 1000000}),
            "budget 204800 env steps per agent, the paper's 1000000");
  EXPECT_EQ(protocol_note_text(paper, {.kind = ProtocolNoteKind::budget_unstated}),
            "the paper table states no budget, so it is not compared");
  const ProtocolNote missing{.kind = ProtocolNoteKind::envs_missing, .envs = {"A-v2", "B-v2"}};
  EXPECT_EQ(protocol_note_text(paper, missing), "task set: the paper table has no A-v2, B-v2");
  EXPECT_EQ(protocol_note_text(store, missing), "task set: the reference has no A-v2, B-v2");
  const ProtocolNote extra{.kind = ProtocolNoteKind::envs_extra, .envs = {"Humanoid-v2"}};
  EXPECT_EQ(protocol_note_text(paper, extra),
            "task set: the paper also reports Humanoid-v2, which this study does not run");
  EXPECT_EQ(protocol_note_text(store, extra), "task set: the reference also runs Humanoid-v2");
  EXPECT_EQ(protocol_note_text(paper, {.kind = ProtocolNoteKind::score_unstated}),
            "score: the paper does not state its per-agent score");
  EXPECT_EQ(protocol_note_text(store, {.kind = ProtocolNoteKind::score_differs,
                                       .score = "final5",
                                       .reference_score = "max"}),
            "score: the reference study's default is max, this study's final5; both sides are "
            "scored alike from their stored curves");
  EXPECT_EQ(protocol_note_text(store, {.kind = ProtocolNoteKind::foreign_runs, .cell = "ppo/H"}),
            "ppo/H: runs of another implementation, compared with the reference's runs of this "
            "cell at the same budget; their configuration is their own, and \"ours\" below means "
            "these runs");
}

}  // namespace
}  // namespace codelevel::report

namespace codelevel::report {
namespace {

TEST(CheckSummaryText, EachExitStatusHasItsLine) {
  CheckTally t;
  t.cells = 10;
  EXPECT_EQ(check_summary_text(t), "check: OK, 10 cells consistent and adequately powered\n");
  t.status = 1;
  t.regressions = 2;
  t.inconclusive = 1;
  t.omnibus_regression = true;
  EXPECT_EQ(check_summary_text(t),
            "check: REGRESSION, 2 of 10 cells inconsistent beyond the tolerance, and all cells "
            "together, 1 inconclusive\n");
  t = CheckTally{.status = 4, .cells = 12, .references = 2, .inconclusive = 3};
  EXPECT_EQ(check_summary_text(t),
            "check: INCONCLUSIVE, nothing inconsistent but 3 of 12 cell checks against 2 "
            "references inconclusive (underpowered or not comparable)\n");
  t = CheckTally{.status = 5, .cells = 10, .other_configuration = 4};
  EXPECT_EQ(check_summary_text(t),
            "check: OTHER CONFIGURATION, 4 of 10 cells run another configuration than the "
            "reference (not compared); nothing else inconsistent\n");
  // Inconclusive only because all cells together are underpowered: no "0 of 1 inconclusive".
  t = CheckTally{.status = 4, .cells = 1, .omnibus_underpowered = true};
  EXPECT_EQ(check_summary_text(t),
            "check: INCONCLUSIVE, 1 cells consistent one by one, but all cells together "
            "underpowered for the tolerance\n");
}

}  // namespace
}  // namespace codelevel::report
