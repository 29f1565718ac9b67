// Every statistic refuses a non-finite sample value (NaN or +-inf: a diverged agent) with an
// InputError, instead of returning inf or letting Boost abort.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "common/error.h"
#include "stats/aai_acli.h"
#include "stats/aggregates.h"
#include "stats/bootstrap.h"
#include "stats/hypothesis_tests.h"

namespace codelevel::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(NonFiniteInputs, BootstrapOfTheMeanRejectsInfinity) {
  const std::vector<double> x = {775.0, 800.0, kInf};
  EXPECT_THROW(bootstrap_mean_ci(x), InputError);
  const std::vector<double> y = {-kInf, 800.0};
  EXPECT_THROW(bootstrap_mean_ci(y), InputError);
}

TEST(NonFiniteInputs, StratifiedBootstrapAndAggregatesRejectInfinity) {
  const Strata s = {{1.0, 2.0}, {3.0, kInf}};
  EXPECT_THROW(stratified_bootstrap_ci(s, iqm_pooled), InputError);
  EXPECT_THROW(iqm_ci(s), InputError);
  const std::vector<double> ok = {1.0, 2.0}, bad = {1.0, kInf};
  EXPECT_THROW(aai_acli_ci(CellSamples{ok, ok, ok, bad}), InputError);
}

TEST(NonFiniteInputs, TwoSampleTestsRejectInfinity) {
  const std::vector<double> x = {1.0, 2.0, kInf}, y = {1.0, 2.0, 3.0};
  EXPECT_THROW(welch_t_test(x, y), InputError);
  EXPECT_THROW(welch_t_test(y, x), InputError);
  EXPECT_THROW(mann_whitney_u(x, y), InputError);
}

}  // namespace
}  // namespace codelevel::stats
