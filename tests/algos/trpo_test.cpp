#include <cmath>
#include <limits>
#include <set>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

#include "algos/conjugate_gradient.h"
#include "algos/diag_gaussian.h"
#include "algos/fisher_vector_product.h"
#include "algos/trpo_step.h"
#include "algos/trust_region.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(ConjugateGradient, Spd3x3MatchesExactSolution) {
  Matrix a(3, 3);
  a << 4, 1, 0.5, 1, 3, -0.2, 0.5, -0.2, 2;
  Vector b(3);
  b << 1, -2, 0.5;
  const Vector exact = a.ldlt().solve(b);
  auto op = [&](const Vector& v, Vector& out) { out = a * v; };
  Vector x;
  conjugate_gradient(op, b, 3, x);  // exact in n steps (up to rounding)
  EXPECT_LT((x - exact).norm(), tol(1e-12));
  conjugate_gradient(op, b, 10, x);  // extra iterations stay stable
  EXPECT_LT((x - exact).norm(), tol(1e-12));
  conjugate_gradient(op, b, 1, x);  // one step: x = (b.b / b.Ab) b
  EXPECT_LT((x - b.squaredNorm() / b.dot(a * b) * b).norm(), tol(1e-15));
  EXPECT_GT((x - exact).norm(), 1e-2);
}

// Parameter: sigma_as_variance (false = [M]'s math, true = the paper-era code's).
class FvpFixture : public ::testing::TestWithParam<bool> {
 protected:
  FvpFixture() : pol(3, 2, {6, 5}) {
    Rng rng(44);
    pol.params() = random_vector(pol.num_params(), rng, 0.5);
    pol.log_std() << -0.4, 0.25;
    pol.set_sigma_as_variance(GetParam());
    obs = random_matrix(3, 9, rng);
    v = random_vector(pol.num_params(), rng);
  }
  GaussianPolicy pol;
  Matrix obs;
  Vector v;
};

TEST_P(FvpFixture, MatchesFiniteDifferenceOfKlGradient) {
  // F v = d/dh grad_theta mean KL(pi_theta0 || pi_{theta0 + h v}) at h = 0.
  Matrix mean0;
  pol.compute_mean(obs, mean0);
  const Vector ls0 = pol.log_std();
  auto kl_grad = [&](const Vector& theta) {
    GaussianPolicy p2 = pol;
    p2.params() = theta;
    GaussianPolicyWorkspace ws;
    p2.forward(obs, ws);
    Vector g(pol.num_params());
    p2.kl_gradient(ws, mean0, ls0, g);
    return g;
  };
  EXPECT_LT(kl_grad(pol.params()).norm(), tol(1e-14));  // KL gradient vanishes at theta0
  const Real h = kFdStep;
  const Vector fd = (kl_grad(pol.params() + h * v) - kl_grad(pol.params() - h * v)) / (2 * h);
  for (Real damping : {0.0, 0.1}) {
    FisherVectorProduct fvp(pol, obs, damping);
    Vector fv(pol.num_params());
    fvp.apply(v, fv);
    EXPECT_LT((fv - (fd + damping * v)).cwiseAbs().maxCoeff(), fd_tol(1e-7)) << damping;
  }
  EXPECT_GT(fd.norm(), 1e-2);
  // The log_std block: the Fisher of log sigma is 2 I per state, of [P]'s log v 1/2 I.
  const int a = pol.act_dim();
  const Real log_std_fisher = GetParam() ? 0.5 : 2.0;
  EXPECT_LT((fd.tail(a) - log_std_fisher * v.tail(a)).cwiseAbs().maxCoeff(), fd_tol(1e-7));
}

TEST_P(FvpFixture, IsSymmetricPositiveDefinite) {
  FisherVectorProduct fvp(pol, obs, 0.1);
  Rng rng(2);
  const Vector u = random_vector(pol.num_params(), rng);
  Vector fu(pol.num_params()), fv(pol.num_params());
  fvp.apply(u, fu);
  fvp.apply(v, fv);
  EXPECT_NEAR(u.dot(fv), v.dot(fu), tol(1e-12));
  EXPECT_GT(v.dot(fv), 0.1 * v.squaredNorm() - 1e-12);
}

INSTANTIATE_TEST_SUITE_P(BothGaussianForms, FvpFixture, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                           return info.param ? "SigmaAsVariance" : "Released";
                         });

TEST(TrpoLineSearch, FullStepRejectedHalfStepAccepted) {
  // S0 = 1, delta = 0.01, expected improvement of the full step = 1.
  // i = 0: S_new = 1.5 but KL 0.05 > delta -> rejected; i = 1: S_new = 1.2, KL 0.008,
  // improvement 0.2 vs expected 0.5 -> ratio 0.4 > 0.1 -> accepted.
  const Real s_new[] = {1.5, 1.2, 1.1};
  const Real kl[] = {0.05, 0.008, 0.001};
  std::vector<int> tried;
  auto f = [&](int i, Real scale) {
    EXPECT_EQ(scale, std::ldexp(1.0, -i));
    tried.push_back(i);
    return trpo_candidate_improvement(s_new[i], 1.0, kl[i], 0.01);
  };
  EXPECT_EQ(backtracking_line_search(f, 1.0, 10, 0.1), 1);
  EXPECT_EQ(tried, (std::vector<int>{0, 1}));
}

TEST(TrpoLineSearch, RatioTestRejectsSmallImprovement) {
  // Improvement 0.04 at every scale: ratio 0.04 (i=0), 0.08 (i=1), 0.16 (i=2) -> i = 2.
  auto f = [&](int, Real) { return trpo_candidate_improvement(1.04, 1.0, 0.0, 0.01); };
  EXPECT_EQ(backtracking_line_search(f, 1.0, 10, 0.1), 2);
}

TEST(TrpoLineSearch, NothingAccepted) {
  int calls = 0;
  auto no_improvement = [&](int, Real) {
    ++calls;
    return trpo_candidate_improvement(1.0, 1.0, 0.0, 0.01);  // S_new <= S0
  };
  EXPECT_EQ(backtracking_line_search(no_improvement, 1.0, 10, 0.1), -1);
  EXPECT_EQ(calls, 10);
  auto kl_violated = [&](int, Real) { return trpo_candidate_improvement(2.0, 1.0, 0.02, 0.01); };
  EXPECT_EQ(backtracking_line_search(kl_violated, 1.0, 10, 0.1), -1);
  EXPECT_EQ(trpo_candidate_improvement(2.0, 1.0, 0.02, 0.01),
            -std::numeric_limits<Real>::infinity());
}

TEST(Trpo, SampleWithoutReplacement) {
  Rng rng(3);
  const auto idx = sample_without_replacement(2048, 204, rng);
  EXPECT_EQ(idx.size(), 204u);
  std::set<int> uniq(idx.begin(), idx.end());
  EXPECT_EQ(uniq.size(), 204u);
  EXPECT_GE(*uniq.begin(), 0);
  EXPECT_LT(*uniq.rbegin(), 2048);
}

struct TrpoProblem {
  GaussianPolicy pol{3, 2, {8, 8}};
  Matrix obs, act;
  Vector logp, adv;
  explicit TrpoProblem(std::uint64_t seed, int n = 200) {
    Rng rng(seed);
    pol.initialize(InitScheme::kOrthogonal, rng);
    obs = random_matrix(3, n, rng);
    act.resize(2, n);
    logp.resize(n);
    Vector a(2);
    for (int i = 0; i < n; ++i) {
      logp(i) = pol.sample(obs.col(i), rng, a);
      act.col(i) = a;
    }
    // Advantages favour actions with a large first component.
    adv = act.row(0).transpose() + 0.1 * random_vector(n, rng);
  }
};

TEST(Trpo, StepImprovesSurrogateWithinTrustRegion) {
  TrpoProblem pr(5);
  const Vector theta0 = pr.pol.params();
  Matrix mean0;
  pr.pol.compute_mean(pr.obs, mean0);
  const Vector ls0 = pr.pol.log_std();
  TrpoConfig cfg;
  cfg.max_kl = 0.01;
  Rng rng(9);
  const TrpoResult r = trpo_step(pr.pol, pr.obs, pr.act, pr.logp, pr.adv, cfg, rng);
  EXPECT_EQ(r.fisher_states, 20);
  ASSERT_GE(r.accepted_step, 0);
  EXPECT_GT(r.improvement, 0.0);
  EXPECT_GT(r.improvement / r.expected_improvement, 0.1);
  EXPECT_NEAR(r.surrogate_before, 0.0, tol(1e-12));  // r = 1 and normalised advantages
  EXPECT_LE(r.kl, cfg.max_kl);
  EXPECT_GT(r.kl, 0.0);
  EXPECT_NEAR(r.shs * r.step_coefficient * r.step_coefficient, 2 * cfg.max_kl, tol(1e-12));
  // Reported KL matches an independent evaluation of the updated policy.
  const TrustRegionStats st = trust_region_stats(pr.pol, pr.obs, pr.act, pr.logp, mean0, ls0);
  EXPECT_NEAR(st.mean_kl, r.kl, tol(1e-14));
  EXPECT_GE(st.max_kl, st.mean_kl);
  EXPECT_GT(st.max_ratio, 1.0);
  EXPECT_GT((pr.pol.params() - theta0).norm(), 0.0);
  // Same seed, same step.
  TrpoProblem pr2(5);
  Rng rng2(9);
  trpo_step(pr2.pol, pr2.obs, pr2.act, pr2.logp, pr2.adv, cfg, rng2);
  EXPECT_EQ(pr.pol.params(), pr2.pol.params());
}

TEST(Trpo, NoAcceptedStepRestoresParameters) {
  TrpoProblem pr(6);
  const Vector theta0 = pr.pol.params();
  TrpoConfig cfg;
  cfg.accept_ratio = 1e9;  // unattainable improvement ratio
  Rng rng(1);
  const TrpoResult r = trpo_step(pr.pol, pr.obs, pr.act, pr.logp, pr.adv, cfg, rng);
  EXPECT_EQ(r.accepted_step, -1);
  EXPECT_EQ(r.tries, 10);
  EXPECT_EQ(r.improvement, 0.0);
  EXPECT_EQ(pr.pol.params(), theta0);
}

TEST(TrustRegion, MaxRatio) {
  Vector lp_new(3), lp_old(3);
  lp_new << 0.0, 0.5, -1.0;
  lp_old << 0.1, 0.0, -1.0;
  EXPECT_NEAR(max_probability_ratio(lp_new, lp_old), std::exp(0.5), tol(1e-15));
}

}  // namespace
}  // namespace codelevel
