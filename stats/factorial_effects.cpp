#include "stats/factorial_effects.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "common/error.h"

namespace codelevel::stats {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double t_quantile(double p, double df) {
  return boost::math::quantile(boost::math::students_t(df), p);
}

bool by_magnitude(const EffectEstimate& a, const EffectEstimate& b) {
  const double ma = std::abs(a.estimate), mb = std::abs(b.estimate);
  if (ma != mb) return ma > mb;
  return a.alias.contrast < b.alias.contrast;
}

}  // namespace

double lenth_pseudo_standard_error(const std::vector<double>& abs_contrasts) {
  if (abs_contrasts.empty()) return 0.0;
  const double s0 = 1.5 * median(abs_contrasts);
  std::vector<double> trimmed;
  for (double a : abs_contrasts) {
    if (a < 2.5 * s0) trimmed.push_back(a);
  }
  return trimmed.empty() ? 0.0 : 1.5 * median(trimmed);
}

std::string_view effect_error_method_name(EffectErrorMethod method) {
  switch (method) {
    case EffectErrorMethod::replicates:
      return "replicates";
    case EffectErrorMethod::higher_order_contrasts:
      return "higher-order-contrasts";
    case EffectErrorMethod::lenth_pse:
      return "lenth-pse";
  }
  return "";
}

FactorialEffects estimate_effects(const FractionalFactorial& design,
                                  const std::vector<std::vector<double>>& responses,
                                  double confidence) {
  const int n_runs = design.runs();
  if (static_cast<int>(responses.size()) != n_runs) {
    throw InputError(fmt::format("the design has {} runs but {} responses were given", n_runs,
                                 responses.size()));
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError(fmt::format("confidence must be in (0, 1), got {}", confidence));
  }
  FactorialEffects out;
  out.confidence = confidence;
  out.replicates_min = INT32_MAX;
  std::vector<double> mean(n_runs, 0.0);
  double within_ss = 0.0, inv_n_sum = 0.0;
  int within_df = 0;
  for (int r = 0; r < n_runs; ++r) {
    const auto& v = responses[r];
    if (v.empty()) throw InputError(fmt::format("run {} of the design has no response", r + 1));
    for (double x : v) {
      if (!std::isfinite(x)) {
        throw InputError(fmt::format("run {} of the design has a non-finite response", r + 1));
      }
      mean[r] += x;
    }
    mean[r] /= static_cast<double>(v.size());
    for (double x : v) within_ss += (x - mean[r]) * (x - mean[r]);
    within_df += static_cast<int>(v.size()) - 1;
    inv_n_sum += 1.0 / static_cast<double>(v.size());
    out.replicates_min = std::min(out.replicates_min, static_cast<int>(v.size()));
    out.replicates_max = std::max(out.replicates_max, static_cast<int>(v.size()));
  }

  // Every contrast column c = 1..N-1 (a base-factor word) with its effects up to 2FIs.
  std::map<EffectWord, AliasSet> sets;
  for (const AliasSet& s : alias_structure(design)) sets[s.contrast] = s;
  std::vector<EffectEstimate> all;
  for (EffectWord c = 1; c < static_cast<EffectWord>(n_runs); ++c) {
    EffectEstimate e;
    auto it = sets.find(c);
    e.alias = it != sets.end() ? it->second : AliasSet{c, {}, (1 << design.added())};
    double sum = 0.0;
    for (int r = 0; r < n_runs; ++r) sum += design.sign(r, c) * mean[r];
    e.estimate = 2.0 * sum / n_runs;
    all.push_back(e);
  }

  std::vector<double> higher_sq, abs_all;
  for (const EffectEstimate& e : all) {
    abs_all.push_back(std::abs(e.estimate));
    if (e.alias.effects.empty()) higher_sq.push_back(e.estimate * e.estimate);
  }
  out.lenth_pse = lenth_pseudo_standard_error(abs_all);
  if (out.replicates_min >= 2) {
    out.method = EffectErrorMethod::replicates;
    out.df = within_df;
    const double s2 = within_ss / within_df;
    out.standard_error = 2.0 / n_runs * std::sqrt(s2 * inv_n_sum);
  } else if (static_cast<int>(higher_sq.size()) >= kMinPooledContrasts) {
    out.method = EffectErrorMethod::higher_order_contrasts;
    out.df = static_cast<double>(higher_sq.size());
    double s = 0.0;
    for (double q : higher_sq) s += q;
    out.standard_error = std::sqrt(s / out.df);
    out.error_contrasts = static_cast<int>(higher_sq.size());
  } else {
    out.method = EffectErrorMethod::lenth_pse;
    out.standard_error = lenth_pseudo_standard_error(abs_all);
    out.df = static_cast<double>(abs_all.size()) / 3.0;
    out.error_contrasts = static_cast<int>(abs_all.size());
  }

  for (EffectEstimate& e : all) {
    if (e.alias.effects.empty()) {
      out.higher.push_back(e);
    } else {
      out.effects.push_back(e);
    }
  }
  const double t = t_quantile(0.5 + 0.5 * confidence, out.df);
  const int m = std::max<int>(1, static_cast<int>(out.effects.size()));
  const double t_sim = t_quantile(0.5 + 0.5 * std::pow(confidence, 1.0 / m), out.df);
  out.margin = t * out.standard_error;
  out.simultaneous_margin = t_sim * out.standard_error;
  for (auto* list : {&out.effects, &out.higher}) {
    for (EffectEstimate& e : *list) {
      e.lo = e.estimate - out.margin;
      e.hi = e.estimate + out.margin;
      e.distinguishable = e.lo > 0.0 || e.hi < 0.0;
      e.simultaneous = std::abs(e.estimate) > out.simultaneous_margin;
    }
    std::sort(list->begin(), list->end(), by_magnitude);
  }
  return out;
}

double half_normal_quantile(int i, int m) {
  return boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * (i + 0.5) / m);
}

}  // namespace codelevel::stats
