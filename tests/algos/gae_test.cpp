#include "algos/gae.h"
#include "test_util.h"

#include <gtest/gtest.h>

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(Gae, ThreeStepsWithDoneHandComputed) {
  // gamma 0.9, lambda 0.8; the episode ends after step 1; step 2 is the (not done) last step,
  // whose next value is replaced by V(s_2).
  Vector r(3), v(3), nd(3);
  r << 1, 2, 3;
  v << 0.5, 1.0, 1.5;
  nd << 1, 0, 1;
  Vector adv, tgt;
  compute_gae(r, v, nd, 0.9, 0.8, adv, tgt);
  // d2 = 3 + 0.9*1.5 - 1.5 = 2.85 ; d1 = 2 - 1 = 1 ; d0 = 1 + 0.9*1.0 - 0.5 = 1.4
  // A2 = 2.85 ; A1 = 1 ; A0 = 1.4 + 0.72 * 1 = 2.12
  EXPECT_NEAR(adv(2), 2.85, tol(1e-14));
  EXPECT_NEAR(adv(1), 1.0, tol(1e-14));
  EXPECT_NEAR(adv(0), 2.12, tol(1e-14));
  EXPECT_NEAR(tgt(0), 2.62, tol(1e-14));
  EXPECT_NEAR(tgt(1), 2.0, tol(1e-14));
  EXPECT_NEAR(tgt(2), 4.35, tol(1e-14));

  Vector ret;
  discounted_returns(r, nd, 0.9, ret);
  EXPECT_NEAR(ret(2), 3.0, tol(1e-14));
  EXPECT_NEAR(ret(1), 2.0, tol(1e-14));
  EXPECT_NEAR(ret(0), 2.8, tol(1e-14));
}

TEST(Gae, LastStepDoneDoesNotBootstrap) {
  Vector r(2), v(2), nd(2);
  r << 1, 1;
  v << 0.0, 5.0;
  nd << 1, 0;
  Vector adv, tgt;
  compute_gae(r, v, nd, 0.99, 0.95, adv, tgt);
  EXPECT_NEAR(adv(1), 1.0 - 5.0, tol(1e-14));
  EXPECT_NEAR(adv(0), 1.0 + 0.99 * 5.0 - 0.0 + 0.99 * 0.95 * (-4.0), tol(1e-13));
}

}  // namespace
}  // namespace codelevel
