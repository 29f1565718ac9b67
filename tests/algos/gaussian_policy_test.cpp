#include "algos/gaussian_policy.h"

#include <cmath>

#include <gtest/gtest.h>

#include "algos/diag_gaussian.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(DiagGaussian, HandComputedLogProbEntropyKl) {
  Matrix mu(1, 1), a(1, 1);
  mu << 0.5;
  a << 1.5;
  Vector ls(1);
  ls << std::log(2.0);
  Vector lp(1);
  diag_gaussian_log_prob(mu, ls, a, lp);
  // -(0.5 * (1/2)^2 + 0.5 log 2pi + log 2)
  EXPECT_NEAR(lp(0), -1.737085713764618, tol(1e-14));

  Vector ls2(2);
  ls2 << std::log(2.0), 0.0;
  EXPECT_NEAR(diag_gaussian_entropy(ls2), 3.5310242469692907, tol(1e-14));

  // KL(N(0,1) || N(1, 2^2)) = 1/2 [2 log 2 - 1 + 1/4 + 1/4]
  Matrix mp(1, 2), mq(1, 2);
  mp << 0.0, 1.0;
  mq << 1.0, 1.0;
  Vector lsp(1), lsq(1), kl(2);
  lsp << 0.0;
  lsq << std::log(2.0);
  diag_gaussian_kl(mp, lsp, mq, lsq, kl);
  EXPECT_NEAR(kl(0), 0.4431471805599453, tol(1e-14));
  EXPECT_NEAR(kl(1), 0.5 * (2 * std::log(2.0) - 1 + 0.25), tol(1e-14));
  diag_gaussian_kl(mp, lsp, mp, lsp, kl);
  EXPECT_NEAR(kl.cwiseAbs().maxCoeff(), 0.0, tol(1e-15));
}

// Parameter: sigma_as_variance (false = [M]'s math, true = the paper-era code's).
class PolicyFixture : public ::testing::TestWithParam<bool> {
 protected:
  PolicyFixture() : pol(3, 2, {5, 4}) {
    Rng rng(21);
    pol.params() = random_vector(pol.num_params(), rng, 0.6);
    pol.log_std() << -0.3, 0.4;
    pol.set_sigma_as_variance(GetParam());
    obs = random_matrix(3, 7, rng);
    actions = random_matrix(2, 7, rng);
    weights = random_vector(7, rng);
  }
  GaussianPolicy pol;
  Matrix obs, actions;
  Vector weights;
};

TEST_P(PolicyFixture, WeightedLogProbGradientMatchesFiniteDifferences) {
  const Real c = 0.37;
  auto f = [&](const Vector& q) {
    GaussianPolicy p2 = pol;
    p2.params() = q;
    GaussianPolicyWorkspace ws;
    p2.forward(obs, ws);
    Vector lp(7);
    p2.log_prob(ws, actions, lp);
    return weights.dot(lp) + c * p2.entropy();
  };
  GaussianPolicyWorkspace ws;
  pol.forward(obs, ws);
  Vector g(pol.num_params());
  pol.weighted_log_prob_gradient(ws, actions, weights, c, g);
  const Vector fd = numeric_gradient(f, pol.params());
  EXPECT_LT(max_rel_error(g, fd), fd_tol(1e-7));
  EXPECT_GT(g.tail(2).norm(), 1e-3);
}

TEST_P(PolicyFixture, KlGradientMatchesFiniteDifferences) {
  Rng rng(4);
  const Matrix old_mean = random_matrix(2, 7, rng);
  Vector old_ls(2);
  old_ls << 0.2, -0.1;
  auto f = [&](const Vector& q) {
    GaussianPolicy p2 = pol;
    p2.params() = q;
    GaussianPolicyWorkspace ws;
    p2.forward(obs, ws);
    Vector kl(7);
    p2.kl(old_mean, old_ls, ws, kl);
    return kl.mean();
  };
  GaussianPolicyWorkspace ws;
  pol.forward(obs, ws);
  Vector g(pol.num_params());
  pol.kl_gradient(ws, old_mean, old_ls, g);
  EXPECT_LT(max_rel_error(g, numeric_gradient(f, pol.params())), fd_tol(1e-7));
}

TEST_P(PolicyFixture, SampleLogProbConsistentWithBatchLogProb) {
  Rng rng(8);
  Vector a(2);
  const Real lp = pol.sample(obs.col(0), rng, a);
  GaussianPolicyWorkspace ws;
  pol.forward(obs.col(0), ws);
  Vector lp2(1);
  pol.log_prob(ws, a, lp2);
  EXPECT_NEAR(lp, lp2(0), tol(1e-14));
  Vector m(2);
  pol.mean_action(obs.col(0), m);
  EXPECT_LT((m - ws.mean().col(0)).norm(), tol(1e-15));
}

INSTANTIATE_TEST_SUITE_P(BothGaussianForms, PolicyFixture, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "SigmaAsVariance" : "Released";
                         });

TEST(GaussianPolicy, RolloutLogProbsEqualMinibatchLogProbsBitForBit) {
  // Humanoid-v2's shapes: log-probs recorded one sample at a time (the rollout) equal those of
  // the same samples evaluated as one 64-column minibatch, so PPO's first ratios are exactly 1.
  Rng rng(31);
  GaussianPolicy pol(376, 17);
  pol.initialize(InitScheme::kOrthogonal, rng);
  const Matrix obs = random_matrix(376, 64, rng);
  Matrix actions(17, 64);
  Vector sampled(64), a(17);
  for (int j = 0; j < 64; ++j) {
    sampled(j) = pol.sample(obs.col(j), rng, a);
    actions.col(j) = a;
  }
  GaussianPolicyWorkspace ws;
  pol.forward(obs, ws);
  Vector batch(64);
  pol.log_prob(ws, actions, batch);
  for (int j = 0; j < 64; ++j) ASSERT_EQ(sampled(j), batch(j)) << j;
}

TEST(GaussianPolicy, SamplingDeterminism) {
  GaussianPolicy pol(4, 3);
  Rng init(1);
  pol.initialize(InitScheme::kOrthogonal, init);
  Vector obs(4);
  obs << 0.1, -0.2, 0.3, 0.5;
  auto draw = [&](std::uint64_t seed) {
    Rng rng(seed);
    Matrix out(3, 5);
    Vector a(3);
    for (int k = 0; k < 5; ++k) {
      pol.sample(obs, rng, a);
      out.col(k) = a;
    }
    return out;
  };
  EXPECT_EQ(draw(42), draw(42));
  EXPECT_GT((draw(42) - draw(43)).norm(), 0.1);
}

TEST(GaussianPolicy, SampleStatistics) {
  // With zero mean-net parameters mu = 0; log_std = log 0.5 -> actions ~ N(0, 0.25).
  GaussianPolicy pol(2, 1, {3});
  pol.log_std() << std::log(0.5);
  Rng rng(5);
  Vector obs = Vector::Zero(2), a(1);
  Real sum = 0, sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    pol.sample(obs, rng, a);
    sum += a(0);
    sq += a(0) * a(0);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(sq / n, 0.25, 0.01);
}

}  // namespace
}  // namespace codelevel
