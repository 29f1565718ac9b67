// Non-finite values in a store are divergence: the report names the run, leaves its cell out of
// every comparison and never prints inf as a score; a text 'NaN' is read as NaN, not 0.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fixtures.h"
#include "report/paper_comparison.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::SyntheticStore;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A temp dir holding synth.toml and results.db; fill_synth without (skip_algo, skip_env), then
// `extra` adds runs.
struct StoreFiles {
  std::string dir, study, store;
};

StoreFiles make_store(const std::string& tag,
                      const std::function<bool(const std::string&, const std::string&)>& skip,
                      const std::function<void(SyntheticStore&)>& extra) {
  StoreFiles s;
  s.dir = testing::temp_dir(tag);
  s.study = s.dir + "/synth.toml";
  s.store = s.dir + "/results.db";
  testing::write_text(s.study, testing::synth_study_toml());
  SyntheticStore st(s.store);
  testing::fill_synth(st, testing::paper_mean, skip);
  extra(st);
  return s;
}

// Four agents at the paper's mean on (algo, env); agent `bad` has `value` at iteration 8.
void cell_with_bad_agent(SyntheticStore& st, const std::string& algo, const std::string& env,
                         int bad, double value, int bad2 = -1, double value2 = 0.0) {
  const double m = testing::paper_mean(algo, env);
  const double offsets[4] = {-60, -20, 20, 60};
  for (int r = 0; r < 4; ++r) {
    std::vector<double> curve(10, m + offsets[r]);
    if (r == bad) curve[8] = value;
    if (r == bad2) curve[8] = value2;
    testing::add_agent(st, algo, env, r, curve);
  }
}

std::string markdown_of(const StoreFiles& s) {
  const StudyResults results = load_study_results(s.store, s.study);
  ReportOptions opt;
  opt.store_label = "results.db";
  opt.generator_version = "v";
  return render_markdown(build_report(results, opt));
}

TEST(NonFiniteReport, InfiniteIterationNamesTheRunAndLeavesTheCellOut) {
  const StoreFiles s = make_store(
      "inf",
      [](const std::string& a, const std::string& e) { return a == "ppo" && e == "Hopper-v2"; },
      [](SyntheticStore& st) { cell_with_bad_agent(st, "ppo", "Hopper-v2", 2, kInf); });
  const std::string md = markdown_of(s);
  for (const char* shown : {"inf [", "| inf", "+inf |", "-inf |"}) {
    EXPECT_EQ(md.find(shown), std::string::npos) << shown << "\n" << md;
  }
  EXPECT_NE(md.find("ppo/Hopper-v2: excluded"), std::string::npos) << md;
  EXPECT_NE(md.find("replicate 2"), std::string::npos) << md;
  EXPECT_NE(md.find("mean_return = +infinity at iteration 8"), std::string::npos) << md;
  EXPECT_NE(md.find("7/8 cells consistent with the paper"), std::string::npos) << md;
  // --check: a diverged run in a finished store is a regression.
  const auto r =
      testing::run_codelevel("report --store '" + s.store + "' --study '" + s.study + "' --check");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("ppo/Hopper-v2"), std::string::npos) << r.err;
}

TEST(NonFiniteReport, PlusAndMinusInfinityInOneCellAreNotAnOverlap) {
  const StoreFiles s = make_store(
      "pminf",
      [](const std::string& a, const std::string& e) { return a == "ppo-m" && e == "Walker2d-v2"; },
      [](SyntheticStore& st) {
        cell_with_bad_agent(st, "ppo-m", "Walker2d-v2", 0, kInf, 3, -kInf);
      });
  const std::string md = markdown_of(s);
  EXPECT_EQ(md.find("- [-, -]"), std::string::npos) << md;
  EXPECT_NE(md.find("ppo-m/Walker2d-v2: excluded"), std::string::npos) << md;
  EXPECT_NE(md.find("mean_return = +infinity at iteration 8"), std::string::npos) << md;
  EXPECT_NE(md.find("mean_return = -infinity at iteration 8"), std::string::npos) << md;
  EXPECT_NE(md.find("7/8 cells consistent with the paper"), std::string::npos) << md;
}

TEST(NonFiniteReport, InfinityInAWelchCellDoesNotAbortTheReport) {
  // TRPO+ > TRPO runs a Welch test on the TRPO cell; before the fix Boost aborted the report.
  const StoreFiles s = make_store(
      "welch",
      [](const std::string& a, const std::string& e) { return a == "trpo" && e == "Walker2d-v2"; },
      [](SyntheticStore& st) { cell_with_bad_agent(st, "trpo", "Walker2d-v2", 1, kInf); });
  const auto r =
      testing::run_codelevel("report --store '" + s.store + "' --study '" + s.study + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("TRPO+ > TRPO on Walker2d-v2: **not resolved**"), std::string::npos)
      << r.out;
}

TEST(NonFiniteReport, TextNanInMeanReturnIsReadAsNanNotZero) {
  const StoreFiles s = make_store(
      "textnan",
      [](const std::string& a, const std::string& e) { return a == "ppo" && e == "Walker2d-v2"; },
      [](SyntheticStore& st) { cell_with_bad_agent(st, "ppo", "Walker2d-v2", 0, kNaN); });
  const StudyResults results = load_study_results(s.store, s.study);
  const CellResults* c = results.find("ppo", "Walker2d-v2");
  ASSERT_NE(c, nullptr);
  ASSERT_EQ(c->finished.size(), 4u);
  ASSERT_EQ(c->finished[0].mean_returns.size(), 10u);
  EXPECT_TRUE(std::isnan(c->finished[0].mean_returns[8]));
  const std::string md = markdown_of(s);
  EXPECT_NE(md.find("mean_return = NaN at iteration 8"), std::string::npos) << md;
}

TEST(NonFiniteReport, ComparisonWithNanIsNotAnOverlap) {
  const stats::PaperCell paper{1000.0, 950.0, 1050.0};
  EXPECT_NE(compare_with_paper(kNaN, kNaN, kNaN, paper).verdict, Verdict::overlap);
  EXPECT_NE(compare_with_paper(kInf, 900, kInf, paper).verdict, Verdict::overlap);
  EXPECT_NE(compare_with_paper(1000, kNaN, 1010, paper).verdict, Verdict::overlap);
}

}  // namespace
}  // namespace codelevel::report
