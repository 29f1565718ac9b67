// `codelevel report` of stores holding non-finite values: `--check` fails on a diverged run and
// names its cell, and an infinity in a cell a Welch test reads does not abort the report (the
// report's handling of them: tests/report/non_finite_report_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "../report/non_finite_store.h"
#include "cli_run.h"

namespace codelevel::report {
namespace {

using ::codelevel::testing::run_split;
using testing::cell_with_bad_agent;
using testing::kInf;
using testing::make_store;
using testing::markdown_of;
using testing::StoreFiles;
using testing::SyntheticStore;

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
  const auto r = run_split("report --store '" + s.store + "' --study '" + s.study + "' --check");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("ppo/Hopper-v2"), std::string::npos) << r.err;
}

TEST(NonFiniteReport, InfinityInAWelchCellDoesNotAbortTheReport) {
  // TRPO+ > TRPO runs a Welch test on the TRPO cell; before the fix Boost aborted the report.
  const StoreFiles s = make_store(
      "welch",
      [](const std::string& a, const std::string& e) { return a == "trpo" && e == "Walker2d-v2"; },
      [](SyntheticStore& st) { cell_with_bad_agent(st, "trpo", "Walker2d-v2", 1, kInf); });
  const auto r = run_split("report --store '" + s.store + "' --study '" + s.study + "'");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("TRPO+ > TRPO on Walker2d-v2: **not resolved**"), std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace codelevel::report
