#include "algos/initialization.h"

#include <cmath>

#include <gtest/gtest.h>

#include "algos/gaussian_policy.h"
#include "algos/value_function.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(Initialization, OrthogonalTallAndWide) {
  Rng rng(1);
  Matrix tall(64, 11), wide(3, 64);
  orthogonal_fill(tall, std::sqrt(2.0), rng);
  orthogonal_fill(wide, 0.01, rng);
  EXPECT_LT((tall.transpose() * tall - 2.0 * Matrix::Identity(11, 11)).cwiseAbs().maxCoeff(),
            tol(1e-12));
  EXPECT_LT((wide * wide.transpose() - 1e-4 * Matrix::Identity(3, 3)).cwiseAbs().maxCoeff(),
            tol(1e-15));
  Matrix sq(64, 64);
  orthogonal_fill(sq, 1.0, rng);
  EXPECT_LT((sq.transpose() * sq - Matrix::Identity(64, 64)).cwiseAbs().maxCoeff(), tol(1e-12));
}

TEST(Initialization, PolicyOrthogonalGainsAndZeroBiases) {
  Rng rng(5);
  GaussianPolicy pol(11, 3);
  pol.params().setConstant(7.0);  // must be overwritten everywhere
  pol.initialize(InitScheme::kOrthogonal, rng);
  const Mlp& net = pol.mean_net();
  const Real* p = pol.params().data();
  for (int l = 0; l < net.num_layers(); ++l) EXPECT_EQ(net.bias(p, l).cwiseAbs().maxCoeff(), 0.0);
  const Matrix w0 = net.weight(p, 0), w1 = net.weight(p, 1), w2 = net.weight(p, 2);
  EXPECT_LT((w0.transpose() * w0 - 2.0 * Matrix::Identity(11, 11)).cwiseAbs().maxCoeff(),
            tol(1e-12));
  EXPECT_LT((w1.transpose() * w1 - 2.0 * Matrix::Identity(64, 64)).cwiseAbs().maxCoeff(),
            tol(1e-12));
  EXPECT_LT((w2 * w2.transpose() - 1e-4 * Matrix::Identity(3, 3)).cwiseAbs().maxCoeff(),
            tol(1e-15));
  EXPECT_EQ(pol.log_std().cwiseAbs().maxCoeff(), 0.0);
}

TEST(Initialization, ValueHeadGainOne) {
  Rng rng(2);
  ValueFunction vf(17);
  vf.initialize(InitScheme::kOrthogonal, rng);
  const Matrix w2 = vf.net().weight(vf.params().data(), 2);  // 1 x 64
  EXPECT_NEAR(w2.squaredNorm(), 1.0, tol(1e-12));
}

TEST(Initialization, XavierBounds) {
  Rng rng(3);
  Mlp mlp(11, 3);
  Vector p = Vector::Constant(mlp.num_params(), 5.0);
  initialize_mlp(mlp, p.data(), InitScheme::kXavier, kHiddenGain, kPolicyHeadGain, rng);
  for (int l = 0; l < mlp.num_layers(); ++l) {
    const Real bound = std::sqrt(6.0 / (mlp.layer_in(l) + mlp.layer_out(l)));
    const Matrix w = mlp.weight(p.data(), l);
    EXPECT_LE(w.cwiseAbs().maxCoeff(), bound);
    EXPECT_GT(w.cwiseAbs().maxCoeff(), 0.8 * bound);  // gain 1, not the layer gain
    EXPECT_NEAR(w.mean(), 0.0, 0.2 * bound);
    EXPECT_EQ(mlp.bias(p.data(), l).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(Initialization, SeedDeterminism) {
  Mlp mlp(4, 2);
  Vector a(mlp.num_params()), b(mlp.num_params()), c(mlp.num_params());
  Rng r1(9), r2(9), r3(10);
  initialize_mlp(mlp, a.data(), InitScheme::kOrthogonal, kHiddenGain, 1.0, r1);
  initialize_mlp(mlp, b.data(), InitScheme::kOrthogonal, kHiddenGain, 1.0, r2);
  initialize_mlp(mlp, c.data(), InitScheme::kOrthogonal, kHiddenGain, 1.0, r3);
  EXPECT_EQ(a, b);
  EXPECT_GT((a - c).norm(), 1.0);
  EXPECT_EQ(parse_init_scheme("xavier"), InitScheme::kXavier);
  EXPECT_THROW(parse_init_scheme("he"), InputError);
}

}  // namespace
}  // namespace codelevel
