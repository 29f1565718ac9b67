// Unit tests of the report's parts: verdicts, the regression-check rule, the LaTeX
// layout, the Figure 1 best-learning-rate selection, and studies run with reducing overrides.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "fixtures.h"
#include "report/figures.h"
#include "report/markdown_renderer.h"
#include "report/paper_comparison.h"
#include "report/regression_check.h"
#include "report/results_section.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "report/vocabulary.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::SyntheticRun;
using testing::SyntheticStore;

TEST(PaperComparison, VerdictAndDifference) {
  const stats::PaperCell paper{1000.0, 950.0, 1050.0};
  auto c = compare_with_paper(1040, 990, 1090, paper);
  EXPECT_EQ(c.verdict, Verdict::overlap);
  EXPECT_DOUBLE_EQ(c.diff, 40.0);
  c = compare_with_paper(1100, 1060, 1140, paper);
  EXPECT_EQ(c.verdict, Verdict::higher);
  c = compare_with_paper(700, 650, 749, paper);
  EXPECT_EQ(c.verdict, Verdict::lower);
  EXPECT_NEAR(c.rel_diff, -0.3, 1e-12);
  c = compare_with_paper(700, 650, 749, stats::PaperCell{1000.0, {}, {}});
  EXPECT_EQ(c.verdict, Verdict::lower);  // a printed cell without CI is a point
  c = unresolved_comparison(1010, paper, UnresolvedReason::few_agents);
  EXPECT_EQ(c.verdict, Verdict::not_resolved);
  EXPECT_EQ(c.reason, UnresolvedReason::few_agents);
  EXPECT_DOUBLE_EQ(c.diff, 10.0);
}

// A comparison with standard error 10 on infinite df: c = 1.96, CI = diff +- 19.6, smallest
// detectable difference (1.96 + 0.8416) x 10 = 28.0.
stats::WelchPower known_se_test(double diff) {
  return stats::welch_power({diff, 100.0, std::numeric_limits<double>::infinity(), 0},
                            {0.0, 0.0, std::numeric_limits<double>::infinity(), 0}, 0.05);
}

TEST(RegressionCheck, ClassifyDetectedOutsideToleranceIsARegression) {
  EXPECT_EQ(classify(known_se_test(100.0), 50.0), CheckOutcome::regression);  // CI [80, 120]
  EXPECT_EQ(classify(known_se_test(-40.0), 50.0), CheckOutcome::regression);  // [-59.6, -20.4]
  // Detected but the whole CI [20.4, 59.6] lies inside (-100, 100): within the tolerance.
  EXPECT_EQ(classify(known_se_test(40.0), 100.0), CheckOutcome::consistent);
  // Not detected (CI [-9.6, 29.6]) and 28.0 <= 50: consistent and powered.
  EXPECT_EQ(classify(known_se_test(10.0), 50.0), CheckOutcome::consistent);
  // Not detected and 28.0 > 20: underpowered, inconclusive.
  EXPECT_EQ(classify(known_se_test(10.0), 20.0), CheckOutcome::inconclusive);
  EXPECT_NEAR(known_se_test(10.0).min_detectable, 28.0158, 1e-4);
}

// A cell's check with only its name and outcome.
CellCheck cell_check(const std::string& cell, CheckOutcome outcome) {
  CellCheck c;
  c.cell = cell;
  c.outcome = outcome;
  return c;
}

TEST(RegressionCheck, ExitStatusIsOneForARegressionElseFiveForAnotherConfigurationElseFour) {
  RegressionCheck ok, reg, inc, other;
  ok.cells = {cell_check("a", CheckOutcome::consistent)};
  reg.cells = {cell_check("a", CheckOutcome::consistent),
               cell_check("b", CheckOutcome::regression)};
  inc.cells = {cell_check("a", CheckOutcome::inconclusive)};
  EXPECT_EQ(check_exit_status({&ok}), 0);
  EXPECT_EQ(check_exit_status({&ok, &inc}), 4);
  EXPECT_EQ(check_exit_status({&inc, &reg}), 1);
  EXPECT_EQ(check_exit_status({}), 0);
  other.cells = {cell_check("a", CheckOutcome::inconclusive)};
  other.cells[0].configuration_differs = true;
  EXPECT_EQ(check_exit_status({&ok, &inc, &other}), 5);
  EXPECT_EQ(check_exit_status({&other, &reg}), 1);
}

struct Loaded {
  StudyResults results;
  StudyReport report;
};

std::unique_ptr<Loaded> load(const std::string& store, const std::string& study,
                             stats::Score score = stats::Score::final5) {
  auto l = std::make_unique<Loaded>();
  l->results = load_study_results(store, study);
  ReportOptions opt;
  opt.score = score;
  opt.store_label = "store";
  opt.generator_version = "v";
  l->report = build_report(l->results, opt);
  return l;
}

TEST(LatexTable, BooktabsLayoutLikeThePaper) {
  const std::string dir = testing::temp_dir("tex");
  testing::write_text(dir + "/synth.toml", testing::synth_study_toml());
  {
    SyntheticStore st(dir + "/r.db");
    testing::fill_synth(st);
  }
  auto l = load(dir + "/r.db", dir + "/synth.toml");
  const std::string tex = render_latex(l->report);
  for (const char* want :
       {"\\begin{tabular}{@{}lcc@{}}\n\\toprule\n & \\multicolumn{2}{c}{MuJoCo Task} \\\\\n"
        "Step & Walker2d-v2 & Hopper-v2 \\\\\n\\midrule\n"
        "PPO & 3292 [3252, 3332] & 2513 [2473, 2553] \\\\\n",
        "\\midrule\nAAI & 242 [134, 350] & 99 [0, 207] \\\\\n"
        "ACLI & 557 [449, 665] & 423 [315, 531] \\\\\n\\bottomrule\n",
        "4 agents per estimate", "\\textbf{Reduced protocol.}",
        "percentile bootstrap CIs, 1000 "
        "resamples, seed 0",
        "ACLI & 557 & $+0$ (in our CI) & 421 (recomputed 423) & $+2$ (in our CI) \\\\\n"}) {
    EXPECT_NE(tex.find(want), std::string::npos) << want << "\n---\n" << tex;
  }
}

TEST(Figures, AblationUsesTheBestLearningRatePerCombination) {
  const std::string dir = testing::temp_dir("abl");
  testing::write_text(dir + "/abl.toml", R"(name = "abl"
description = "tiny ablation"
score = "max"
agents = 2
steps = 4096
envs = ["Walker2d-v2"]
algos = ["ppo"]
[[grid]]
key = "value_clipping"
values = [true, false]
[[grid]]
key = "policy_lr"
values = [1e-5, 1e-4]
[report]
[[report.figure]]
kind = "learning_curves"
[[report.figure]]
kind = "ablation"
lr_axis = "policy_lr"
toggles = ["value_clipping"]
)");
  {
    SyntheticStore st(dir + "/r.db");
    const auto add = [&](const std::string& vc, const std::string& lr, double target) {
      for (int r = 0; r < 2; ++r) {
        SyntheticRun run;
        run.study = "abl";
        run.cell = "ppo/Walker2d-v2/value_clipping=" + vc + "/policy_lr=" + lr;
        run.algo = "ppo";
        run.env = "Walker2d-v2";
        run.replicate = r;
        run.mean_returns = {target - 500, target + (r ? 10.0 : -10.0), target - 300};
        st.add_run(run);
      }
    };
    add("true", "1e-05", 100);  // vc=true: lr 1e-4 is best (1000)
    add("true", "0.0001", 1000);
    add("false", "1e-05", 800);  // vc=false: lr 1e-5 is best (800)
    add("false", "0.0001", 200);
  }
  auto l = load(dir + "/r.db", dir + "/abl.toml", stats::Score::max);
  EXPECT_TRUE(l->report.results->missing().empty());
  // The results table gives each grid key a column; the algorithm is the first.
  const std::string table = render_markdown(results_section(l->report));
  EXPECT_NE(table.find("| Step | value_clipping | policy_lr | Walker2d-v2 |\n"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| PPO | false | 1e-05 | 800 ["), std::string::npos) << table;
  FigureOptions fo;
  fo.out_dir = dir + "/fig";
  fo.run_gnuplot = false;
  const FigureSet set = write_figures(l->report, fo);
  ASSERT_EQ(set.figures.size(), 2u);  // learning curves + ablation (no diagnostics)
  EXPECT_EQ(set.figures[1].id, "ablation_ppo_Walker2d-v2");
  EXPECT_NE(set.figures[1].caption.find("Each combination of the other grid axes with agents (2)"),
            std::string::npos)
      << set.figures[1].caption;
  EXPECT_NE(set.figures[1].caption.find("Their 4 agents"), std::string::npos);
  // Blocks: value_clipping=true, then =false; scores 990, 1010 (true) and 790, 810 (false).
  std::istringstream in(testing::read_text(dir + "/fig/ablation_ppo_Walker2d-v2.dat"));
  int block = -1;
  double sum_true = 0, sum_false = 0, min_true = 1e9, max_false = -1e9;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("# ", 0) == 0) {
      ++block;
      continue;
    }
    if (line.empty()) continue;
    double x = 0, n = 0;
    std::istringstream(line) >> x >> n;
    if (n == 0) continue;
    if (block == 0) {
      sum_true += n;
      min_true = std::min(min_true, x);
    } else {
      sum_false += n;
      max_false = std::max(max_false, x);
    }
  }
  EXPECT_EQ(sum_true, 2);
  EXPECT_EQ(sum_false, 2);
  EXPECT_GT(min_true, 950);
  EXPECT_LT(max_false, 850);
  // Rendered, every figure has its SVG and no empty file is left beside it (gnuplot's log is
  // removed when it said nothing).
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  fo.out_dir = dir + "/rendered";
  fo.run_gnuplot = true;
  for (const Figure& f : write_figures(l->report, fo).figures) {
    EXPECT_TRUE(f.rendered) << f.id;
    EXPECT_GT(std::filesystem::file_size(f.svg_path), 0u) << f.id;
  }
  for (const auto& e : std::filesystem::directory_iterator(fo.out_dir)) {
    EXPECT_GT(e.file_size(), 0u) << e.path();
  }
}

TEST(StudyResults, OverridesThatShrinkTheStudyAreLabelledReduced) {
  const std::string dir = testing::temp_dir("over");
  std::string file = testing::synth_study_toml();
  file.replace(file.find("reduced = true"), 14, "reduced = false");
  file.replace(file.find("agents = 4"), 10, "agents = 80");
  testing::write_text(dir + "/synth.toml", file);
  {
    SyntheticStore st(dir + "/r.db");
    testing::fill_synth(st);  // stores the definition as run: 4 agents, reduced = true
  }
  auto l = load(dir + "/r.db", dir + "/synth.toml");
  EXPECT_TRUE(l->report.reduced);
  const ReducedOverridesNote* reduced = nullptr;
  for (const Note& n : l->report.notes) {
    if (const auto* o = std::get_if<ReducedOverridesNote>(&n)) reduced = o;
  }
  ASSERT_NE(reduced, nullptr);
  EXPECT_EQ(reduced->agents, 4);
  EXPECT_EQ(reduced->file_agents, 80);
  EXPECT_NE(note_text(*reduced).find("4 agents per cell (file: 80)"), std::string::npos);
  EXPECT_NE(render_markdown(l->report).find("(reduced protocol)"), std::string::npos);
}

TEST(StudyResults, FailedAndUnfinishedRunsAreCountedNotScored) {
  const std::string dir = testing::temp_dir("failed");
  testing::write_text(dir + "/synth.toml", testing::synth_study_toml());
  {
    SyntheticStore st(dir + "/r.db");
    testing::fill_synth(st);
    int replicate = 10;
    for (const char* status : {"failed", "running", "pending"}) {
      SyntheticRun run;
      run.study = "synth";
      run.cell = "ppo/Hopper-v2";
      run.algo = "ppo";
      run.env = "Hopper-v2";
      run.replicate = replicate++;
      run.status = status;
      run.mean_returns = {1e6};
      st.add_run(run);
    }
  }
  auto l = load(dir + "/r.db", dir + "/synth.toml");
  const CellResults* c = l->results.find("ppo", "Hopper-v2");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->finished.size(), 4u);
  EXPECT_EQ(c->failed, 1);
  EXPECT_EQ(c->failed_replicates, std::vector<int>{10});
  EXPECT_EQ(c->unfinished, 2);
  EXPECT_NE(render_csv(l->report).find("ppo/Hopper-v2,ppo,Hopper-v2,,final5,4,1,2,0,2513,"),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
