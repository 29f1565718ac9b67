// The divergence check treats every non-finite metric (NaN, +inf, -inf) as divergence, so such a
// run is stored as failed with a reason naming the field, its value and the iteration.
#include <gtest/gtest.h>

#include <limits>

#include "harness/divergence_check.h"

namespace codelevel::harness {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

IterationMetrics healthy() {
  IterationMetrics m;
  m.iteration = 3;
  m.mean_return = 812.5;
  m.policy_loss = -0.01;
  m.value_loss = 12.0;
  m.entropy = 1.4;
  m.mean_std = 0.9;
  m.policy_lr = 3e-4;
  m.value_lr = 1e-4;
  return m;
}

TEST(DivergenceCheck, FiniteMetricsAreNotDivergence) {
  EXPECT_EQ(divergence_reason(healthy()), "");
  IterationMetrics m = healthy();
  m.mean_return = -1.0;  // no episode finished: the sentinel, not divergence
  EXPECT_EQ(divergence_reason(m), "");
}

TEST(DivergenceCheck, InfiniteMeanReturnIsDivergence) {
  IterationMetrics m = healthy();
  m.mean_return = kInf;
  EXPECT_EQ(divergence_reason(m), "non-finite mean_return (inf) at iteration 3");
  m.mean_return = -kInf;
  EXPECT_EQ(divergence_reason(m), "non-finite mean_return (-inf) at iteration 3");
}

TEST(DivergenceCheck, NanAndInfiniteLossesAndDiagnosticsAreDivergence) {
  IterationMetrics m = healthy();
  m.value_loss = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(divergence_reason(m), "non-finite value_loss (nan) at iteration 3");
  m = healthy();
  m.has_diagnostics = true;
  m.diagnostics.heldout.max_ratio = kInf;
  EXPECT_EQ(divergence_reason(m), "non-finite diagnostics.heldout.max_ratio (inf) at iteration 3");
}

}  // namespace
}  // namespace codelevel::harness
