// The paper-era Gaussian (sigma_as_variance): hand-computed log-likelihood, entropy and KL, the
// policy's use of it, and a TRPO step that keeps the paper-era KL inside the trust region. Its
// gradients and Fisher-vector product are checked against finite differences beside [M]'s
// (gaussian_policy_test.cpp, trpo_test.cpp, parameterized over both forms).
#include "algos/paper_era_gaussian.h"

#include <cmath>

#include <gtest/gtest.h>

#include "algos/diag_gaussian.h"
#include "algos/gaussian_policy.h"
#include "algos/trpo_step.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(PaperEraGaussian, HandComputedLogProbEntropyKl) {
  Matrix mu(1, 1), a(1, 1);
  mu << 0.5;
  a << 1.5;
  Vector ls(1);
  ls << std::log(2.0);  // v = 2 read as the variance
  Vector lp(1);
  paper_gaussian_log_prob(mu, ls, a, lp);
  // -(0.5 * 1^2 / 2 + 0.5 log 2pi + log 2); [M] gives -(0.5 * (1/2)^2 + ...).
  EXPECT_NEAR(lp(0), -1.862085713764618, tol(1e-14));

  Vector ls2(2);
  ls2 << std::log(2.0), 0.0;
  // 1/2 (log 2 + 2 (1 + log 2pi)); [M] gives log 2 + (1 + log 2pi).
  EXPECT_NEAR(paper_gaussian_entropy(ls2), 3.184450656689318, tol(1e-14));

  // KL(N(0, var 1) || N(1, var 2)) = 1/2 [log 2 - 1 + 1/2 + 1/2]; same means: 1/2 [log 2 - 1/2].
  Matrix mp(1, 2), mq(1, 2);
  mp << 0.0, 1.0;
  mq << 1.0, 1.0;
  Vector lsp(1), lsq(1), kl(2);
  lsp << 0.0;
  lsq << std::log(2.0);
  paper_gaussian_kl(mp, lsp, mq, lsq, kl);
  EXPECT_NEAR(kl(0), 0.34657359027997264, tol(1e-14));
  EXPECT_NEAR(kl(1), 0.09657359027997264, tol(1e-14));
  paper_gaussian_kl(mp, lsp, mp, lsp, kl);
  EXPECT_NEAR(kl.cwiseAbs().maxCoeff(), 0.0, tol(1e-15));
}

class PaperPolicyFixture : public ::testing::Test {
 protected:
  PaperPolicyFixture() : pol(3, 2, {5, 4}) {
    Rng rng(21);
    pol.params() = random_vector(pol.num_params(), rng, 0.6);
    pol.log_std() << -0.3, 0.4;
    pol.set_sigma_as_variance(true);
    obs = random_matrix(3, 7, rng);
    actions = random_matrix(2, 7, rng);
    weights = random_vector(7, rng);
  }
  GaussianPolicy pol;
  Matrix obs, actions;
  Vector weights;
};

TEST_F(PaperPolicyFixture, PolicyUsesThePaperEraMath) {
  GaussianPolicyWorkspace ws;
  pol.forward(obs, ws);
  Vector lp(7), expected(7);
  pol.log_prob(ws, actions, lp);
  paper_gaussian_log_prob(ws.mean(), pol.log_std(), actions, expected);
  EXPECT_EQ(lp, expected);
  EXPECT_EQ(pol.entropy(), paper_gaussian_entropy(pol.log_std()));
  diag_gaussian_log_prob(ws.mean(), pol.log_std(), actions, expected);
  EXPECT_GT((lp - expected).cwiseAbs().maxCoeff(), 1e-2);  // the switch changes the numbers
}

TEST_F(PaperPolicyFixture, SamplingIsTheSameAndItsLogProbIsThePaperEras) {
  GaussianPolicy m_pol = pol;
  m_pol.set_sigma_as_variance(false);
  Rng rng_p(8), rng_m(8);
  Vector a_p(2), a_m(2);
  const Real lp_p = pol.sample(obs.col(0), rng_p, a_p);
  const Real lp_m = m_pol.sample(obs.col(0), rng_m, a_m);
  EXPECT_EQ(a_p, a_m);  // a = mu + exp(log_std) eps either way
  GaussianPolicyWorkspace ws;
  pol.forward(obs.col(0), ws);
  Vector lp(1);
  pol.log_prob(ws, a_p, lp);
  EXPECT_NEAR(lp_p, lp(0), tol(1e-14));
  EXPECT_GT(std::abs(lp_p - lp_m), 1e-3);
}

TEST(PaperEraGaussian, TrpoStepKeepsThePaperEraKlInsideTheTrustRegion) {
  const int n = 200;
  GaussianPolicy pol(3, 2, {8, 8});
  Rng rng(5);
  pol.initialize(InitScheme::kOrthogonal, rng);
  pol.log_std() << -0.7, -0.5;  // v < 1: the paper-era KL of a mean step is smaller than [M]'s
  pol.set_sigma_as_variance(true);
  const Matrix obs = random_matrix(3, n, rng);
  Matrix act(2, n);
  Vector logp(n), a(2);
  for (int i = 0; i < n; ++i) {
    logp(i) = pol.sample(obs.col(i), rng, a);
    act.col(i) = a;
  }
  const Vector adv = act.row(0).transpose() + 0.1 * random_vector(n, rng);
  Matrix mean0;
  pol.compute_mean(obs, mean0);
  const Vector ls0 = pol.log_std();
  TrpoConfig cfg;
  cfg.max_kl = 0.01;
  Rng fisher_rng(9);
  const TrpoResult r = trpo_step(pol, obs, act, logp, adv, cfg, fisher_rng);
  ASSERT_GE(r.accepted_step, 0);
  EXPECT_GT(r.improvement, 0.0);
  GaussianPolicyWorkspace ws;
  pol.forward(obs, ws);
  Vector kl_p(n), kl_m(n);
  paper_gaussian_kl(mean0, ls0, ws.mean(), pol.log_std(), kl_p);
  diag_gaussian_kl(mean0, ls0, ws.mean(), pol.log_std(), kl_m);
  EXPECT_NEAR(r.kl, kl_p.mean(), tol(1e-14));
  EXPECT_LE(r.kl, cfg.max_kl);
  EXPECT_GT(kl_m.mean(), r.kl);  // the true KL of the accepted step exceeds the one constrained
}

}  // namespace
}  // namespace codelevel
