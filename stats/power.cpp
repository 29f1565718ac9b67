#include "stats/power.h"

#include <cmath>
#include <limits>
#include <string>

#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "common/error.h"

namespace codelevel::stats {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Quantile of Student's t with `df` degrees of freedom (the normal for infinite df).
double t_quantile(double p, double df) {
  if (!std::isfinite(df)) return boost::math::quantile(boost::math::normal(), p);
  return boost::math::quantile(boost::math::students_t(df), p);
}

// CDF of Student's t with `df` degrees of freedom (the normal for infinite df).
double t_cdf(double x, double df) {
  if (!std::isfinite(df)) return boost::math::cdf(boost::math::normal(), x);
  return boost::math::cdf(boost::math::students_t(df), x);
}

// P(T > c) + P(T < -c) for T noncentral t with `df` degrees of freedom and noncentrality
// `delta` >= 0 (the normal shifted by delta for infinite df): the exact power of the two-sided
// level test with critical value c when the true difference is delta standard errors.
double two_sided_power(double c, double df, double delta) {
  if (!std::isfinite(df)) {
    const boost::math::normal z;
    return boost::math::cdf(boost::math::complement(z, c - delta)) +
           boost::math::cdf(z, -c - delta);
  }
  if (delta == 0.0) return 2.0 * t_cdf(-c, df);
  const boost::math::non_central_t t(df, delta);
  return boost::math::cdf(boost::math::complement(t, c)) + boost::math::cdf(t, -c);
}

// The noncentrality delta >= 0 at which two_sided_power(c, df, delta) = power (it rises with
// delta from alpha to 1): bisection to 1e-12 relative width.
double delta_for_power(double c, double df, double power) {
  double lo = 0.0, hi = c + t_quantile(power, df);  // the shifted-t value: a lower bound
  while (two_sided_power(c, df, hi) < power) hi *= 2.0;
  if (two_sided_power(c, df, lo) >= power) return 0.0;
  while (hi - lo > 1e-12 * hi) {
    const double mid = 0.5 * (lo + hi);
    (two_sided_power(c, df, mid) < power ? lo : hi) = mid;
  }
  return hi;
}

void check_level(double level, const char* name) {
  if (!(level > 0.0 && level < 1.0)) {
    throw InputError(std::string("power analysis: ") + name + " must be in (0, 1), got " +
                     std::to_string(level));
  }
}

}  // namespace

ArmSummary arm_from_sample(std::span<const double> scores) {
  if (scores.size() < 2) {
    throw InputError("power analysis: a sample needs at least 2 agents, got " +
                     std::to_string(scores.size()));
  }
  double mean = 0.0;
  for (double v : scores) {
    if (!std::isfinite(v)) throw InputError("power analysis: the sample holds a non-finite score");
    mean += v;
  }
  const auto n = static_cast<double>(scores.size());
  mean /= n;
  double ss = 0.0;
  for (double v : scores) ss += (v - mean) * (v - mean);
  return {mean, ss / (n - 1.0) / n, n - 1.0, static_cast<int>(scores.size())};
}

ArmSummary arm_from_published_ci(double mean, double lo, double hi, double confidence, int agents) {
  check_level(confidence, "the published CI's confidence");
  if (!std::isfinite(mean) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) {
    throw InputError("power analysis: a published mean and CI must be finite with lo <= hi");
  }
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + confidence / 2.0);
  const double se = (hi - lo) / (2.0 * z);
  return {mean, se * se, agents > 1 ? agents - 1.0 : kInf, agents};
}

ArmSummary contrast_arm(const ArmSummary& a, const ArmSummary& b) {
  for (const ArmSummary* arm : {&a, &b}) {
    if (!std::isfinite(arm->mean) || !std::isfinite(arm->se2) || arm->se2 < 0.0 ||
        !(arm->df > 0.0)) {
      throw InputError("power analysis: an arm has a non-finite mean or variance, or df <= 0");
    }
  }
  const double se2 = a.se2 + b.se2;
  // Terms with infinite df (a known variance) contribute nothing to the denominator.
  double denom = 0.0;
  for (const ArmSummary* arm : {&a, &b}) {
    if (std::isfinite(arm->df)) denom += arm->se2 * arm->se2 / arm->df;
  }
  return {a.mean - b.mean, se2, denom > 0.0 ? se2 * se2 / denom : kInf, 0};
}

double welch_power_at(double effect, double se, double df, double alpha) {
  check_level(alpha, "alpha");
  if (se == 0.0) return effect != 0.0 ? 1.0 : alpha;
  const double c = t_quantile(1.0 - alpha / 2.0, df);
  return two_sided_power(c, df, std::abs(effect) / se);
}

WelchPower welch_power(const ArmSummary& a, const ArmSummary& b, double alpha, double power) {
  check_level(alpha, "alpha");
  check_level(power, "power");
  WelchPower w;
  w.alpha = alpha;
  w.power = power;
  // The difference of the means is the contrast a - b: its se2 and Welch-Satterthwaite df (and
  // the check of both arms).
  const ArmSummary c = contrast_arm(a, b);
  w.diff = c.mean;
  w.se = std::sqrt(c.se2);
  w.df = c.df;
  w.critical = t_quantile(1.0 - alpha / 2.0, w.df);
  w.ci_lo = w.diff - w.critical * w.se;
  w.ci_hi = w.diff + w.critical * w.se;
  if (w.se == 0.0) {
    w.p_value = w.diff == 0.0 ? 1.0 : 0.0;
  } else {
    w.p_value = 2.0 * t_cdf(-std::abs(w.diff) / w.se, w.df);
  }
  w.min_detectable = min_detectable_at(w.se, w.df, alpha, power);
  return w;
}

double min_detectable_at(double se, double df, double alpha, double power) {
  check_level(alpha, "alpha");
  check_level(power, "power");
  if (se == 0.0) return 0.0;
  return delta_for_power(t_quantile(1.0 - alpha / 2.0, df), df, power) * se;
}

namespace {

// The fewest n in [2, max_agents] with detects(n), for a `detects` that once true stays true as n
// grows (min_detectable falls with n: smaller se, more df); 0 if none.
template <typename Detects>
int fewest_agents(int max_agents, Detects detects) {
  if (!detects(max_agents)) return 0;
  int lo = 1, hi = max_agents;  // detects(hi); no n <= lo detects
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    (mid >= 2 && detects(mid) ? hi : lo) = mid;
  }
  return hi;
}

void check_planning(double effect, double sd, int max_agents) {
  if (!std::isfinite(effect) || !std::isfinite(sd) || sd < 0.0 || max_agents < 2) {
    throw InputError(
        "power analysis: planning agents needs a finite effect, a finite sd >= 0 and at least 2 "
        "agents");
  }
}

}  // namespace

int agents_to_detect(double effect, double sd, const ArmSummary& b, double alpha, double power,
                     int max_agents) {
  check_planning(effect, sd, max_agents);
  return fewest_agents(max_agents, [&](int n) {
    const ArmSummary a{b.mean, sd * sd / n, n - 1.0, n};
    return welch_power(a, b, alpha, power).min_detectable <= std::abs(effect);
  });
}

int equal_arms_to_detect(double effect, double sd, double alpha, double power, int max_agents) {
  check_planning(effect, sd, max_agents);
  return fewest_agents(max_agents, [&](int n) {
    const ArmSummary a{0.0, sd * sd / n, n - 1.0, n};
    return welch_power(a, a, alpha, power).min_detectable <= std::abs(effect);
  });
}

}  // namespace codelevel::stats
