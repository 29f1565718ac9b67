#include "stats/proportion_ci.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace codelevel::stats {
namespace {

// Hand-computed: k = 2, n = 16, z = 1.959964 (95%): p = 0.125, z^2 = 3.841459,
// centre = (0.125 + 0.120046) / 1.240091 = 0.197603,
// half = 1.959964 / 1.240091 * sqrt(0.125 * 0.875 / 16 + 3.841459 / 1024) = 0.162625.
TEST(WilsonInterval, MatchesTheHandComputedInterval) {
  const ProportionCi ci = wilson_interval(2, 16, 0.95);
  EXPECT_DOUBLE_EQ(ci.value, 0.125);
  EXPECT_NEAR(ci.lo, 0.197603 - 0.162625, 2e-6);
  EXPECT_NEAR(ci.hi, 0.197603 + 0.162625, 2e-6);
}

// At k = 0 the interval starts at 0 and still has width (3.841459 / 19.841459 at n = 16).
TEST(WilsonInterval, HasWidthAtZeroSuccesses) {
  const ProportionCi ci = wilson_interval(0, 16, 0.95);
  EXPECT_EQ(ci.value, 0.0);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_NEAR(ci.hi, 3.841459 / 19.841459, 1e-6);
  const ProportionCi all = wilson_interval(16, 16, 0.95);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 1.0 - 3.841459 / 19.841459, 1e-6);
}

TEST(WilsonInterval, RejectsImpossibleCounts) {
  EXPECT_THROW(wilson_interval(3, 2, 0.95), InputError);
  EXPECT_THROW(wilson_interval(0, 0, 0.95), InputError);
  EXPECT_THROW(wilson_interval(-1, 4, 0.95), InputError);
  EXPECT_THROW(wilson_interval(1, 4, 1.0), InputError);
}

}  // namespace
}  // namespace codelevel::stats
