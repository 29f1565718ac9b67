#include "stats/bootstrap.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/rng.h"

namespace codelevel::stats {
namespace {

std::vector<double> normal_sample(std::size_t n, std::uint64_t seed, double mu, double sigma) {
  Rng rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = mu + sigma * rng.normal();
  return v;
}

TEST(Bootstrap, MethodNames) {
  EXPECT_EQ(parse_ci_method("percentile"), CiMethod::percentile);
  EXPECT_EQ(parse_ci_method("bca"), CiMethod::bca);
  EXPECT_THROW(parse_ci_method("studentized"), InputError);
}

TEST(Bootstrap, DefaultsAreThePapers) {
  const BootstrapParams p;
  EXPECT_EQ(p.resamples, 1000);
  EXPECT_DOUBLE_EQ(p.confidence, 0.95);
  EXPECT_EQ(p.method, CiMethod::percentile);
}

TEST(Bootstrap, ConstantSampleGivesDegenerateInterval) {
  const std::vector<double> c(37, 2.5);
  for (CiMethod m : {CiMethod::percentile, CiMethod::bca}) {
    const MeanCi ci = bootstrap_mean_ci(c, {1000, 0.95, 3, m});
    EXPECT_EQ(ci.mean, 2.5);
    EXPECT_EQ(ci.lo, 2.5);
    EXPECT_EQ(ci.hi, 2.5);
    EXPECT_EQ(ci.n, 37u);
    EXPECT_EQ(ci.method, m);
  }
  // A value that is not exact in binary still collapses to (nearly) one point.
  const MeanCi ci = bootstrap_mean_ci(std::vector<double>(10, 0.1));
  EXPECT_NEAR(ci.lo, 0.1, 1e-15);
  EXPECT_NEAR(ci.hi, 0.1, 1e-15);
}

TEST(Bootstrap, QuantileType7) {
  const std::vector<double> s = {1, 2, 4, 8, 16};
  EXPECT_DOUBLE_EQ(quantile_sorted(s, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(s, 1.0), 16.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(s, 0.5), 4.0);
  // h = 0.1 * 4 = 0.4 -> 1 + 0.4 * (2 - 1) = 1.4; h = 0.9 * 4 = 3.6 -> 8 + 0.6 * 8 = 12.8
  EXPECT_NEAR(quantile_sorted(s, 0.1), 1.4, 1e-12);
  EXPECT_NEAR(quantile_sorted(s, 0.9), 12.8, 1e-12);
}

// Hand check. Rng(42).below(3) gives, three per replicate, (0 1 2) (2 2 2) (2 2 2) (1 2 0)
// (2 0 2). For the sample {1, 4, 10} the replicate means are 15/3 = 5, 30/3 = 10, 10, 15/3 = 5,
// 21/3 = 7; sorted 5 5 7 10 10. At confidence 0.3 (alpha/2 = 0.35): h = 0.35 * 4 = 1.4 ->
// 5 + 0.4 * (7 - 5) = 5.8; h = 0.65 * 4 = 2.6 -> 7 + 0.6 * (10 - 7) = 8.8.
TEST(Bootstrap, PercentileHandCheckedFixedSeed) {
  const std::vector<double> s = {1, 4, 10};
  Rng rng(42);
  const std::vector<double> reps = bootstrap_mean_replicates(s, 5, rng);
  ASSERT_EQ(reps.size(), 5u);
  const std::vector<double> expected = {5, 10, 10, 5, 7};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(reps[i], expected[i]) << i;

  const MeanCi ci = bootstrap_mean_ci(s, {5, 0.3, 42, CiMethod::percentile});
  EXPECT_DOUBLE_EQ(ci.mean, 5.0);
  EXPECT_NEAR(ci.lo, 5.8, 1e-12);
  EXPECT_NEAR(ci.hi, 8.8, 1e-12);
  EXPECT_EQ(ci.resamples, 5);
  EXPECT_EQ(ci.seed, 42u);
}

TEST(Bootstrap, SameSeedIdenticalDifferentSeedDifferent) {
  const std::vector<double> s = normal_sample(80, 1, 3000, 600);
  const MeanCi a = bootstrap_mean_ci(s, {1000, 0.95, 11});
  const MeanCi b = bootstrap_mean_ci(s, {1000, 0.95, 11});
  const MeanCi c = bootstrap_mean_ci(s, {1000, 0.95, 12});
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_NE(a.lo, c.lo);
  EXPECT_NE(a.hi, c.hi);
  EXPECT_EQ(a.mean, c.mean);
}

TEST(Bootstrap, PercentileMatchesNormalTheoryOnLargeSample) {
  // For n = 400 draws of N(0, 1) the bootstrap SE of the mean is ~ s / sqrt(n) = 0.05, so the
  // 95% interval half-width is ~ 1.96 * 0.05 = 0.098; 1000 replicates estimate it to ~5%.
  const std::vector<double> s = normal_sample(400, 5, 0.0, 1.0);
  const MeanCi ci = bootstrap_mean_ci(s, {1000, 0.95, 9});
  double ss = 0.0;
  for (double x : s) ss += (x - ci.mean) * (x - ci.mean);
  const double se = std::sqrt(ss / s.size()) / std::sqrt(static_cast<double>(s.size()));
  EXPECT_NEAR(ci.hi - ci.mean, 1.96 * se, 0.15 * 1.96 * se);
  EXPECT_NEAR(ci.mean - ci.lo, 1.96 * se, 0.15 * 1.96 * se);
}

TEST(Bootstrap, InvalidInputThrows) {
  EXPECT_THROW(bootstrap_mean_ci(std::vector<double>{}), InputError);
  EXPECT_THROW(bootstrap_mean_ci(std::vector<double>{1.0, std::nan("")}), InputError);
  EXPECT_THROW(bootstrap_mean_ci(std::vector<double>{1, 2}, {0, 0.95, 0}), InputError);
  EXPECT_THROW(bootstrap_mean_ci(std::vector<double>{1, 2}, {10, 1.0, 0}), InputError);
  EXPECT_THROW(bootstrap_mean_ci(std::vector<double>{1, 2}, {10, 0.0, 0}), InputError);
}

// Closed form: for the mean, the jackknife values are t_(i) = (n xbar - x_i) / (n - 1), so
// d_i = (x_i - xbar) / (n - 1) and a = sum (x_i - xbar)^3 / (6 (sum (x_i - xbar)^2)^1.5)
// = g / (6 sqrt(n)) with g = m3 / m2^1.5 the (1/n-moment) sample skewness.
TEST(Bootstrap, BcaAccelerationClosedForm) {
  // {0, 0, 0, 3}: m2 = 1.6875, m3 = 2.53125, g = 2 / sqrt(3), a = 1 / (6 sqrt(3)).
  const std::vector<double> s = {0, 0, 0, 3};
  EXPECT_NEAR(jackknife_acceleration(jackknife_means(s)), 1.0 / (6.0 * std::sqrt(3.0)), 1e-14);

  const std::vector<double> r = {0.3, 1.7, 2.2, 9.5, 4.1, 0.8, 3.3};
  double m = 0;
  for (double x : r) m += x;
  m /= r.size();
  double m2 = 0, m3 = 0;
  for (double x : r) {
    m2 += (x - m) * (x - m) / r.size();
    m3 += (x - m) * (x - m) * (x - m) / r.size();
  }
  const double g = m3 / std::pow(m2, 1.5);
  EXPECT_NEAR(jackknife_acceleration(jackknife_means(r)), g / (6.0 * std::sqrt(7.0)), 1e-12);
  // Symmetric sample: no skew, no acceleration.
  EXPECT_NEAR(jackknife_acceleration(jackknife_means(std::vector<double>{1, 2, 3, 4, 5})), 0.0,
              1e-15);
}

TEST(Bootstrap, BcaLevels) {
  // z0 = 0, a = 0: the percentile levels.
  const auto [lo0, hi0] = bca_levels(0.0, 0.0, 0.95);
  EXPECT_NEAR(lo0, 0.025, 1e-12);
  EXPECT_NEAR(hi0, 0.975, 1e-12);
  // z0 = 0.5, a = 0.1, 90%: z = -1.6448536; (z0 + z) / (1 - a (z0 + z)) = -1.1448536 / 1.1144854
  // = -1.0272489; Phi(0.5 - 1.0272489) = Phi(-0.5272489) = 0.2990105. Upper: z = 1.6448536,
  // 2.1448536 / 0.7855146 = 2.7305032; Phi(3.2305032) = 0.9993821. (Independent check:
  // Python statistics.NormalDist gives 0.29901045089, 0.99938214674.)
  const auto [lo, hi] = bca_levels(0.5, 0.1, 0.90);
  EXPECT_NEAR(lo, 0.29901045089, 1e-9);
  EXPECT_NEAR(hi, 0.99938214674, 1e-9);
}

// Worked example on hand-picked replicates, sample {0, 0, 0, 3} (estimate 0.75,
// a = 1/(6 sqrt 3) = 0.0962250), replicates 0 .25 .5 .75 .75 .75 1 1.5 2.25 3, 60%:
// p0 = (3 + 0.5 * 3) / 10 = 0.45, z0 = Phi^-1(0.45) = -0.1256613;
// levels 0.1561091 and 0.7399765 (bca_levels); h = 0.1561091 * 9 = 1.4049816 ->
// 0.25 + 0.4049816 * 0.25 = 0.3512454; h = 6.6597884 -> 1 + 0.6597884 * 0.5 = 1.3298942.
TEST(Bootstrap, BcaIntervalWorkedExample) {
  const std::vector<double> sample = {0, 0, 0, 3};
  const std::vector<double> reps = {3.0, 0.75, 0, 1.5, 0.25, 0.75, 2.25, 0.5, 0.75, 1.0};
  EXPECT_NEAR(bca_bias_correction(0.75, reps), -0.125661346855074, 1e-12);
  const Interval iv = bca_interval(0.75, reps, jackknife_means(sample), 0.6);
  EXPECT_NEAR(iv.lo, 0.3512454069453788, 1e-9);
  EXPECT_NEAR(iv.hi, 1.3298942223401498, 1e-9);
  // Percentile on the same replicates: h = 0.2 * 9 = 1.8 -> 0.25 + 0.8 * 0.25 = 0.45;
  // h = 0.8 * 9 = 7.2 -> 1.5 + 0.2 * 0.75 = 1.65. BCa differs.
  const Interval pc = percentile_interval(reps, 0.6);
  EXPECT_NEAR(pc.lo, 0.45, 1e-12);
  EXPECT_NEAR(pc.hi, 1.65, 1e-12);
}

TEST(Bootstrap, BcaShiftsRightForRightSkewedSample) {
  // Exponential-like sample: strong right skew, a > 0; BCa moves both ends up vs percentile.
  Rng rng(21);
  std::vector<double> s(60);
  for (double& x : s) x = -std::log(1.0 - rng.uniform());
  const MeanCi p = bootstrap_mean_ci(s, {2000, 0.95, 4, CiMethod::percentile});
  const MeanCi b = bootstrap_mean_ci(s, {2000, 0.95, 4, CiMethod::bca});
  EXPECT_GT(jackknife_acceleration(jackknife_means(s)), 0.0);
  EXPECT_GT(b.hi, p.hi);
  EXPECT_LT(b.lo, b.mean);
  EXPECT_GT(b.hi, b.mean);
}

TEST(Bootstrap, StratifiedWithOneStratumEqualsMeanBootstrap) {
  const std::vector<double> s = normal_sample(50, 8, 10, 2);
  const MeanCi m = bootstrap_mean_ci(s, {500, 0.9, 77});
  const StatCi st =
      stratified_bootstrap_ci({s}, [](const Strata& x) { return mean_of(x[0]); }, {500, 0.9, 77});
  EXPECT_EQ(st.value, m.mean);
  EXPECT_EQ(st.lo, m.lo);
  EXPECT_EQ(st.hi, m.hi);
  EXPECT_THROW(stratified_bootstrap_ci({s, {}}, [](const Strata&) { return 0.0; }), InputError);
  EXPECT_THROW(stratified_bootstrap_ci({}, [](const Strata&) { return 0.0; }), InputError);
}

}  // namespace
}  // namespace codelevel::stats
