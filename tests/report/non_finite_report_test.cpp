// Non-finite values in a store are divergence: the report names the run, leaves its cell out of
// every comparison and never prints inf as a score; a text 'NaN' is read as NaN, not 0 (`report
// --check` and `report` of such stores: tests/apps/non_finite_report_cli_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "non_finite_store.h"
#include "report/paper_comparison.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::cell_with_bad_agent;
using testing::kInf;
using testing::kNaN;
using testing::make_store;
using testing::markdown_of;
using testing::StoreFiles;
using testing::SyntheticStore;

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
