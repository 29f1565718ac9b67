// Holm's step-down adjustment against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/error.h"
#include "stats/multiple_testing.h"

namespace codelevel::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(MultipleTesting, HolmOnFourHandComputedTests) {
  // Sorted: 0.005 (x4 = 0.02), 0.01 (x3 = 0.03), 0.03 (x2 = 0.06), 0.04 (x1 = 0.04, raised to
  // the running maximum 0.06).
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.005};
  const std::vector<double> q = holm_adjusted(p);
  ASSERT_EQ(q.size(), 4u);
  EXPECT_NEAR(q[0], 0.03, 1e-15);
  EXPECT_NEAR(q[1], 0.06, 1e-15);
  EXPECT_NEAR(q[2], 0.06, 1e-15);
  EXPECT_NEAR(q[3], 0.02, 1e-15);
  EXPECT_EQ(family_size(p), 4);
}

TEST(MultipleTesting, NanEntriesAreNotInTheFamily) {
  const std::vector<double> p = {0.01, kNaN, 0.04, 0.03, 0.005};
  const std::vector<double> q = holm_adjusted(p);
  EXPECT_EQ(family_size(p), 4);
  EXPECT_NEAR(q[0], 0.03, 1e-15);
  EXPECT_TRUE(std::isnan(q[1]));
  EXPECT_NEAR(q[2], 0.06, 1e-15);
  EXPECT_NEAR(q[4], 0.02, 1e-15);
}

TEST(MultipleTesting, AdjustedValuesAreCappedAtOneAndASingleTestIsUnchanged) {
  const std::vector<double> p = {0.5, 0.6};
  const std::vector<double> q = holm_adjusted(p);
  EXPECT_DOUBLE_EQ(q[0], 1.0);  // 2 x 0.5
  EXPECT_DOUBLE_EQ(q[1], 1.0);  // the running maximum
  const std::vector<double> one = {0.024};
  EXPECT_DOUBLE_EQ(holm_adjusted(one)[0], 0.024);
  EXPECT_TRUE(holm_adjusted(std::vector<double>{}).empty());
}

TEST(MultipleTesting, TiesShareTheirAdjustedValue) {
  const std::vector<double> p = {0.02, 0.02, 0.02};
  const std::vector<double> q = holm_adjusted(p);
  for (double x : q) EXPECT_NEAR(x, 0.06, 1e-15);  // 3 x 0.02, then max(0.06, 0.04, 0.02)
}

TEST(MultipleTesting, RejectsValuesOutsideTheUnitInterval) {
  EXPECT_THROW(holm_adjusted(std::vector<double>{0.1, -0.01}), InputError);
  EXPECT_THROW(holm_adjusted(std::vector<double>{1.5}), InputError);
  EXPECT_THROW(holm_adjusted(std::vector<double>{std::numeric_limits<double>::infinity()}),
               InputError);
}

}  // namespace
}  // namespace codelevel::stats
