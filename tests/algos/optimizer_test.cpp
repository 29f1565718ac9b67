#include <gtest/gtest.h>

#include "algos/adam.h"
#include "algos/gradient_clipping.h"
#include "algos/optimizer.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(Adam, TwoStepsOnQuadraticHandComputed) {
  // f(x) = x^2, grad 2x, x0 = 1, lr 0.1, eps 1e-8.
  // t=1: m=0.2, v=0.004, x = 1 - (0.1/0.1) * 0.2 / (sqrt(0.004)/sqrt(0.001) + 1e-8)
  // t=2: g=1.800000001, m=0.36, v=0.007236, x -= (0.1/0.19) * m / (sqrt(v/0.001999) + 1e-8)
  Adam adam(1, {0.1, 0.9, 0.999, 1e-8});
  Vector x(1);
  x << 1.0;
  adam.step(x, 2 * x);
  EXPECT_NEAR(x(0), 0.9000000005, tol(1e-15));
  adam.step(x, 2 * x);
  EXPECT_NEAR(x(0), 0.8004122286917927, tol(1e-14));
  EXPECT_EQ(adam.step_count(), 2);
  EXPECT_NEAR(adam.first_moment()(0), 0.3600000001, tol(1e-15));
  EXPECT_NEAR(adam.second_moment()(0), 0.0072360000036, tol(1e-15));
}

TEST(Adam, StateRoundTripAndLearningRate) {
  Adam a(2, {0.01, 0.9, 0.999, 1e-5});
  Vector x = Vector::Ones(2), g(2);
  g << 1.0, -3.0;
  a.step(x, g);
  Adam b(2, {0.01, 0.9, 0.999, 1e-5});
  b.set_state(a.first_moment(), a.second_moment(), a.step_count());
  Vector xa = x, xb = x;
  a.set_learning_rate(0.005);
  b.set_learning_rate(0.005);
  a.step(xa, g);
  b.step(xb, g);
  EXPECT_EQ(xa, xb);
  EXPECT_NEAR(x(0) - xa(0), 0.005, 1e-6);  // constant gradient: step ~ lr
  EXPECT_THROW(b.set_state(Vector::Zero(3), Vector::Zero(3), 1), std::invalid_argument);
}

TEST(Optimizer, SgdStep) {
  Optimizer opt(OptimizerKind::kSgd, 2, {0.5});
  Vector x(2), g(2);
  x << 1.0, 2.0;
  g << 2.0, -4.0;
  opt.step(x, g);
  EXPECT_EQ(x(0), 0.0);
  EXPECT_EQ(x(1), 4.0);
  opt.set_learning_rate(0.25);
  EXPECT_EQ(opt.learning_rate(), 0.25);
}

TEST(GradientClipping, GlobalNorm) {
  Vector g(2);
  g << 3.0, 4.0;
  EXPECT_EQ(clip_gradient_norm(g, 10.0), 5.0);
  EXPECT_EQ(g(0), 3.0);
  EXPECT_EQ(clip_gradient_norm(g, -1.0), 5.0);  // off
  EXPECT_EQ(g(1), 4.0);
  EXPECT_EQ(clip_gradient_norm(g, 1.0), 5.0);
  EXPECT_NEAR(g(0), 3.0 / (5.0 + 1e-6), tol(1e-15));
  EXPECT_NEAR(g.norm(), 5.0 / (5.0 + 1e-6), tol(1e-15));
}

}  // namespace
}  // namespace codelevel
