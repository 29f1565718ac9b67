#include "algos/mlp.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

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
  EXPECT_THROW(parse_activation("sigmoid"), InputError);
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

// Forward and backward of an Mlp in double with Eigen's own products: the oracle for the real
// layer shapes (376 -> 64 -> 64 -> 17 and 11 -> 64 -> 64 -> 3), where the finite-difference
// tests above would need thousands of evaluations.
struct DoubleReference {
  Eigen::MatrixXd output;
  Eigen::VectorXd grad;
};

DoubleReference double_reference(const Mlp& mlp, const Vector& params, const Matrix& x,
                                 const Matrix& d_out) {
  const Eigen::VectorXd p = params.cast<double>();
  std::vector<Eigen::MatrixXd> acts{x.cast<double>()};
  auto w = [&](int l) {
    return Eigen::Map<const Eigen::MatrixXd>(p.data() + mlp.weight_offset(l), mlp.layer_out(l),
                                             mlp.layer_in(l));
  };
  auto b = [&](int l) {
    return Eigen::Map<const Eigen::VectorXd>(p.data() + mlp.bias_offset(l), mlp.layer_out(l));
  };
  const int L = mlp.num_layers();
  for (int l = 0; l < L; ++l) {
    Eigen::MatrixXd z = w(l) * acts.back();
    z.colwise() += b(l);
    if (l + 1 < L) z = z.array().tanh().matrix();
    acts.push_back(z);
  }
  DoubleReference ref{acts.back(), Eigen::VectorXd::Zero(mlp.num_params())};
  Eigen::MatrixXd d = d_out.cast<double>();
  for (int l = L - 1; l >= 0; --l) {
    Eigen::Map<Eigen::MatrixXd>(ref.grad.data() + mlp.weight_offset(l), mlp.layer_out(l),
                                mlp.layer_in(l)) = d * acts[l].transpose();
    ref.grad.segment(mlp.bias_offset(l), mlp.layer_out(l)) = d.rowwise().sum();
    if (l > 0) d = ((w(l).transpose() * d).array() * (1 - acts[l].array().square())).matrix();
  }
  return ref;
}

class MlpRealShapes : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(MlpRealShapes, ForwardAndBackwardMatchDoubleReference) {
  const auto [in, out] = GetParam();
  Rng rng(11);
  Mlp mlp(in, out);
  const Vector p = random_vector(mlp.num_params(), rng, 0.1);
  const Matrix x = random_matrix(in, 64, rng);
  const Matrix d_out = random_matrix(out, 64, rng);
  MlpWorkspace ws;
  mlp.forward(p.data(), x, ws);
  Vector grad(mlp.num_params());
  mlp.backward(p.data(), d_out, ws, grad.data());
  const DoubleReference ref = double_reference(mlp, p, x, d_out);
  EXPECT_LE((ws.output().cast<double>() - ref.output).cwiseAbs().maxCoeff(),
            tol(1e-12) * (1 + ref.output.cwiseAbs().maxCoeff()));
  EXPECT_LE((grad.cast<double>() - ref.grad).cwiseAbs().maxCoeff(),
            tol(1e-11) * (1 + ref.grad.cwiseAbs().maxCoeff()));
}

TEST_P(MlpRealShapes, ASampleAloneGivesTheSameBitsAsInABatch) {
  // The products sum over the inner dimension in one fixed order whatever the batch size, so a
  // rollout's batch-1 forward and the update's minibatch forward agree exactly (PPO's first
  // ratio is exactly 1).
  const auto [in, out] = GetParam();
  Rng rng(12);
  Mlp mlp(in, out);
  const Vector p = random_vector(mlp.num_params(), rng, 0.1);
  const Matrix x = random_matrix(in, 64, rng);
  MlpWorkspace batch, single;
  mlp.forward(p.data(), x, batch);
  for (int j = 0; j < 64; ++j) {
    mlp.forward(p.data(), x.col(j), single);
    for (int i = 0; i < out; ++i) ASSERT_EQ(single.output()(i, 0), batch.output()(i, j)) << j;
  }
}

INSTANTIATE_TEST_SUITE_P(HopperAndHumanoid, MlpRealShapes,
                         ::testing::Values(std::make_pair(11, 3), std::make_pair(376, 17),
                                           std::make_pair(376, 1)));

}  // namespace
}  // namespace codelevel
