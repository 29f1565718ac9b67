// Bonett's confidence interval of a standard deviation (stats/sd_ci.h): a hand-computed case, the
// worked example of Bonett's paper, input errors, and its coverage on heavy-tailed synthetic data.
#include "stats/sd_ci.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "stats/bootstrap.h"

namespace codelevel::stats {
namespace {

// Hand-computed, y = {1, 2, 3, 4, 10}, 95% (z = 1.959964):
//   mean 4, squared deviations 9 + 4 + 1 + 0 + 36 = 50, s^2 = 50 / 4 = 12.5, s = 3.535534.
//   n = 5: trim proportion 1 / (2 sqrt(1)) = 0.5, so m is the median 3; (y - 3)^4 = 16, 1, 0, 1,
//   2401, sum 2419; gamma4 = 5 * 2419 / 50^2 = 4.838.
//   c = 5 / (5 - 1.959964) = 1.644717; se = c sqrt((4.838 - 2/5) / 4) = 1.644717 * 1.053329
//   = 1.732427; ln(c s^2) = ln(20.558967) = 3.023297; z se = 3.395490.
//   variance: exp(3.023297 -+ 3.395490) = [0.689218, 613.26]; sd: [0.830192, 24.7641].
TEST(BonettSdCi, MatchesTheHandComputedInterval) {
  const std::vector<double> y = {1.0, 2.0, 3.0, 4.0, 10.0};
  const SdCi ci = bonett_sd_ci(y, 0.95);
  EXPECT_DOUBLE_EQ(ci.sd, std::sqrt(12.5));
  EXPECT_NEAR(ci.kurtosis, 4.838, 1e-12);
  EXPECT_NEAR(ci.lo, 0.830192, 1e-6);
  EXPECT_NEAR(ci.hi, 24.7641, 1e-4);
  EXPECT_EQ(ci.n, 5u);
  EXPECT_EQ(ci.confidence, 0.95);
}

// Bonett (2006), section 4: eight values, s = 0.5168; 90%, 95% and 99% intervals [0.3592,
// 0.9359], [0.3263, 1.0841], [0.2607, 1.5109]. At n = 8 the trim proportion is 1 / (2 * 2) =
// 0.25: two values cut from each end, m = (15.83 + 16.01 + 16.24 + 16.31) / 4.
TEST(BonettSdCi, MatchesThePapersExample) {
  const std::vector<double> y = {15.83, 16.01, 16.24, 16.42, 15.33, 15.44, 16.88, 16.31};
  const SdCi a = bonett_sd_ci(y, 0.90);
  EXPECT_NEAR(a.sd, 0.5168, 5e-5);
  EXPECT_NEAR(a.lo, 0.3592, 5e-5);
  EXPECT_NEAR(a.hi, 0.9359, 5e-5);
  const SdCi b = bonett_sd_ci(y, 0.95);
  EXPECT_NEAR(b.lo, 0.3263, 5e-5);
  EXPECT_NEAR(b.hi, 1.0841, 5e-5);
  const SdCi c = bonett_sd_ci(y, 0.99);
  EXPECT_NEAR(c.lo, 0.2607, 5e-5);
  EXPECT_NEAR(c.hi, 1.5109, 5e-5);
}

TEST(BonettSdCi, EqualValuesGiveAZeroWidthInterval) {
  const std::vector<double> y(6, 50.0);
  const SdCi ci = bonett_sd_ci(y, 0.95);
  EXPECT_EQ(ci.sd, 0.0);
  EXPECT_EQ(ci.lo, 0.0);
  EXPECT_EQ(ci.hi, 0.0);
  EXPECT_TRUE(std::isnan(ci.kurtosis));
}

TEST(BonettSdCi, FlagsHeavyTailedSamplesAtTheMeasuredThreshold) {
  // Nine zeros and a 10: mean 1, sum of squares 9 + 81 = 90; trim 1 / (2 sqrt(6)) = 0.204 cuts 2
  // values from each end, so m = 0 and sum (y - m)^4 = 10^4; gamma4 = 10 * 10^4 / 90^2 = 12.35.
  const std::vector<double> outlier = {0, 0, 0, 0, 0, 0, 0, 0, 0, 10};
  const SdCi heavy = bonett_sd_ci(outlier, 0.95);
  EXPECT_NEAR(heavy.kurtosis, 1e5 / 8100.0, 1e-12);
  EXPECT_TRUE(bonett_below_level(heavy));
  // 1..10: mean 5.5, sum of squares 82.5, m = mean of 3..8 = 5.5, sum (y - m)^4 = 2 (4.5^4 + 3.5^4
  // + 2.5^4 + 1.5^4 + 0.5^4) = 1208.625; gamma4 = 10 * 1208.625 / 82.5^2 = 1.7757.
  const std::vector<double> even = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const SdCi light = bonett_sd_ci(even, 0.95);
  EXPECT_NEAR(light.kurtosis, 12086.25 / 6806.25, 1e-12);
  EXPECT_FALSE(bonett_below_level(light));
  // At the threshold itself the flag is set; an all-equal sample (kurtosis NaN) is not flagged.
  SdCi at;
  at.kurtosis = kBonettHeavyTailKurtosis;
  EXPECT_TRUE(bonett_below_level(at));
  EXPECT_FALSE(bonett_below_level(bonett_sd_ci(std::vector<double>{2, 2, 2, 2}, 0.95)));
}

TEST(BonettSdCi, ScalesWithTheData) {
  const std::vector<double> y = {3.0, 8.0, 1.0, 9.0, 4.0, 12.0, 7.0};
  std::vector<double> scaled;
  for (double v : y) scaled.push_back(100.0 + 10.0 * v);
  const SdCi a = bonett_sd_ci(y, 0.95);
  const SdCi b = bonett_sd_ci(scaled, 0.95);
  EXPECT_NEAR(b.sd, 10.0 * a.sd, 1e-9);
  EXPECT_NEAR(b.lo, 10.0 * a.lo, 1e-9);
  EXPECT_NEAR(b.hi, 10.0 * a.hi, 1e-9);
  EXPECT_NEAR(b.kurtosis, a.kurtosis, 1e-9);
  EXPECT_LT(a.lo, a.sd);
  EXPECT_GT(a.hi, a.sd);
}

TEST(BonettSdCi, RejectsUnusableInputs) {
  const std::vector<double> two = {1.0, 2.0};
  const std::vector<double> three = {1.0, 2.0, 4.0};
  const std::vector<double> nan = {1.0, std::numeric_limits<double>::quiet_NaN(), 3.0};
  const std::vector<double> inf = {1.0, 2.0, std::numeric_limits<double>::infinity()};
  EXPECT_THROW(bonett_sd_ci(two, 0.95), InputError);
  EXPECT_THROW(bonett_sd_ci(nan, 0.95), InputError);
  EXPECT_THROW(bonett_sd_ci(inf, 0.95), InputError);
  EXPECT_THROW(bonett_sd_ci(three, 0.0), InputError);
  EXPECT_THROW(bonett_sd_ci(three, 1.0), InputError);
  EXPECT_THROW(bonett_sd_ci(three, std::numeric_limits<double>::quiet_NaN()), InputError);
  // z = 3.29 at 99.9%: three values are too few (c = n / (n - z) < 0), four are enough.
  EXPECT_EQ(bonett_min_sample(0.95), 3u);
  EXPECT_EQ(bonett_min_sample(0.999), 4u);
  EXPECT_THROW(bonett_sd_ci(three, 0.999), InputError);
  EXPECT_NO_THROW(bonett_sd_ci(std::vector<double>{1.0, 2.0, 4.0, 8.0}, 0.999));
  try {
    bonett_sd_ci(nan, 0.95, "ppo Hopper-v2");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ppo Hopper-v2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("value 1"), std::string::npos) << e.what();
  }
}

// A draw of Student's t with 5 degrees of freedom (excess kurtosis 6): a normal over the root of
// a chi-square / 5, all from the portable Box-Muller of common/rng.h.
double t5(Rng& rng) {
  double chi2 = 0.0;
  for (int k = 0; k < 5; ++k) {
    const double g = rng.normal();
    chi2 += g * g;
  }
  return rng.normal() / std::sqrt(chi2 / 5.0);
}

// A Laplace draw (excess kurtosis 3, variance 2): an exponential -ln(1 - u), u in [0, 1), with a
// random sign.
double laplace(Rng& rng) {
  const double e = -std::log(1.0 - rng.uniform());
  return rng.uniform() < 0.5 ? -e : e;
}

// A lognormal draw exp(0.3 g) (skewed: skewness 0.95, excess kurtosis 1.6).
double lognormal(Rng& rng) { return std::exp(0.3 * rng.normal()); }

// Coverage of Bonett's 95% interval over `datasets` samples of `n` draws of `draw`, whose
// population sd is `truth`; the percentile bootstrap's coverage is printed beside it.
template <typename Draw>
double coverage(Draw draw, double truth, int n, int datasets, std::uint64_t seed,
                const char* label) {
  Rng rng(seed);
  int hits = 0, boot_hits = 0;
  for (int d = 0; d < datasets; ++d) {
    std::vector<double> y(static_cast<std::size_t>(n));
    for (double& v : y) v = draw(rng);
    const SdCi ci = bonett_sd_ci(y, 0.95);
    hits += ci.lo <= truth && truth <= ci.hi;
    BootstrapParams p;
    p.seed = derive_seed(seed, "boot/" + std::to_string(d));
    const StatCi b = stratified_bootstrap_ci(
        {y},
        [](const Strata& s) {
          const std::vector<double>& x = s.front();
          double m = 0.0, ss = 0.0;
          for (double v : x) m += v;
          m /= static_cast<double>(x.size());
          for (double v : x) ss += (v - m) * (v - m);
          return std::sqrt(ss / static_cast<double>(x.size() - 1));
        },
        p);
    boot_hits += b.lo <= truth && truth <= b.hi;
  }
  const double cov = static_cast<double>(hits) / datasets;
  std::printf("%s, n = %d, %d data sets: Bonett %.3f, percentile bootstrap %.3f\n", label, n,
              datasets, cov, static_cast<double>(boot_hits) / datasets);
  return cov;
}

// Heavy tails and skew: at true coverage 0.90 and 400 data sets the binomial se is 0.015, so a
// measured coverage below 0.90 - 4 se = 0.84 has probability under 4e-5 (the fixed seeds make the
// test deterministic; the margin is there so that no seed could fail it by chance). With 5000 data
// sets Bonett's interval covers 0.91 (t(5), n = 30-80), 0.92 (Laplace) and 0.93 (this lognormal);
// on heavier tails it falls below 0.90 (lognormal(0, 0.5): 0.88-0.90; 0.9 N(0, 1) + 0.1 N(0, 9):
// 0.85-0.87), though it stays above the percentile bootstrap.
TEST(BonettSdCi, CoversOnHeavyTailedData) {
  constexpr int kDatasets = 400;
  const double floor = 0.90 - 4.0 * std::sqrt(0.90 * 0.10 / kDatasets);
  // t(5): variance 5 / 3.
  EXPECT_GE(coverage(t5, std::sqrt(5.0 / 3.0), 40, kDatasets, 11, "t(5)"), floor);
  EXPECT_GE(coverage(t5, std::sqrt(5.0 / 3.0), 80, kDatasets, 12, "t(5)"), floor);
  EXPECT_GE(coverage(laplace, std::sqrt(2.0), 60, kDatasets, 13, "Laplace"), floor);
  // lognormal(0, 0.3): variance (e^0.09 - 1) e^0.09.
  const double ln_sd = std::sqrt((std::exp(0.09) - 1.0) * std::exp(0.09));
  EXPECT_GE(coverage(lognormal, ln_sd, 30, kDatasets, 14, "lognormal(0, 0.3)"), floor);
}

}  // namespace
}  // namespace codelevel::stats
