// BCa's bias correction counts a replicate equal to the estimate as half below; "equal" must not
// depend on the order in which a statistic happened to sum its values.
#include <gtest/gtest.h>

#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "stats/bootstrap.h"

namespace codelevel::stats {
namespace {

TEST(BcaTieCount, ReplicateEqualUpToSummationOrderIsATie) {
  const double estimate = (0.1 + 0.2) + 0.3;   // 0.6000000000000001
  const double replicate = 0.1 + (0.2 + 0.3);  // 0.6
  ASSERT_NE(estimate, replicate);              // the same sum, two orders
  const std::vector<double> reps = {0.5, replicate, 0.7, 0.8};
  // One replicate below, one tied: p0 = (1 + 0.5) / 4 = 0.375, z0 = Phi^-1(0.375).
  const double z0 = boost::math::quantile(boost::math::normal(), 0.375);
  EXPECT_NEAR(bca_bias_correction(estimate, reps), z0, 1e-12);
  EXPECT_NEAR(bca_bias_correction(replicate, reps), z0, 1e-12);
}

TEST(BcaTieCount, DistinctValuesAreNotTies) {
  // 0.6 and 0.6 + 1e-6 differ by far more than rounding: p0 = 2 / 4, z0 = 0.
  const std::vector<double> reps = {0.5, 0.6, 0.7, 0.8};
  EXPECT_NEAR(bca_bias_correction(0.6 + 1e-6, reps), 0.0, 1e-12);
}

}  // namespace
}  // namespace codelevel::stats
