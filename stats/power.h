// Power of Welch's two-sample comparison of means, for regression checks: how small a difference
// two sets of agents can detect (Colas et al., "How Many Random Seeds?", 2018).
//
// Each arm is summarised by its mean, the squared standard error of that mean, and the degrees of
// freedom of that variance estimate (n - 1 for a sample of n agents; a published mean with a CI
// gives se = (hi - lo) / (2 z_{(1+confidence)/2}) with the df of its agent count). With
// se = sqrt(se2_a + se2_b) and the Welch-Satterthwaite df
//   nu = se^4 / (se2_a^2 / df_a + se2_b^2 / df_b)
// the level-alpha two-sided test has critical value c = t_{1-alpha/2, nu}; the CI of the
// difference is diff +- c se; the power to detect a true difference e is the noncentral t's
// (both tails; boost::math::non_central_t)
//   power(e) = P(T'_{nu, delta} > c) + P(T'_{nu, delta} < -c),  delta = |e| / se,
// exact for equal variances (pooled df) and the usual approximation for Welch's test (Welch df);
// the normal shifted by delta for infinite nu. The smallest difference detected with power p is
// delta_p se with power(delta_p se) = p (bisection), so the power there is p, not less. (Up to
// 2026-12-24 it was the shifted-t approximation (c + t_{p, nu}) se of Colas et al., which at
// small nu promises more power than the test has: 79.7% where it said 80%.)
#pragma once

#include <span>

namespace codelevel::stats {

// One arm of a two-sample comparison of means.
struct ArmSummary {
  double mean = 0.0;  // mean over agents, score units
  double se2 = 0.0;   // squared standard error of the mean, score units^2
  double df = 0.0;    // degrees of freedom of se2 (n - 1; infinity if se2 is known exactly)
  int n = 0;          // agents behind the mean (0 if unknown)
};

// The arm of a sample of per-agent scores: mean, s^2 / n with the unbiased variance, df n - 1.
// Throws codelevel::InputError if the sample has fewer than 2 values or a non-finite one.
ArmSummary arm_from_sample(std::span<const double> scores);

// The arm of a published mean with a two-sided CI at `confidence` from `agents` agents (df
// agents - 1; infinity if agents <= 1 is unknown, i.e. 0): se = (hi - lo) / (2 z). Throws
// codelevel::InputError for non-finite values, hi < lo, or confidence outside (0, 1).
ArmSummary arm_from_published_ci(double mean, double lo, double hi, double confidence, int agents);

// The arm of the difference a - b of two independent arms' means (a contrast, e.g. PPO - PPO-M):
// mean a - b, se2 a + b, and the Welch-Satterthwaite df (a.se2 + b.se2)^2 / (a.se2^2 / a.df +
// b.se2^2 / b.df), terms with infinite df contributing nothing (infinity if both do); n 0. Two
// such contrasts compared by welch_power give the four-arm Welch-Satterthwaite test. Throws
// codelevel::InputError for a non-finite mean or variance, a negative variance, or df <= 0.
ArmSummary contrast_arm(const ArmSummary& a, const ArmSummary& b);

// Welch's comparison of two arms and its power.
struct WelchPower {
  double diff = 0.0;            // mean_a - mean_b, score units
  double se = 0.0;              // standard error of diff, score units
  double df = 0.0;              // Welch-Satterthwaite degrees of freedom (infinity if se = 0)
  double critical = 0.0;        // c = t_{1-alpha/2, df}
  double ci_lo = 0.0;           // diff - c se: lower end of the (1 - alpha) CI of the difference
  double ci_hi = 0.0;           // diff + c se
  double p_value = 0.0;         // two-sided p of "equal means" (1 if se = 0 and diff = 0, else 0)
  double min_detectable = 0.0;  // smallest difference detected with the requested power
                                // (noncentral t, header formula), score units
  double alpha = 0.0;           // test level
  double power = 0.0;           // the power min_detectable refers to
};

// Compares arm a with arm b at level `alpha` (in (0, 1)); `power` in (0, 1) sets
// min_detectable. Throws codelevel::InputError for invalid levels or non-finite arms.
WelchPower welch_power(const ArmSummary& a, const ArmSummary& b, double alpha, double power = 0.8);

// The smallest difference the level-alpha two-sided test with standard error `se` and `df`
// degrees of freedom detects with `power`: delta se with welch_power_at(delta se) = power (the
// noncentral t's, header formula), score units; 0 if se = 0. Throws codelevel::InputError for
// invalid levels.
double min_detectable_at(double se, double df, double alpha, double power);

// Power of the level-alpha two-sided test with standard error `se` and `df` degrees of freedom
// to detect a true difference `effect` (noncentral t, header formula; 1 if se = 0 and effect !=
// 0).
double welch_power_at(double effect, double se, double df, double alpha);

// The fewest agents a new arm with per-agent standard deviation `sd` (score units) needs for its
// Welch comparison with arm `b` to detect a true difference `effect` with `power` at level `alpha`
// (min_detectable <= |effect|, df n - 1); 0 if more than `max_agents` would be needed, as when
// b's own standard error alone is too large. Throws codelevel::InputError for invalid inputs.
int agents_to_detect(double effect, double sd, const ArmSummary& b, double alpha, double power,
                     int max_agents = 100000);

// The fewest agents per arm two equal arms with per-agent standard deviation `sd` (score units)
// need to detect a true difference `effect` with `power` at level `alpha`; 0 if more than
// `max_agents`. Throws codelevel::InputError for invalid inputs.
int equal_arms_to_detect(double effect, double sd, double alpha, double power,
                         int max_agents = 100000);

}  // namespace codelevel::stats
