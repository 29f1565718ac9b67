#include "algos/value_loss.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

// Value net with all parameters 0 except the output bias = 1, so V(s) = 1 for every state.
ValueFunction constant_value_net() {
  ValueFunction vf(2, {3});
  vf.params()(vf.net().bias_offset(1)) = 1.0;
  return vf;
}

TEST(ValueLoss, HandComputedWithAndWithoutClipping) {
  ValueFunction vf = constant_value_net();
  const Matrix obs = Matrix::Ones(2, 3);
  Vector targets(3), old_v(3), nd(3);
  targets << 2.0, 0.0, 100.0;
  old_v << 0.5, 1.1, 0.0;
  nd << 1, 1, 0;  // third sample is a done transition: excluded
  Vector g(vf.num_params());
  const int bias = vf.net().bias_offset(1);

  ValueLoss clipped({true, 0.2});
  // s1: V - Vold = 0.5 -> Vclip = 0.7: max(1, 1.69) = 1.69 ; s2: Vclip = V: 1.0
  auto r = clipped.evaluate(vf, obs, targets, old_v, nd, g);
  EXPECT_NEAR(r.loss, (1.69 + 1.0) / 2, tol(1e-14));
  EXPECT_EQ(r.num_kept, 2);
  // s1 is on the clipped branch with the clamp active: no gradient; s2: 2 (1 - 0) / 2.
  EXPECT_NEAR(g(bias), 1.0, tol(1e-14));

  ValueLoss plain({false, 0.2});
  r = plain.evaluate(vf, obs, targets, old_v, nd, g);
  EXPECT_NEAR(r.loss, (1.0 + 1.0) / 2, tol(1e-14));
  EXPECT_NEAR(g(bias), (2 * (1.0 - 2.0) + 2 * (1.0 - 0.0)) / 2, tol(1e-14));
  EXPECT_NEAR(plain.loss_only(vf, obs, targets, old_v, nd).loss, 1.0, tol(1e-14));
}

TEST(ValueLoss, PaperEraSignedMaxKeepsTheLargerSignedResidual) {
  ValueFunction vf = constant_value_net();  // V = 1
  const Matrix obs = Matrix::Ones(2, 3);
  Vector targets(3), old_v(3), nd(3);
  targets << 2.0, 0.0, 1.5;
  old_v << 0.5, 1.1, 2.0;
  nd << 1, 1, 1;
  Vector g(vf.num_params());
  const int bias = vf.net().bias_offset(1);
  // Residuals (unclipped, clipped): s1 (-1, -1.3), s2 (1, 1), s3 (-0.5, +0.3), Vclip = 0.7, 1, 1.8.
  ValueLoss released({true, 0.2, false});
  auto r = released.evaluate(vf, obs, targets, old_v, nd, g);
  // Larger square: s1 clipped 1.69 (clamp active, no gradient), s2 1, s3 unclipped 0.25.
  EXPECT_NEAR(r.loss, (1.69 + 1.0 + 0.25) / 3, tol(1e-14));
  EXPECT_NEAR(g(bias), (0.0 + 2.0 - 1.0) / 3, tol(1e-14));
  ValueLoss paper({true, 0.2, true});
  r = paper.evaluate(vf, obs, targets, old_v, nd, g);
  // Larger signed residual: s1 unclipped -1 -> 1, s2 1, s3 clipped +0.3 -> 0.09 (clamp active).
  EXPECT_NEAR(r.loss, (1.0 + 1.0 + 0.09) / 3, tol(1e-14));
  EXPECT_NEAR(g(bias), (-2.0 + 2.0 + 0.0) / 3, tol(1e-14));
  ValueLoss paper_off({false, 0.2, true});  // acts only with clipping on
  r = paper_off.evaluate(vf, obs, targets, old_v, nd, g);
  EXPECT_NEAR(r.loss, (1.0 + 1.0 + 0.25) / 3, tol(1e-14));
}

TEST(ValueLoss, AllDoneGivesZero) {
  ValueFunction vf = constant_value_net();
  Vector targets = Vector::Constant(2, 3.0), old_v = Vector::Zero(2), nd = Vector::Zero(2);
  Vector g = Vector::Constant(vf.num_params(), 9.0);
  const auto r = ValueLoss().evaluate(vf, Matrix::Ones(2, 2), targets, old_v, nd, g);
  EXPECT_EQ(r.loss, 0.0);
  EXPECT_EQ(r.num_kept, 0);
  EXPECT_EQ(g.cwiseAbs().maxCoeff(), 0.0);
}

TEST(ValueLoss, IndexedMinibatchEqualsGatheredCopyBitForBit) {
  // The index overload reads the rollout's columns in place; it must give exactly the loss and
  // gradient of the gathered minibatch (Humanoid-v2's 376-dim observations, 64 of 300 samples).
  Rng rng(23);
  ValueFunction vf(376);
  vf.params() = random_vector(vf.num_params(), rng, 0.05);
  const int n = 300, b = 64;
  const Matrix obs = random_matrix(376, n, rng);
  const Vector old_v = random_vector(n, rng), targets = random_vector(n, rng);
  Vector nd = Vector::Ones(n);
  nd(7) = 0;
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  rng.shuffle(idx);
  idx.resize(b);
  Matrix obs_b(376, b);
  Vector old_b(b), targets_b(b), nd_b(b);
  for (int i = 0; i < b; ++i) {
    obs_b.col(i) = obs.col(idx[i]);
    old_b(i) = old_v(idx[i]);
    targets_b(i) = targets(idx[i]);
    nd_b(i) = nd(idx[i]);
  }
  ValueLoss loss(ValueLossConfig{true, 0.2});
  Vector g_idx(vf.num_params()), g_b(vf.num_params());
  const Real l_idx = loss.evaluate(vf, obs, targets, old_v, nd, idx, g_idx).loss;
  const Real l_b = loss.evaluate(vf, obs_b, targets_b, old_b, nd_b, g_b).loss;
  EXPECT_EQ(l_idx, l_b);
  EXPECT_EQ(g_idx, g_b);
}

class ValueGradient : public ::testing::TestWithParam<bool> {};

TEST_P(ValueGradient, MatchesFiniteDifferences) {
  Rng rng(17);
  ValueFunction vf(4, {6, 5});
  vf.params() = random_vector(vf.num_params(), rng, 0.5);
  const int n = 30;
  const Matrix obs = random_matrix(4, n, rng);
  Vector v;
  vf.predict(obs, v);
  const Vector old_v = v + random_vector(n, rng, 0.3);
  const Vector targets = v + random_vector(n, rng, 1.0);
  Vector nd = Vector::Ones(n);
  nd(3) = nd(11) = 0;
  const ValueLossConfig cfg{GetParam(), 0.2};
  ValueLoss loss(cfg);
  Vector g(vf.num_params());
  loss.evaluate(vf, obs, targets, old_v, nd, g);
  auto f = [&](const Vector& q) {
    ValueFunction v2 = vf;
    v2.params() = q;
    return ValueLoss(cfg).loss_only(v2, obs, targets, old_v, nd).loss;
  };
  EXPECT_LT(max_rel_error(g, numeric_gradient(f, vf.params())), fd_tol(1e-7));
  EXPECT_GT(g.norm(), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Clipping, ValueGradient, ::testing::Values(true, false));

}  // namespace
}  // namespace codelevel
