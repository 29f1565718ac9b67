#include "algos/mlp.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(Activation, VectorisedTanhMatchesStdTanh) {
  Matrix x(1, 9);
  x << -400, -20, -3, -0.5, 0, 1e-9, 0.7, 5, 400;
  Matrix y = x;
  apply_activation(Activation::kTanh, y);
  for (int j = 0; j < x.cols(); ++j)
    EXPECT_NEAR(y(0, j), std::tanh(x(0, j)), tol(1e-15)) << x(0, j);
  if constexpr (sizeof(Real) == 4) {
    EXPECT_NEAR(y(0, 5), Real(1e-9), Real(1e-15));  // no cancellation near 0
  }
}

TEST(Activation, ReluAndParse) {
  Matrix x(1, 3);
  x << -1, 0, 2;
  apply_activation(Activation::kRelu, x);
  EXPECT_EQ(x(0, 0), 0);
  EXPECT_EQ(x(0, 2), 2);
  EXPECT_EQ(parse_activation("relu"), Activation::kRelu);
  EXPECT_THROW(parse_activation("sigmoid"), std::invalid_argument);
}

TEST(Mlp, LayoutAndParameterCount) {
  Mlp mlp(11, 3);  // 11*64+64 + 64*64+64 + 64*3+3
  EXPECT_EQ(mlp.num_params(), 11 * 64 + 64 + 64 * 64 + 64 + 64 * 3 + 3);
  EXPECT_EQ(mlp.num_layers(), 3);
  EXPECT_EQ(mlp.bias_offset(0), 11 * 64);
  EXPECT_EQ(mlp.weight_offset(1), 11 * 64 + 64);
}

TEST(Mlp, ForwardHandComputed) {
  // 2 -> 1 (tanh) -> 1: W0 = [1, -2], b0 = 0.5, W1 = [3], b1 = -1.
  Mlp mlp(2, 1, {1});
  Vector p(mlp.num_params());
  p << 1, -2, 0.5, 3, -1;
  Matrix x(2, 1);
  x << 0.3, 0.1;
  MlpWorkspace ws;
  mlp.forward(p.data(), x, ws);
  EXPECT_NEAR(ws.output()(0, 0), 3 * std::tanh(0.3 - 0.2 + 0.5) - 1, tol(1e-14));
}

class MlpGradient : public ::testing::TestWithParam<Activation> {};

TEST_P(MlpGradient, BackwardMatchesFiniteDifferences) {
  Rng rng(7);
  Mlp mlp(4, 3, {6, 5}, GetParam());
  const Vector p = random_vector(mlp.num_params(), rng, 0.7);
  const Matrix x = random_matrix(4, 5, rng);
  const Matrix w = random_matrix(3, 5, rng);  // loss = sum(w ⊙ out)
  MlpWorkspace ws(mlp, 5);
  auto loss = [&](const Vector& q) {
    MlpWorkspace w2;
    mlp.forward(q.data(), x, w2);
    return (w.array() * w2.output().array()).sum();
  };
  mlp.forward(p.data(), x, ws);
  Vector g(mlp.num_params());
  mlp.backward(p.data(), w, ws, g.data());
  // ReLU is piecewise linear (no truncation error), but float32's larger step can cross a kink.
  const Real h = GetParam() == Activation::kRelu ? std::min(kFdStep, Real(1e-3)) : kFdStep;
  const Vector fd = numeric_gradient(loss, p, h);
  EXPECT_LT(max_rel_error(g, fd), fd_tol(1e-7));
  EXPECT_GT(g.norm(), 1e-3);
}

TEST_P(MlpGradient, JvpMatchesFiniteDifferences) {
  Rng rng(11);
  Mlp mlp(3, 2, {5, 4}, GetParam());
  const Vector p = random_vector(mlp.num_params(), rng, 0.8);
  const Vector v = random_vector(mlp.num_params(), rng);
  const Matrix x = random_matrix(3, 6, rng);
  MlpWorkspace ws;
  mlp.forward(p.data(), x, ws);
  mlp.jvp(p.data(), v.data(), ws);
  const Matrix jv = ws.jvp_output();
  const Real h = kFdStep;
  const Vector pp = p + h * v, pm = p - h * v;
  MlpWorkspace a, b;
  mlp.forward(pp.data(), x, a);
  mlp.forward(pm.data(), x, b);
  const Matrix fd = (a.output() - b.output()) / (2 * h);
  EXPECT_LT((jv - fd).cwiseAbs().maxCoeff(), fd_tol(1e-7));
  EXPECT_GT(jv.norm(), 1e-3);
}

TEST_P(MlpGradient, JvpIsAdjointOfBackward) {
  // <u, J v> == <J^T u, v> for any u, v.
  Rng rng(3);
  Mlp mlp(3, 2, {4}, GetParam());
  const Vector p = random_vector(mlp.num_params(), rng);
  const Vector v = random_vector(mlp.num_params(), rng);
  const Matrix x = random_matrix(3, 4, rng);
  const Matrix u = random_matrix(2, 4, rng);
  MlpWorkspace ws;
  mlp.forward(p.data(), x, ws);
  mlp.jvp(p.data(), v.data(), ws);
  const Real lhs = (u.array() * ws.jvp_output().array()).sum();
  Vector jtu(mlp.num_params());
  mlp.backward(p.data(), u, ws, jtu.data());
  EXPECT_NEAR(lhs, jtu.dot(v), tol(1e-12) * (1 + std::abs(lhs)));
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpGradient,
                         ::testing::Values(Activation::kTanh, Activation::kRelu));

}  // namespace
}  // namespace codelevel
