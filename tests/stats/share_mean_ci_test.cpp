// The Wilson interval of a mean of per-agent shares, on hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/error.h"
#include "stats/share_mean_ci.h"

namespace codelevel::stats {
namespace {

// z = 1.959964 at 95%; z^2 = 3.841459.
TEST(ShareMeanCi, AllAgentsAtOneIsNotAPoint) {
  // m = 1, n = 4: the lower end is n / (n + z^2) = 4 / 7.841459 = 0.510109.
  const std::vector<double> ones = {1.0, 1.0, 1.0, 1.0};
  const ProportionCi c = share_mean_ci(ones, 0.95);
  EXPECT_DOUBLE_EQ(c.value, 1.0);
  EXPECT_NEAR(c.lo, 0.5101091635, 1e-9);
  EXPECT_DOUBLE_EQ(c.hi, 1.0);
  // And at 0, the mirror image.
  const std::vector<double> zeros = {0.0, 0.0, 0.0, 0.0};
  const ProportionCi z = share_mean_ci(zeros, 0.95);
  EXPECT_DOUBLE_EQ(z.lo, 0.0);
  EXPECT_NEAR(z.hi, 1.0 - 0.5101091635, 1e-9);
}

TEST(ShareMeanCi, InteriorMeanIsWilsonsWithAgentsAsTrials) {
  // m = 0.75, n = 4: centre (0.75 + z^2/8) / (1 + z^2/4) = 0.627527, half z / (1 + z^2/4) *
  // sqrt(0.1875/4 + z^2/64) = 0.326886.
  const std::vector<double> v = {1.0, 1.0, 0.5, 0.5};
  const ProportionCi c = share_mean_ci(v, 0.95);
  EXPECT_DOUBLE_EQ(c.value, 0.75);
  EXPECT_NEAR(c.lo, 0.3006418426, 1e-9);
  EXPECT_NEAR(c.hi, 0.9544127392, 1e-9);
}

TEST(ShareMeanCi, RejectsInvalidInput) {
  const std::vector<double> empty;
  EXPECT_THROW(share_mean_ci(empty, 0.95), InputError);
  const std::vector<double> out = {0.5, 1.2};
  EXPECT_THROW(share_mean_ci(out, 0.95), InputError);
  const std::vector<double> nan = {0.5, NAN};
  EXPECT_THROW(share_mean_ci(nan, 0.95), InputError);
  const std::vector<double> ok = {0.5, 0.5};
  EXPECT_THROW(share_mean_ci(ok, 1.0), InputError);
}

}  // namespace
}  // namespace codelevel::stats
