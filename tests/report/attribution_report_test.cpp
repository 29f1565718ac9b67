// The attribution section of reports of design studies: effects of a synthetic store with known
// main effects and interactions, missing design points, and a tiny design study swept and reported
// end to end through the CLI.
#include <gtest/gtest.h>

#include <filesystem>

#include "fixtures.h"
#include "report/figures.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

namespace fs = std::filesystem;
using testing::run_codelevel;
using testing::SyntheticStore;

// 2^(4-1), D = ABC, over clip_eps (A), value_clipping (B), reward_scaling (C), activation (D).
std::string design_study_toml(int agents, int steps, const std::string& sets) {
  return "name = \"dsn\"\ndescription = \"design test\"\nreduced = true\nscore = \"final5\"\n"
         "agents = " +
         std::to_string(agents) + "\nsteps = " + std::to_string(steps) +
         "\nenvs = [\"Hopper-v2\"]\nalgos = [\"ppo\"]\n" + sets + R"([design]
kind = "fractional-factorial"
generators = ["D = ABC"]
[[design.factor]]
key = "clip_eps"
levels = [1e32, 0.2]
[[design.factor]]
key = "value_clipping"
levels = [false, true]
[[design.factor]]
key = "reward_scaling"
levels = ["none", "returns"]
[[design.factor]]
key = "activation"
levels = ["relu", "tanh"]
)";
}

// Two agents per point, final5 = 1000 + 200 A - 80 B + 50 AB +- 10: effects A = +400, B = -160,
// AB = CD = +100, the rest 0; the +-10 give a within-point variance of 200, so
// SE = (2/8) sqrt(200 * 8 / 2) = 7.07 on 8 df.
void fill_design(SyntheticStore& store, const std::string& toml, bool skip_last) {
  store.add_study("dsn", toml);
  const results::Study s = results::parse_study(toml, "dsn.toml");
  const auto points = results::design_points(*s.design);
  for (std::size_t r = 0; r < points.size(); ++r) {
    if (skip_last && r + 1 == points.size()) continue;
    const int a = s.design->design.level(static_cast<int>(r), 0);
    const int b = s.design->design.level(static_cast<int>(r), 1);
    std::string cell = "ppo/Hopper-v2";
    for (const auto& [k, v] : points[r]) cell += "/" + k + "=" + v;
    for (int rep = 0; rep < 2; ++rep) {
      testing::SyntheticRun run;
      run.study = "dsn";
      run.cell = cell;
      run.algo = "ppo";
      run.env = "Hopper-v2";
      run.replicate = rep;
      const double y = 1000.0 + 200.0 * a - 80.0 * b + 50.0 * a * b + (rep == 0 ? -10.0 : 10.0);
      run.mean_returns.assign(6, y);
      store.add_run(run);
    }
  }
}

TEST(AttributionReport, EffectsOfASyntheticDesignStudy) {
  const std::string dir = testing::temp_dir("attr");
  const std::string toml = design_study_toml(2, 12288, "");
  testing::write_text(dir + "/dsn.toml", toml);
  {
    SyntheticStore store(dir + "/r.db");
    fill_design(store, toml, false);
  }
  const StudyResults results = load_study_results(dir + "/r.db", dir + "/dsn.toml");
  const StudyReport rep = build_report(results, ReportOptions{});
  ASSERT_TRUE(rep.attribution);
  ASSERT_EQ(rep.attribution->tasks.size(), 1u);
  const AttributionTask& t = rep.attribution->tasks[0];
  ASSERT_TRUE(t.effects);
  const stats::FactorialEffects& fx = *t.effects;
  EXPECT_EQ(fx.method, stats::EffectErrorMethod::replicates);
  EXPECT_DOUBLE_EQ(fx.df, 8.0);
  EXPECT_NEAR(fx.standard_error, 0.25 * std::sqrt(800.0), 1e-9);
  ASSERT_EQ(fx.effects.size(), 7u);
  EXPECT_NEAR(fx.effects[0].estimate, 400.0, 1e-9);
  EXPECT_EQ(fx.effects[0].alias.effects[0], 1u);  // A
  EXPECT_NEAR(fx.effects[1].estimate, -160.0, 1e-9);
  EXPECT_NEAR(fx.effects[2].estimate, 100.0, 1e-9);
  EXPECT_EQ(stats::alias_text(fx.effects[2].alias), "AB = CD");
  EXPECT_TRUE(fx.effects[2].distinguishable);
  EXPECT_FALSE(fx.effects[3].distinguishable);
  EXPECT_NEAR(fx.effects[3].estimate, 0.0, 1e-9);

  const std::string md = render_markdown(rep);
  EXPECT_NE(md.find("## Attribution: fractional-factorial effects"), std::string::npos);
  EXPECT_NE(md.find("resolution IV; generators D = ABC"), std::string::npos) << md;
  EXPECT_NE(md.find("PPO's ratio clip (clip_eps 1e+32 -> 0.2) has main effect +400.0 "
                    "[+383.7, +416.3] (distinguishable from zero); it ranks 1 of 4"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 3 | clip_eps × value_clipping | AB | +100.0 [+83.7, +116.3] | yes (also "
                    "simultaneously) | CD (reward_scaling × activation) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("the agents' variance within each design point (2 to 2 agents per point"),
            std::string::npos);
  EXPECT_NE(md.find("Aliases up to two-factor interactions"), std::string::npos);
  EXPECT_NE(md.find("| PPO run 2 (+--+) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Cell | Hopper-v2 |"), std::string::npos);
  const std::string csv = render_attribution_csv(*rep.attribution);
  EXPECT_NE(csv.find("ppo,Hopper-v2,final5,AB,clip_eps × value_clipping,CD,100,"),
            std::string::npos)
      << csv;
}

TEST(AttributionReport, MissingDesignPointsAreNamedAndNoEffectsComputed) {
  const std::string dir = testing::temp_dir("attr-missing");
  const std::string toml = design_study_toml(2, 12288, "");
  testing::write_text(dir + "/dsn.toml", toml);
  {
    SyntheticStore store(dir + "/r.db");
    fill_design(store, toml, true);
  }
  const StudyResults results = load_study_results(dir + "/r.db", dir + "/dsn.toml");
  const StudyReport rep = build_report(results, ReportOptions{});
  ASSERT_TRUE(rep.attribution);
  EXPECT_FALSE(rep.attribution->tasks[0].effects);
  EXPECT_EQ(rep.attribution->tasks[0].points_scored, 7);
  const std::string md = render_markdown(rep);
  EXPECT_NE(md.find("Effects not computed: 1 of 8 design points have no score yet"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("ppo/Hopper-v2/clip_eps=0.2/value_clipping=true/reward_scaling=returns/"
                    "activation=tanh"),
            std::string::npos);
}

// Eight design points, one 256-step iteration each: sweep (with --print-plan) and report.
TEST(AttributionReport, TinyDesignStudyEndToEnd) {
  const std::string dir = testing::temp_dir("attr-e2e");
  const std::string study = dir + "/dsn.toml";
  testing::write_text(study, design_study_toml(1, 256,
                                               "set = [\"steps_per_iteration=256\", "
                                               "\"num_minibatches=4\", \"ppo_epochs=2\", "
                                               "\"value_epochs=2\", \"diagnostics_every=0\"]\n"));
  const std::string store = dir + "/r.db";
  const auto sweep = run_codelevel("sweep --study '" + study + "' --store '" + store +
                                   "' --jobs 2 --quiet --print-plan");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.out << sweep.err;
  EXPECT_NE(sweep.out.find("design: 2^(4-1) fractional factorial, 8 runs, resolution IV"),
            std::string::npos)
      << sweep.out;
  EXPECT_NE(sweep.out.find("  AB = CD\n"), std::string::npos);
  EXPECT_NE(sweep.out.find("8 runs: 8 trained now"), std::string::npos) << sweep.out;
  const std::string out = dir + "/report";
  const auto r =
      run_codelevel("report --store '" + store + "' --study '" + study + "' --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = testing::read_text(out + "/report.md");
  EXPECT_NE(md.find("## Attribution: fractional-factorial effects"), std::string::npos);
  EXPECT_NE(md.find("Lenth's pseudo standard error of all 7 contrasts"), std::string::npos) << md;
  EXPECT_NE(md.find("PPO's ratio clip (clip_eps 1e+32 -> 0.2) has main effect"), std::string::npos);
  const std::string html = testing::read_text(out + "/report.html");
  EXPECT_NE(html.find("<h2 id=\"attribution\">"), std::string::npos);
  EXPECT_NE(html.find("id=\"effects-ppo-Hopper-v2\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out + "/effects.csv"));
  EXPECT_TRUE(fs::exists(out + "/figures/attribution_halfnormal_ppo_Hopper-v2.gp"));
  EXPECT_TRUE(fs::exists(out + "/figures/attribution_pareto_ppo_Hopper-v2.dat"));
  if (gnuplot_available()) {
    EXPECT_TRUE(fs::exists(out + "/figures/attribution_pareto_ppo_Hopper-v2.svg")) << r.err;
    EXPECT_NE(html.find("id=\"fig-attribution_halfnormal_ppo_Hopper-v2\""), std::string::npos);
    // The learning curves (8 rows) and the two attribution figures.
    EXPECT_NE(r.err.find("figures: 3/3 rendered by gnuplot"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace codelevel::report
