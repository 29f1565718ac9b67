#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "algos/observation_normalizer.h"
#include "algos/reward_scaling.h"
#include "algos/running_stat.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

TEST(RunningStat, MatchesTwoPass) {
  Rng rng(12);
  const int n = 500;
  const Eigen::MatrixXd x = testing::random_matrix(3, n, rng, 2.0).cast<double>().array() + 1.5;
  RunningStat rs(3);
  for (int i = 0; i < n; ++i) rs.push(x.col(i));
  const Eigen::VectorXd mean = x.rowwise().mean();
  const Eigen::VectorXd var = (x.colwise() - mean).array().square().rowwise().sum() / (n - 1);
  EXPECT_EQ(rs.count(), n);
  EXPECT_LT((rs.mean() - mean).cwiseAbs().maxCoeff(), tol(1e-13));
  EXPECT_LT((rs.var() - var).cwiseAbs().maxCoeff(), tol(1e-12));
  EXPECT_LT((rs.std() - var.cwiseSqrt()).cwiseAbs().maxCoeff(), tol(1e-12));
}

TEST(RunningStat, FirstSampleQuirkAndState) {
  RunningStat q(1, true), nq(1, false);
  q.push(-3.0);
  nq.push(-3.0);
  EXPECT_EQ(q.var(0), 9.0);
  EXPECT_EQ(q.std(0), 3.0);
  EXPECT_EQ(nq.var(0), 0.0);
  q.push(1.0);
  EXPECT_EQ(q.var(0), 8.0);  // sample variance of {-3, 1}
  RunningStat r(1);
  r.set_state(q.state());
  r.push(2.0);
  q.push(2.0);
  EXPECT_EQ(r.mean()(0), q.mean()(0));
  EXPECT_EQ(r.var(0), q.var(0));
}

TEST(ObservationNormalizer, UpdateThenNormalizeAndClip) {
  ObservationNormalizer f(2, true, 10.0);
  StatVector o(2);  // raw observations are double; the normalised ones are Real
  Vector z(2);
  o << 5.0, -1.0;
  f.filter(o, z);
  EXPECT_EQ(z.cwiseAbs().maxCoeff(), 0.0);  // first obs normalises to 0
  o << 7.0, 1.0;
  f.filter(o, z);  // mean (6, 0), std (sqrt2, sqrt2)
  // Computed in double, rounded once to Real.
  EXPECT_EQ(z(0), static_cast<Real>(1.0 / (std::sqrt(2.0) + 1e-8)));
  EXPECT_EQ(z(1), static_cast<Real>(1.0 / (std::sqrt(2.0) + 1e-8)));

  ObservationNormalizer c(1, true, 0.5);
  StatVector a(1);
  Vector b(1);
  a << 0.0;
  c.filter(a, b);
  a << 10.0;
  c.filter(a, b);  // (10 - 5) / sqrt(50) = 0.707 -> clipped to 0.5
  EXPECT_EQ(b(0), 0.5);
  a << -100.0;
  c.apply(a, b);
  EXPECT_EQ(b(0), -0.5);
  EXPECT_EQ(c.stat().count(), 2);  // apply() does not update

  ObservationNormalizer off(1, false, 0.5);
  a << 42.0;
  off.filter(a, b);
  EXPECT_EQ(b(0), 42.0);  // identity, no clipping
  EXPECT_EQ(off.stat().count(), 0);
}

TEST(ObservationNormalizer, VectorisedApplyIsTheDocumentedFormulaBitForBit) {
  // apply() evaluates (x - mean) / (std(j) + 1e-8), clipped, as whole-vector expressions; every
  // element must equal the scalar formula exactly, at n = 1 (both quirk settings) and n > 1, with
  // and without clipping, including dimensions that never move (std 0).
  for (const bool quirk : {true, false}) {
    for (const StatReal clip : {StatReal(10), StatReal(0), StatReal(0.5)}) {
      ObservationNormalizer norm(37, true, clip, quirk);
      Rng rng(5);
      Vector out(37);
      for (int n = 1; n <= 6; ++n) {
        StatVector raw(37);
        for (int j = 0; j < 37; ++j) raw(j) = j % 9 == 0 ? 0.0 : 3.0 * rng.normal() + j;
        norm.filter(raw, out);
        const RunningStat& st = norm.stat();
        for (int j = 0; j < 37; ++j) {
          StatReal z = (raw(j) - st.mean()(j)) / (st.std(j) + StatReal(1e-8));
          if (clip > 0) z = std::min(std::max(z, -clip), clip);
          ASSERT_EQ(out(j), static_cast<Real>(z))
              << "n " << n << " j " << j << " quirk " << quirk << " clip " << clip;
        }
      }
    }
  }
}

TEST(RewardScaling, ReturnsModeWithResetHandComputed) {
  // gamma 0.5, no clipping. r = 2, 4 | reset | 1.
  RewardScaler s(RewardScalingMode::kReturns, 0.5, -1.0);
  // ret 2: n=1, var = 4 -> 2 / 2
  EXPECT_NEAR(s.scale(2.0), 2.0 / (2.0 + 1e-8), tol(1e-15));
  // ret 5: mean 3.5, S = 4.5, std = sqrt(4.5)
  EXPECT_NEAR(s.scale(4.0), 4.0 / (std::sqrt(4.5) + 1e-8), tol(1e-14));
  s.reset();
  EXPECT_EQ(s.running_return(), 0.0);
  // ret 1: mean 8/3, S = 4.5 + 2.5 * 5/3 = 26/3, var 13/3
  EXPECT_NEAR(s.scale(1.0), 1.0 / (std::sqrt(13.0 / 3.0) + 1e-8), tol(1e-14));
  EXPECT_EQ(s.running_return(), 1.0);

  // [P]: never reset -> ret 3.5, mean 3.5, S 4.5, var 2.25
  RewardScaler p(RewardScalingMode::kReturns, 0.5, -1.0, /*never_reset_return=*/true);
  p.scale(2.0);
  p.scale(4.0);
  p.reset();
  EXPECT_NEAR(p.scale(1.0), 1.0 / (1.5 + 1e-8), tol(1e-14));
}

TEST(RewardScaling, ClipAfterScaling) {
  RewardScaler s(RewardScalingMode::kReturns, 0.5, 1.5);
  s.scale(2.0);
  EXPECT_EQ(s.scale(4.0), 1.5);  // 1.8856 clipped
  RewardScaler neg(RewardScalingMode::kReturns, 0.5, 0.3);
  EXPECT_EQ(neg.scale(-2.0), -0.3);
}

TEST(RewardScaling, RewardsModeHandComputed) {
  RewardScaler s(RewardScalingMode::kRewards, 0.99, -1.0);
  EXPECT_NEAR(s.scale(2.0), 2.0, tol(1e-14));                                  // (2-2)/2 + 2
  EXPECT_NEAR(s.scale(4.0), 1.0 / (std::sqrt(2.0) + 1e-8) + 3.0, tol(1e-14));  // mean 3, var 2
  EXPECT_NEAR(s.scale(0.0), -2.0 / (2.0 + 1e-8) + 2.0, tol(1e-14));            // mean 2, var 4
  RewardScaler c(RewardScalingMode::kRewards, 0.99, 3.0);
  c.scale(2.0);
  EXPECT_EQ(c.scale(4.0), 3.0);
}

TEST(RewardScaling, NoneIsIdentityWithoutClipping) {
  RewardScaler s(RewardScalingMode::kNone, 0.99, 10.0);
  EXPECT_EQ(s.scale(100.0), 100.0);
  EXPECT_EQ(s.stat().count(), 0);
  EXPECT_EQ(parse_reward_scaling_mode("rewards"), RewardScalingMode::kRewards);
  EXPECT_THROW(parse_reward_scaling_mode("both"), InputError);
}

}  // namespace
}  // namespace codelevel
