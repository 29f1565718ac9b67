// The check against a reference store, built in process: the reference arm without our runs'
// seeds, a diverged (failed) run as a regression, the per-cell permutation test, and all cells
// together (the omnibus), which answers for a shift of every cell and carries the power the
// check's consistent verdict needs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "report/regression_check.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "report/vocabulary.h"
#include "results/study_results.h"
#include "synthetic_store.h"

namespace codelevel::report {
namespace {

using testing::SyntheticRun;
using testing::SyntheticStore;

const char* const kAlgos[] = {"ppo", "ppo-noclip", "trpo"};
const char* const kEnvs[] = {"Hopper-v2", "Walker2d-v2"};

// A study of 3 algorithms on 2 tasks (6 cells), 4 agents, tolerance 15%, no paper table.
std::string study_toml() {
  return R"(name = "refcheck"
description = "Synthetic reference check"
reduced = true
score = "final5"
agents = 4
steps = 20480
envs = ["Hopper-v2", "Walker2d-v2"]
algos = ["ppo", "ppo-noclip", "trpo"]
[tolerance]
relative = 0.15
)";
}

// The cell's center score.
double center(const std::string& algo, const std::string& env) {
  const double base = algo == "ppo" ? 1000.0 : algo == "ppo-noclip" ? 1600.0 : 800.0;
  return env == "Walker2d-v2" ? base / 2.0 : base;
}

// Evenly spaced in [-1, 1]: the r-th of n.
double z(int r, int n) { return n > 1 ? -1.0 + 2.0 * r / (n - 1) : 0.0; }

// One finished agent of study refcheck with final5 score `score` (a flat curve).
SyntheticRun agent(const std::string& algo, const std::string& env, int replicate, long long seed,
                   double score) {
  SyntheticRun run;
  run.study = "refcheck";
  run.cell = algo + "/" + env;
  run.algo = algo;
  run.env = env;
  run.replicate = replicate;
  run.seed = seed;
  run.run_id = "r-" + run.cell + "-" + std::to_string(seed);
  run.mean_returns = std::vector<double>(10, score);
  for (int e = 0; e < 20; ++e) run.episodes.push_back(score);
  return run;
}

// A store of `agents` agents per cell, seeds seed_base + r, scores
// factor(algo, env) x center x (1 + spread z(r, agents)); `extra` adds runs.
std::string make_store(const std::string& path, int agents, double spread, long long seed_base,
                       const std::function<double(const std::string&, const std::string&)>& factor,
                       const std::function<void(SyntheticStore&)>& extra = nullptr) {
  SyntheticStore st(path);
  st.add_study("refcheck", study_toml());
  for (const char* algo : kAlgos) {
    for (const char* env : kEnvs) {
      for (int r = 0; r < agents; ++r) {
        const double f = factor ? factor(algo, env) : 1.0;
        st.add_run(agent(algo, env, r, seed_base + r,
                         f * center(algo, env) * (1.0 + spread * z(r, agents))));
      }
    }
  }
  if (extra) extra(st);
  return path;
}

// Our store and the reference store checked (both must outlive the report).
struct Checked {
  StudyResults ours, reference;
  StudyReport report;
  const RegressionCheck& check() const { return *report.reference_check; }
  const CellCheck& cell(const std::string& name) const {
    for (const CellCheck& c : check().cells) {
      if (c.cell == name) return c;
    }
    throw std::runtime_error("no check of " + name);
  }
};

std::unique_ptr<Checked> check(const std::string& dir, const std::string& ours,
                               const std::string& reference) {
  auto c = std::make_unique<Checked>();
  c->ours = load_study_results(ours, dir + "/refcheck.toml");
  c->reference = load_study_results(reference, dir + "/refcheck.toml");
  ReportOptions opt;
  opt.reference = &c->reference;
  opt.reference_label = "ref.db";
  c->report = build_report(c->ours, opt);
  return c;
}

std::string setup(const std::string& tag) {
  const std::string dir = testing::temp_dir(tag);
  testing::write_text(dir + "/refcheck.toml", study_toml());
  return dir;
}

TEST(ReferenceCheck, TheReferenceArmLeavesOutOurRunsAndTheirSeeds) {
  const std::string dir = setup("refcheck-seeds");
  // The reference: 12 agents, seeds 1000..1011, scores center x (1 + 0.2 z). Ours: its replicates
  // 0..3 (the same seeds), as a build with the reference's numerics would train them.
  const std::string ref = make_store(dir + "/ref.db", 12, 0.2, 1000, nullptr);
  const std::string ours = dir + "/ours.db";
  {
    SyntheticStore st(ours);
    st.add_study("refcheck", study_toml());
    for (const char* algo : kAlgos) {
      for (const char* env : kEnvs) {
        for (int r = 0; r < 4; ++r) {
          st.add_run(agent(algo, env, r, 1000 + r, center(algo, env) * (1.0 + 0.2 * z(r, 12))));
        }
      }
    }
  }
  const auto c = check(dir, ours, ref);
  const CellCheck& p = c->cell("ppo/Hopper-v2");
  ASSERT_TRUE(p.permutation.has_value());
  EXPECT_EQ(p.permutation->reference_left_out, 4);
  EXPECT_EQ(p.permutation->test.n_a, 4);
  EXPECT_EQ(p.permutation->test.n_b, 8);
  // Reference replicates 4..11: 1000 (1 + 0.2 (-1 + 2r/11)), mean at r = 7.5: 1000 (1 + 0.2 x
  // 4/11); ours r = 0..3, mean at r = 1.5: 1000 (1 + 0.2 x (-8/11)).
  EXPECT_NEAR(p.reference_mean, 1000.0 * (1.0 + 0.2 * 4.0 / 11.0), 1e-9);
  EXPECT_NEAR(p.ours_mean, 1000.0 * (1.0 - 0.2 * 8.0 / 11.0), 1e-9);
  EXPECT_NEAR(p.permutation->test.diff, -1000.0 * 0.2 * 12.0 / 11.0, 1e-9);
  EXPECT_NE(check_cell_line(c->check(), p)
                .find("(8 agents; 4 with our runs or their seeds left "
                      "out)"),
            std::string::npos)
      << check_cell_line(c->check(), p);
}

TEST(ReferenceCheck, AFailedRunThatDivergedIsARegressionOtherFailuresAreNot) {
  const std::string dir = setup("refcheck-diverged");
  const std::string ref = make_store(dir + "/ref.db", 12, 0.2, 5000, nullptr);
  const std::string ours =
      make_store(dir + "/ours.db", 4, 0.2, 1000, nullptr, [](SyntheticStore& st) {
        SyntheticRun diverged = agent("ppo-noclip", "Walker2d-v2", 4, 1004, 800.0);
        diverged.status = "failed";
        diverged.failure_reason = "non-finite mean_return (inf) at iteration 3";
        diverged.mean_returns.resize(3);
        st.add_run(diverged);
        SyntheticRun stuck = agent("ppo", "Walker2d-v2", 4, 1004, 500.0);
        stuck.status = "failed";
        stuck.failure_reason = "cannot resume run x: checkpoint seal mismatch";
        st.add_run(stuck);
      });
  const auto c = check(dir, ours, ref);
  const CellCheck& d = c->cell("ppo-noclip/Walker2d-v2");
  EXPECT_EQ(d.outcome, CheckOutcome::regression);
  EXPECT_EQ(d.reason.kind, CheckReason::diverged_failed);
  EXPECT_EQ(d.reason.agents, 1);
  EXPECT_EQ(d.reason.replicates, std::vector<int>{4});
  EXPECT_EQ(check_reason_text(*c->report.reference_check, d.reason),
            "diverged: 1 failed run (replicate 4): non-finite mean_return (inf) at iteration 3");
  // A run that could not be resumed is no divergence: its cell is compared on its finished runs.
  EXPECT_EQ(c->cell("ppo/Walker2d-v2").outcome, CheckOutcome::consistent);
  EXPECT_EQ(check_exit_status(c->report.checks()), 1);
  EXPECT_NE(render_check(c->report).find("ppo-noclip/Walker2d-v2: REGRESSION: diverged"),
            std::string::npos);
}

TEST(ReferenceCheck, SameDistributionIsConsistentAndPoweredByAllCellsTogether) {
  const std::string dir = setup("refcheck-same");
  const std::string ref = make_store(dir + "/ref.db", 12, 0.2, 5000, nullptr);
  const std::string ours = make_store(dir + "/ours.db", 4, 0.2, 1000, nullptr);
  const auto c = check(dir, ours, ref);
  for (const CellCheck& x : c->check().cells) {
    EXPECT_EQ(x.outcome, CheckOutcome::consistent) << x.cell;
  }
  ASSERT_TRUE(c->check().omnibus.has_value());
  const OmnibusCheck& o = *c->check().omnibus;
  EXPECT_EQ(o.test.tests, 6);
  EXPECT_NEAR(o.alpha, 0.025, 1e-15);  // alpha/2, the cells' Holm family the other half
  EXPECT_NEAR(c->check().cell_alpha, 0.025, 1e-15);
  // Both arms symmetric about the center: no difference, no common shift.
  EXPECT_NEAR(o.shift, 0.0, 1e-12);
  EXPECT_EQ(o.outcome, CheckOutcome::consistent);
  EXPECT_GE(o.power, 0.8);
  EXPECT_EQ(check_exit_status(c->report.checks()), 0);
  const std::string text = render_check(c->report);
  EXPECT_NE(text.find(std::string("question: ") + kCheckQuestion), std::string::npos) << text;
  EXPECT_NE(text.find("all cells together (6 compared): consistent"), std::string::npos) << text;
  // The report nests the numbers of all cells together under their verdict.
  const std::string md = render_markdown(c->report);
  EXPECT_NE(md.find("- all cells together (6 compared): **consistent**: no common shift beyond the "
                    "tolerance, adequately powered\n  - common shift "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("\n  - permutation p = "), std::string::npos) << md;
  EXPECT_NE(md.find(std::string("\n  - question: ") + kCheckQuestion + "\n"), std::string::npos)
      << md;
}

TEST(ReferenceCheck, EveryCellShiftedIsFoundByAllCellsTogetherThoughNoCellAlone) {
  const std::string dir = setup("refcheck-shift");
  const std::string ref = make_store(dir + "/ref.db", 12, 0.4, 5000, nullptr);
  // Every cell 25% lower, at a spread where 4 agents per cell cannot show it in any one cell at
  // Holm's level.
  const std::string ours = make_store(dir + "/ours.db", 4, 0.4, 1000,
                                      [](const std::string&, const std::string&) { return 0.75; });
  const auto c = check(dir, ours, ref);
  for (const CellCheck& x : c->check().cells) {
    EXPECT_EQ(x.outcome, CheckOutcome::consistent) << x.cell;
    EXPECT_GT(x.adjusted_p, 0.025) << x.cell;
  }
  const OmnibusCheck& o = *c->check().omnibus;
  // Every cell's difference is -0.25 x its center and its reference mean the center, so the
  // common shift sum_k w_k diff_k / sum_k w_k |mean_k| is -0.25 whatever the weights.
  EXPECT_NEAR(o.shift, -0.25, 1e-12);
  EXPECT_LT(o.test.p_value, 0.025);
  EXPECT_LT(o.ci_lo, -0.15);
  EXPECT_EQ(o.outcome, CheckOutcome::regression);
  EXPECT_EQ(check_exit_status(c->report.checks()), 1);
}

TEST(ReferenceCheck, ASingleCellRegressionIsFlaggedByItsOwnTest) {
  const std::string dir = setup("refcheck-one");
  const std::string ref = make_store(dir + "/ref.db", 12, 0.2, 5000, nullptr);
  const std::string ours =
      make_store(dir + "/ours.db", 4, 0.2, 1000, [](const std::string& a, const std::string& e) {
        return a == "trpo" && e == "Hopper-v2" ? 0.5 : 1.0;
      });
  const auto c = check(dir, ours, ref);
  const CellCheck& t = c->cell("trpo/Hopper-v2");
  // All 4 of ours below all 12 of the reference: of the C(16, 4) = 1820 splits only ours is as
  // far from 0 (the 4 highest scores differ from the rest by less), exact p = 1/1820; the
  // Monte-Carlo p is (1 + its hits among 9999 draws) / 10000.
  EXPECT_NEAR(t.permutation->test.p_value, 1.0 / 1820.0, 0.0006);
  EXPECT_LT(t.adjusted_p, 0.025);
  EXPECT_EQ(t.outcome, CheckOutcome::regression);
  EXPECT_EQ(c->cell("ppo/Hopper-v2").outcome, CheckOutcome::consistent);
  EXPECT_EQ(check_exit_status(c->report.checks()), 1);
}

TEST(ReferenceCheck, AWideSpreadLeavesAllCellsTogetherUnderpowered) {
  const std::string dir = setup("refcheck-wide");
  const std::string ref = make_store(dir + "/ref.db", 12, 0.9, 5000, nullptr);
  const std::string ours = make_store(dir + "/ours.db", 4, 0.9, 1000, nullptr);
  const auto c = check(dir, ours, ref);
  const OmnibusCheck& o = *c->check().omnibus;
  EXPECT_EQ(o.outcome, CheckOutcome::inconclusive);
  EXPECT_LT(o.power, 0.8);
  EXPECT_EQ(c->check().count(CheckOutcome::inconclusive), 0);
  EXPECT_EQ(check_exit_status(c->report.checks()), 4);
  EXPECT_NE(render_check(c->report).find("all cells together underpowered"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
