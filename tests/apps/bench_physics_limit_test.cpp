// `codelevel bench physics-limit` on a one-iteration Hopper-v2 run: the ratios and the arithmetic
// floor are printed and plausible (the timings themselves belong in BENCHMARKS.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cli_run.h"

namespace {

using codelevel::testing::run;

// The number printed right after `key` in `text` (NaN if absent).
double number_after(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + key.size(), nullptr);
}

TEST(BenchPhysicsLimit, PrintsRatioAndArithmeticFloor) {
  const auto r = run("bench physics-limit --algo ppo --env Hopper-v2 --iterations 1 --repeats 1");
  ASSERT_EQ(r.status, 0) << r.output;
  const double ratio = number_after(r.output, "ratio trainer/physics: ");
  const double floor = number_after(r.output, "so trainer/physics >= ");
  EXPECT_GT(ratio, 0.5) << r.output;
  EXPECT_LT(ratio, 5.0) << r.output;
  EXPECT_GT(floor, 1.0) << r.output;
  EXPECT_LT(floor, 1.5) << r.output;
  EXPECT_GT(number_after(r.output, "FMA peak ("), 0.1) << r.output;
}

TEST(BenchPhysicsLimit, RejectsImpossibleRepeats) {
  const auto r = run("bench physics-limit --env Hopper-v2 --repeats 0");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("--repeats"), std::string::npos) << r.output;
}

}  // namespace
