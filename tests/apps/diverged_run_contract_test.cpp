// The report's test for a diverged run (report/diverged_run.h) reads the failure reason the
// harness stores (harness/divergence_check.h): every reason the harness writes for a non-finite
// metric is recognised, and a failure of another kind is not.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "harness/divergence_check.h"
#include "report/diverged_run.h"

namespace codelevel {
namespace {

TEST(DivergedRunContract, TheHarnessReasonsForNonFiniteMetricsAreDivergences) {
  IterationMetrics m;
  m.iteration = 3;
  m.mean_return = std::numeric_limits<double>::infinity();
  const std::string inf = harness::divergence_reason(m);
  ASSERT_FALSE(inf.empty());
  EXPECT_TRUE(report::is_divergence_reason(inf)) << inf;
  m.mean_return = 10.0;
  m.value_loss = std::nan("");
  const std::string nan = harness::divergence_reason(m);
  ASSERT_FALSE(nan.empty());
  EXPECT_TRUE(report::is_divergence_reason(nan)) << nan;
  EXPECT_FALSE(report::is_divergence_reason(
      "cannot resume run x: checkpoint seal mismatch (not resumed; --retry-failed trains it "
      "from scratch)"));
  EXPECT_FALSE(report::is_divergence_reason(""));
}

}  // namespace
}  // namespace codelevel
