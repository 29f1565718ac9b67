#include "report/ablation_factorial.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <optional>

#include "common/error.h"

namespace codelevel::report {
namespace {

// The combination of a cell as a bit mask (bit t: toggle t on), or none if a toggle's value is
// missing or neither of its two grid values.
std::optional<unsigned> mask_of(const AblationCell& c, const std::vector<AblationToggle>& toggles) {
  unsigned mask = 0;
  for (std::size_t t = 0; t < toggles.size(); ++t) {
    const auto it = c.toggles.find(toggles[t].key);
    if (it == c.toggles.end()) return std::nullopt;
    if (it->second == toggles[t].on) {
      mask |= 1u << t;
    } else if (it->second != toggles[t].off) {
      return std::nullopt;
    }
  }
  return mask;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

// The combinations' responses and agent counts, indexed by mask.
struct Responses {
  std::vector<double> y;  // best-lr mean per combination, score units
  std::vector<double> n;  // its agents
  double sd = 0.0;        // pooled within-cell sd, score units
  double df = 0.0;        // its degrees of freedom
  double q = 0.0;         // t quantile of the intervals
};

// The contrast sum_m w(m) y_m with its interval; `w` returns each combination's weight.
template <typename Weight>
FactorialEstimate contrast(const Responses& r, Weight w) {
  double value = 0.0, var = 0.0;
  for (unsigned m = 0; m < r.y.size(); ++m) {
    const double wm = w(m);
    value += wm * r.y[m];
    var += wm * wm / r.n[m];
  }
  FactorialEstimate e;
  e.value = value;
  e.se = r.sd * std::sqrt(var);
  e.ci = {value - r.q * e.se, value + r.q * e.se};
  return e;
}

bool on(unsigned m, std::size_t t) { return ((m >> t) & 1u) != 0; }

// The effect of toggle t over the combinations that `keep` selects (`count` of them in all).
template <typename Keep>
FactorialEstimate effect_within(const Responses& r, std::size_t t, double count, Keep keep) {
  return contrast(r, [&](unsigned m) {
    if (!keep(m)) return 0.0;
    return (on(m, t) ? 2.0 : -2.0) / count;
  });
}

std::optional<AblationFactorial> factorial_of(const AblationTask& task,
                                              const std::vector<AblationToggle>& toggles,
                                              double confidence) {
  if (toggles.empty() || task.cells.size() != task.expected_cells) return std::nullopt;
  AblationFactorial f;
  f.env = task.env;
  f.toggles = toggles;
  f.confidence = confidence;
  double ss = 0.0;
  for (const AblationCell& c : task.cells) {
    if (c.scores.size() < 2) return std::nullopt;
    const double m = mean(c.scores);
    for (double x : c.scores) ss += (x - m) * (x - m);
    f.agents += c.scores.size();
  }
  f.cells = task.cells.size();
  f.df = static_cast<double>(f.agents) - static_cast<double>(f.cells);
  f.pooled_sd = std::sqrt(ss / f.df);
  const std::size_t combinations = std::size_t{1} << toggles.size();
  Responses r;
  r.y.assign(combinations, 0.0);
  r.n.assign(combinations, 0.0);
  r.sd = f.pooled_sd;
  r.df = f.df;
  r.q = boost::math::quantile(boost::math::students_t(f.df), 0.5 + 0.5 * confidence);
  std::vector<bool> seen(combinations, false);
  for (std::size_t i : best_lr_cells(task.cells, toggles)) {
    const std::optional<unsigned> m = mask_of(task.cells[i], toggles);
    if (!m || seen[*m]) return std::nullopt;
    seen[*m] = true;
    r.y[*m] = mean(task.cells[i].scores);
    r.n[*m] = static_cast<double>(task.cells[i].scores.size());
  }
  for (bool s : seen) {
    if (!s) return std::nullopt;
  }
  const double all = static_cast<double>(combinations);
  for (std::size_t t = 0; t < toggles.size(); ++t) {
    ToggleEffects e;
    e.toggle = toggles[t];
    e.main = effect_within(r, t, all, [](unsigned) { return true; });
    for (std::size_t q = 0; q < toggles.size(); ++q) {
      if (q == t) continue;
      SimpleEffects s;
      s.within = q;
      s.at_on = effect_within(r, t, all / 2.0, [&](unsigned m) { return on(m, q); });
      s.at_off = effect_within(r, t, all / 2.0, [&](unsigned m) { return !on(m, q); });
      e.simple.push_back(s);
    }
    f.effects.push_back(std::move(e));
  }
  for (std::size_t a = 0; a < toggles.size(); ++a) {
    for (std::size_t b = a + 1; b < toggles.size(); ++b) {
      FactorialInteraction x;
      x.a = a;
      x.b = b;
      x.estimate = contrast(
          r, [&](unsigned m) { return (on(m, a) ? 4.0 : -4.0) * (on(m, b) ? 1.0 : -1.0) / all; });
      f.interactions.push_back(x);
    }
  }
  return f;
}

}  // namespace

std::vector<AblationFactorial> ablation_factorials(const std::vector<AblationTask>& tasks,
                                                   const std::vector<AblationToggle>& toggles,
                                                   double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("ablation factorial: confidence must be in (0, 1)");
  }
  std::vector<AblationFactorial> out;
  for (const AblationTask& task : tasks) {
    if (std::optional<AblationFactorial> f = factorial_of(task, toggles, confidence)) {
      out.push_back(std::move(*f));
    }
  }
  return out;
}

}  // namespace codelevel::report
