// Effects of fractional-factorial experiments: hand-computed effects, oracle recovery of known main
// effects and interactions plus seeded noise (replicates, pooled higher-order contrasts, Lenth's
// PSE), CI coverage of null effects, and input errors.
#include "stats/factorial_effects.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "common/error.h"
#include "common/rng.h"

namespace codelevel::stats {
namespace {

// A synthetic truth: the effect (high minus low) of some main effects and interactions.
using Truth = std::map<EffectWord, double>;

// Responses y = 100 + sum over truth of effect/2 * column + sigma * N(0,1), `reps` per run.
std::vector<std::vector<double>> simulate(const FractionalFactorial& d, const Truth& truth,
                                          double sigma, int reps, Rng& rng) {
  std::vector<std::vector<double>> y(d.runs());
  for (int r = 0; r < d.runs(); ++r) {
    double mu = 100.0;
    for (const auto& [w, e] : truth) mu += 0.5 * e * d.sign(r, w);
    for (int k = 0; k < reps; ++k) y[r].push_back(mu + sigma * rng.normal());
  }
  return y;
}

const EffectEstimate* find(const FactorialEffects& fx, EffectWord w) {
  for (const EffectEstimate& e : fx.effects) {
    for (EffectWord x : e.alias.effects) {
      if (x == w) return &e;
    }
  }
  return nullptr;
}

// Every estimate is within the simultaneous margin of its true effect (the sum over its alias
// set); every active effect lies in its CI and is distinguishable from zero.
void expect_recovered(const FactorialEffects& fx, const Truth& truth) {
  for (const EffectEstimate& e : fx.effects) {
    double true_effect = 0.0;
    for (EffectWord x : e.alias.effects) {
      auto it = truth.find(x);
      if (it != truth.end()) true_effect += it->second;
    }
    SCOPED_TRACE(alias_text(e.alias));
    EXPECT_LE(std::abs(e.estimate - true_effect), fx.simultaneous_margin);
    if (true_effect != 0.0) {
      EXPECT_GE(true_effect, e.lo);
      EXPECT_LE(true_effect, e.hi);
      EXPECT_TRUE(e.distinguishable);
    }
  }
}

// 2^2 full factorial, y = (1), a, b, ab = 1, 2, 3, 5: A = (2+5)/2 - (1+3)/2 = 1.5,
// B = (3+5)/2 - (1+2)/2 = 2.5, AB = (1+5)/2 - (2+3)/2 = 0.5.
TEST(FactorialEffects, MeanOfHighMinusMeanOfLow) {
  const FactorialEffects fx = estimate_effects(full_factorial(2), {{1}, {2}, {3}, {5}});
  ASSERT_EQ(fx.effects.size(), 3u);
  EXPECT_DOUBLE_EQ(find(fx, 2)->estimate, 2.5);
  EXPECT_DOUBLE_EQ(find(fx, 1)->estimate, 1.5);
  EXPECT_DOUBLE_EQ(find(fx, 3)->estimate, 0.5);
  EXPECT_EQ(fx.effects[0].alias.effects[0], 2u);  // sorted by |effect|: B first
  EXPECT_EQ(fx.method, EffectErrorMethod::lenth_pse);
  // Lenth: |c| = 2.5, 1.5, 0.5; s0 = 1.5 * 1.5 = 2.25, all < 2.5 s0, PSE = 1.5 * 1.5 = 2.25.
  EXPECT_DOUBLE_EQ(fx.standard_error, 2.25);
  EXPECT_DOUBLE_EQ(fx.df, 1.0);
}

// 2^(5-1)_V, three agents per run: the replicate variance gives df = 16 * 2 and SE near
// 2 sigma / sqrt(48); known effects are recovered.
TEST(FactorialEffects, OracleWithReplicates) {
  const FractionalFactorial d = standard_design(5, 16);
  const Truth truth{{1, 40.0}, {4, -10.0}, {1 | 2, 15.0}, {8 | 16, 12.0}};
  Rng rng(11);
  const FactorialEffects fx = estimate_effects(d, simulate(d, truth, 5.0, 3, rng));
  EXPECT_EQ(fx.method, EffectErrorMethod::replicates);
  EXPECT_DOUBLE_EQ(fx.df, 32.0);
  EXPECT_NEAR(fx.standard_error, 2.0 * 5.0 / std::sqrt(48.0), 0.4);
  EXPECT_EQ(fx.effects.size(), 15u);
  expect_recovered(fx, truth);
  EXPECT_EQ(fx.effects[0].alias.effects[0], 1u);  // A, the largest
}

// 2^(10-3)_V, one agent per run: 72 columns hold only interactions of three or more factors, so
// they are pooled as the error (df 72).
TEST(FactorialEffects, OracleSingleReplicatePooledHigherOrder) {
  const FractionalFactorial d = standard_design(10, 128);
  const Truth truth{{1, 300.0}, {2, -120.0}, {1 | 2, 80.0}, {4 | 8, 50.0}, {512, 60.0}};
  Rng rng(7);
  const FactorialEffects fx = estimate_effects(d, simulate(d, truth, 40.0, 1, rng));
  EXPECT_EQ(fx.method, EffectErrorMethod::higher_order_contrasts);
  EXPECT_EQ(fx.error_contrasts, 72);
  EXPECT_DOUBLE_EQ(fx.df, 72.0);
  const double true_se = 2.0 * 40.0 / std::sqrt(128.0);
  EXPECT_GT(fx.standard_error, 0.75 * true_se);
  EXPECT_LT(fx.standard_error, 1.25 * true_se);
  EXPECT_EQ(fx.effects.size(), 55u);
  EXPECT_EQ(fx.higher.size(), 72u);
  expect_recovered(fx, truth);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(truth.count(fx.effects[i].alias.effects[0])) << i;
}

// 2^(10-5)_IV, one agent per run: too few pure higher-order columns, so Lenth's PSE.
TEST(FactorialEffects, OracleSingleReplicateLenth) {
  const FractionalFactorial d = standard_design(10, 32);
  const Truth truth{{1, 300.0}, {16, -150.0}, {512, 100.0}};
  Rng rng(3);
  const FactorialEffects fx = estimate_effects(d, simulate(d, truth, 20.0, 1, rng));
  EXPECT_EQ(fx.method, EffectErrorMethod::lenth_pse);
  EXPECT_EQ(fx.error_contrasts, 31);
  EXPECT_NEAR(fx.df, 31.0 / 3.0, 1e-12);
  expect_recovered(fx, truth);
  EXPECT_NEAR(fx.standard_error, 2.0 * 20.0 / std::sqrt(32.0), 4.0);
}

// With no true effects, the 95% CIs cover 0 about 95% of the time: exactly for replicates, close
// to it for Lenth's PSE (Lenth 1989) and the pooled higher-order contrasts.
TEST(FactorialEffects, NullCoverage) {
  struct Case {
    int factors, runs, reps;
    double lo, hi;
  };
  for (const Case& c :
       {Case{5, 16, 2, 0.935, 0.965}, Case{5, 16, 1, 0.93, 0.99}, Case{10, 128, 1, 0.935, 0.965}}) {
    const FractionalFactorial d = standard_design(c.factors, c.runs);
    Rng rng(2024 + c.reps + c.runs);
    int covered = 0, total = 0;
    for (int sim = 0; sim < 400; ++sim) {
      const FactorialEffects fx = estimate_effects(d, simulate(d, {}, 10.0, c.reps, rng));
      for (const EffectEstimate& e : fx.effects) {
        covered += !e.distinguishable;
        ++total;
      }
    }
    const double coverage = static_cast<double>(covered) / total;
    EXPECT_GT(coverage, c.lo) << c.runs << " runs, " << c.reps << " reps";
    EXPECT_LT(coverage, c.hi) << c.runs << " runs, " << c.reps << " reps";
  }
}

// Lenth's PSE trims contrasts above 2.5 s0: |c| = 1, 2, 3, 4, 100; s0 = 1.5 * 3 = 4.5, the 100
// is trimmed (>= 11.25), PSE = 1.5 * median(1, 2, 3, 4) = 3.75. Empty: 0.
TEST(FactorialEffects, LenthPseudoStandardErrorTrimsActiveContrasts) {
  EXPECT_DOUBLE_EQ(lenth_pseudo_standard_error({4, 1, 100, 3, 2}), 3.75);
  EXPECT_DOUBLE_EQ(lenth_pseudo_standard_error({}), 0.0);
}

// The PSE is computed whatever the method: with replicates it is still Lenth's of the contrasts
// (2^2 of y = 1, 2, 3, 5 twice, +-0.5: the same contrasts as above, PSE 2.25).
TEST(FactorialEffects, LenthPseudoStandardErrorBesideTheReplicateError) {
  const FactorialEffects fx =
      estimate_effects(full_factorial(2), {{0.5, 1.5}, {1.5, 2.5}, {2.5, 3.5}, {4.5, 5.5}});
  EXPECT_EQ(fx.method, EffectErrorMethod::replicates);
  EXPECT_DOUBLE_EQ(fx.lenth_pse, 2.25);
}

TEST(FactorialEffects, InputErrors) {
  const FractionalFactorial d = full_factorial(2);
  EXPECT_THROW(estimate_effects(d, {{1}, {2}, {3}}), InputError);
  EXPECT_THROW(estimate_effects(d, {{1}, {}, {3}, {4}}), InputError);
  EXPECT_THROW(estimate_effects(d, {{1}, {NAN}, {3}, {4}}), InputError);
  EXPECT_THROW(estimate_effects(d, {{1}, {2}, {3}, {4}}, 1.0), InputError);
}

TEST(FactorialEffects, HalfNormalPositions) {
  EXPECT_NEAR(half_normal_quantile(0, 1), 0.6744897501960817, 1e-12);  // Phi^-1(0.75)
  EXPECT_LT(half_normal_quantile(0, 31), half_normal_quantile(30, 31));
  EXPECT_EQ(effect_error_method_name(EffectErrorMethod::higher_order_contrasts),
            "higher-order-contrasts");
}

}  // namespace
}  // namespace codelevel::stats
