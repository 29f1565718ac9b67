// Paper Figure 1 from a synthetic ablation store with the grid of reference/studies/ablation.toml
// (four toggles, lr_annealing before policy_lr): four panels, each agent from the best policy_lr
// of its combination of toggles.
#include <gtest/gtest.h>

#include <cstdlib>

#include <sstream>

#include "fixtures.h"
#include "report/ablation_figure.h"
#include "report/figures.h"
#include "report/stored_results.h"
#include "report/study_report.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::SyntheticRun;
using testing::SyntheticStore;

const char* kToggles[] = {"value_clipping", "reward_scaling", "initialization", "lr_annealing"};
const char* kOn[] = {"true", "returns", "orthogonal", "true"};
const char* kOff[] = {"false", "none", "xavier", "false"};

std::string fig1_study() {
  return R"(name = "fig1"
description = "Figure 1 check"
score = "max"
agents = 2
steps = 4096
envs = ["Walker2d-v2"]
algos = ["ppo"]
[[grid]]
key = "value_clipping"
values = [true, false]
[[grid]]
key = "reward_scaling"
values = ["returns", "none"]
[[grid]]
key = "initialization"
values = ["orthogonal", "xavier"]
[[grid]]
key = "lr_annealing"
values = [true, false]
[[grid]]
key = "policy_lr"
values = [1e-5, 1e-4]
[report]
aggregates = []
[[report.figure]]
kind = "ablation"
lr_axis = "policy_lr"
toggles = ["value_clipping", "reward_scaling", "initialization", "lr_annealing"]
)";
}

// The mean score of combination `bits` (bit t set: toggle t on) at policy_lr index `lr`: the
// better lr alternates with the parity of the combination.
double target(int bits, int lr) {
  const double base = 1000.0 + 100.0 * (bits & 1) + 200.0 * ((bits >> 1) & 1) +
                      400.0 * ((bits >> 2) & 1) + 800.0 * ((bits >> 3) & 1);
  return base + (lr == bits % 2 ? 50.0 : 0.0);
}

const char* kLr[] = {"1e-05", "0.0001"};  // as the study's grid values are spelled in cell names

struct Loaded {
  StudyResults results;
  StudyReport report;
};

std::unique_ptr<Loaded> load_fig1(const std::string& dir) {
  testing::write_text(dir + "/fig1.toml", fig1_study());
  {
    SyntheticStore st(dir + "/r.db");
    for (int bits = 0; bits < 16; ++bits) {
      for (int lr = 0; lr < 2; ++lr) {
        std::string cell = "ppo/Walker2d-v2";
        for (int t = 0; t < 4; ++t) {
          cell += std::string("/") + kToggles[t] + "=" + (bits >> t & 1 ? kOn[t] : kOff[t]);
        }
        cell += std::string("/policy_lr=") + kLr[lr];
        for (int r = 0; r < 2; ++r) {
          SyntheticRun run;
          run.study = "fig1";
          run.cell = cell;
          run.algo = "ppo";
          run.env = "Walker2d-v2";
          run.replicate = r;
          const double m = target(bits, lr);
          run.mean_returns = {m - 500, m + (r ? 10.0 : -10.0), m - 300};  // max: m -+ 10
          st.add_run(run);
        }
      }
    }
  }
  auto l = std::make_unique<Loaded>();
  l->results = load_study_results(dir + "/r.db", dir + "/fig1.toml");
  ReportOptions opt;
  opt.score = stats::Score::max;
  l->report = build_report(l->results, opt);
  return l;
}

// Grid values compare as numbers where both are numbers ("0.0003" and "3e-04"), else as text.
bool same_value(const std::string& a, const std::string& b) {
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(b.c_str(), &eb);
  if (!a.empty() && !b.empty() && *ea == '\0' && *eb == '\0') return x == y;
  return a == b;
}

std::string grid_value(const Cell& k, const std::string& key) {
  for (const auto& [g, v] : k.grid) {
    if (g == key) return v;
  }
  return "";
}

TEST(AblationFigure, TogglesAreNamedByTheSwitchCatalog) {
  EXPECT_EQ(toggle_title("value_clipping"), "Value clipping");
  EXPECT_EQ(toggle_title("initialization"), "Orthogonal initialization");
  EXPECT_EQ(toggle_title("policy_lr"), "policy_lr");  // no switch
  EXPECT_EQ(toggle_level("value_clipping", "true"), "on");
  EXPECT_EQ(toggle_level("reward_scaling", "none"), "off");
  EXPECT_EQ(toggle_level("reward_scaling", "rewards"), "rewards");  // neither level
  EXPECT_EQ(toggle_level("gradient_clipping", "0.50"), "on");       // as numbers
  EXPECT_EQ(toggle_level("policy_lr", "1e-05"), "1e-05");
}

TEST(AblationFigure, FourTogglePanelsEachTheBestPolicyLrPerCombination) {
  const std::string dir = testing::temp_dir("fig1");
  const auto l = load_fig1(dir);
  ASSERT_TRUE(l->results.missing().empty());
  EXPECT_TRUE(l->report.learning_curves.empty());  // not declared
  ASSERT_EQ(l->report.ablations.size(), 1u);
  const AblationPanels& a = l->report.ablations[0];
  EXPECT_EQ(a.lr_axis, "policy_lr");
  ASSERT_EQ(a.best.size(), 16u);  // 2^4 combinations of the toggles
  EXPECT_EQ(a.agents, 32u);
  for (const CellSummary* s : a.best) {
    int bits = 0;
    for (int t = 0; t < 4; ++t) {
      if (same_value(grid_value(s->cell->key, kToggles[t]), kOn[t])) bits |= 1 << t;
    }
    EXPECT_TRUE(same_value(grid_value(s->cell->key, "policy_lr"), kLr[bits % 2]))
        << cell_string(s->cell->key);
    EXPECT_DOUBLE_EQ(s->ci->mean, target(bits, bits % 2));
  }
  ASSERT_EQ(a.panels.size(), 4u);
  for (int t = 0; t < 4; ++t) {
    const AblationPanel& p = a.panels[t];
    EXPECT_EQ(p.toggle, kToggles[t]);
    ASSERT_EQ(p.scores.size(), 2u);
    EXPECT_EQ(p.scores[0].size(), 16u);  // 8 combinations x 2 agents with the toggle on
    EXPECT_EQ(p.scores[1].size(), 16u);
    double on = 0.0, off = 0.0;
    for (double v : p.scores[0]) on += v;
    for (double v : p.scores[1]) off += v;
    const double step[] = {100.0, 200.0, 400.0, 800.0};
    EXPECT_DOUBLE_EQ((on - off) / 16.0, step[t]) << kToggles[t];  // the best lr's bonus cancels
  }

  FigureOptions fo;
  fo.out_dir = dir + "/fig";
  fo.run_gnuplot = false;
  const FigureSet set = write_figures(l->report, fo);
  ASSERT_EQ(set.figures.size(), 1u);
  EXPECT_EQ(set.figures[0].id, "ablation_ppo_Walker2d-v2");
  EXPECT_NE(set.figures[0].caption.find("the policy_lr with the best mean score"),
            std::string::npos);
  const std::string gp = testing::read_text(dir + "/fig/ablation_ppo_Walker2d-v2.gp");
  // One row of four panels at a paper's text width, titled by the switch names in declared
  // order, each key with n per level (8 combinations x 2 agents on, the same off).
  EXPECT_NE(gp.find("set terminal svg size 672,255 "), std::string::npos) << gp;
  std::size_t at = 0;
  for (const char* t : {"Value clipping", "Reward scaling", "Orthogonal initialization",
                        "Learning-rate annealing"}) {
    at = gp.find(std::string("set title '") + t + "'", at);
    EXPECT_NE(at, std::string::npos) << t << " panel missing or out of order\n" << gp;
    const std::size_t on = gp.find("title 'on (n=16)'", at),
                      off = gp.find("title 'off (n=16)'", at);
    EXPECT_NE(on, std::string::npos) << t;
    EXPECT_LT(on, off) << t;
  }
  EXPECT_EQ(gp.find("set title 'policy_lr'"), std::string::npos);
  EXPECT_NE(gp.find("set xlabel 'max score (episode return)'"), std::string::npos) << gp;
  // Max scores span 1040 (1000 + 50 - 10) to 2560 (2500 + 50 + 10): ticks every 500 (a quarter
  // of 1520, rounded up to 1, 2 or 5 x 10^k) from 1000 to 3000, in thousands.
  EXPECT_NE(gp.find("set xtics ('1k' 1000, '1.5k' 1500, '2k' 2000, '2.5k' 2500, '3k' 3000)\n"
                    "set xrange [1000:3000]\n"),
            std::string::npos)
      << gp;
  ASSERT_EQ(set.figures[0].legend.size(), 3u);
  const std::string& levels = set.figures[0].legend[2];
  EXPECT_NE(levels.find("reward_scaling: on = returns, off = none"), std::string::npos) << levels;
  EXPECT_EQ(levels.find("value_clipping: on"), std::string::npos) << levels;
}

}  // namespace
}  // namespace codelevel::report
