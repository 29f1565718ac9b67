#include "algos/ppo_loss.h"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "algos/diag_gaussian.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(PpoLoss, TwoSamplesHandComputed) {
  // mu = 0 (zero net), sigma = 1, actions 0 -> log pi = -0.5 log 2pi for both samples.
  GaussianPolicy pol(2, 1, {3});
  Matrix obs = Matrix::Ones(2, 2), act = Matrix::Zero(1, 2);
  const Real lp = -0.5 * kLog2Pi;
  Vector old_lp(2), adv(2);
  old_lp << lp - std::log(1.5), lp - std::log(0.5);  // ratios 1.5 and 0.5
  adv << 3.0, 1.0;                                   // normalised: (+1, -1) / (sqrt 2 + 1e-8)
  PpoLoss loss({0.2, 0.01});
  Vector g(pol.num_params());
  const auto res = loss.evaluate(pol, obs, act, old_lp, adv, g);
  // min(1.5 A, 1.2 A) = 1.2/sqrt2 ; min(-0.5/sqrt2, -0.8/sqrt2) = -0.8/sqrt2
  const Real an = 1.0 / (std::sqrt(2.0) + 1e-8);
  const Real surrogate = 0.5 * (1.2 * an - 0.8 * an);
  const Real entropy = 0.5 * (1 + kLog2Pi);
  EXPECT_NEAR(res.surrogate, surrogate, tol(1e-14));
  EXPECT_NEAR(res.surrogate, 0.14142135523730948, tol(1e-14));
  EXPECT_NEAR(res.entropy, entropy, tol(1e-14));
  EXPECT_NEAR(res.loss, -surrogate - 0.01 * entropy, tol(1e-14));
  EXPECT_NEAR(res.loss, -0.1556107405693562, tol(1e-14));
  EXPECT_EQ(res.clip_fraction, 1.0);
  EXPECT_NEAR(res.max_ratio, 1.5, tol(1e-14));
  // Both samples are on the clipped branch: only the entropy term has a gradient.
  EXPECT_EQ(g.head(pol.mean_net().num_params()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(g(pol.num_params() - 1), -0.01, tol(1e-15));
}

TEST(PpoLoss, UnclippedSampleHasGradient) {
  // Same setup but ratios inside the clip range: d loss / d log_std = -(1/B) sum r_i A_i (z^2-1)
  // with z = 0, i.e. +mean(r A).
  GaussianPolicy pol(2, 1, {3});
  Matrix obs = Matrix::Ones(2, 2), act = Matrix::Zero(1, 2);
  const Real lp = -0.5 * kLog2Pi;
  Vector old_lp(2), adv(2);
  old_lp << lp - std::log(1.1), lp - std::log(0.9);
  adv << 1.0, -1.0;
  PpoLoss loss({0.2, 0.0});
  Vector g(pol.num_params());
  const auto res = loss.evaluate(pol, obs, act, old_lp, adv, g);
  const Real an = 1.0 / (std::sqrt(2.0) + 1e-8);
  EXPECT_NEAR(res.surrogate, 0.5 * (1.1 * an - 0.9 * an), tol(1e-14));
  EXPECT_EQ(res.clip_fraction, 0.0);
  EXPECT_NEAR(g(pol.num_params() - 1), 0.5 * (1.1 * an - 0.9 * an), tol(1e-14));
}

class PpoGradient : public ::testing::TestWithParam<Real> {};

TEST_P(PpoGradient, MatchesFiniteDifferences) {
  const Real clip_eps = GetParam();
  Rng rng(31);
  GaussianPolicy pol(3, 2, {6, 5});
  pol.params() = random_vector(pol.num_params(), rng, 0.5);
  pol.log_std() << -0.2, 0.3;
  const int n = 40;
  const Matrix obs = random_matrix(3, n, rng);
  Matrix act(2, n);
  Vector lp(n);
  for (int i = 0; i < n; ++i) {
    Vector a(2);
    lp(i) = pol.sample(obs.col(i), rng, a);
    act.col(i) = a;
  }
  const Vector old_lp = lp + random_vector(n, rng, 0.3);  // mixes clipped and unclipped samples
  const Vector adv = random_vector(n, rng, 2.0);
  PpoLossConfig cfg{clip_eps, -0.013};
  PpoLoss loss(cfg);
  Vector g(pol.num_params());
  const auto res = loss.evaluate(pol, obs, act, old_lp, adv, g);
  if (clip_eps < 1) {
    EXPECT_GT(res.clip_fraction, 0.1);
    EXPECT_LT(res.clip_fraction, 0.9);
  } else {
    EXPECT_EQ(res.clip_fraction, 0.0);
  }
  auto f = [&](const Vector& q) {
    GaussianPolicy p2 = pol;
    p2.params() = q;
    PpoLoss l2(cfg);
    Vector g2(pol.num_params());
    return l2.evaluate(p2, obs, act, old_lp, adv, g2).loss;
  };
  EXPECT_LT(max_rel_error(g, numeric_gradient(f, pol.params())), fd_tol(1e-7));

  // The index overload on a permutation gives the same loss as the gathered minibatch.
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  rng.shuffle(idx);
  std::vector<int> half(idx.begin(), idx.begin() + n / 2);
  Matrix obs_h(3, n / 2), act_h(2, n / 2);
  Vector old_h(n / 2), adv_h(n / 2);
  for (int i = 0; i < n / 2; ++i) {
    obs_h.col(i) = obs.col(half[i]);
    act_h.col(i) = act.col(half[i]);
    old_h(i) = old_lp(half[i]);
    adv_h(i) = adv(half[i]);
  }
  Vector g_idx(pol.num_params()), g_h(pol.num_params());
  const Real l_idx = loss.evaluate(pol, obs, act, old_lp, adv, half, g_idx).loss;
  const Real l_h = loss.evaluate(pol, obs_h, act_h, old_h, adv_h, g_h).loss;
  EXPECT_EQ(l_idx, l_h);
  EXPECT_EQ(g_idx, g_h);
}

INSTANTIATE_TEST_SUITE_P(ClipRegimes, PpoGradient, ::testing::Values(0.2, 1e32));

}  // namespace
}  // namespace codelevel
