#include "report/ablation_claims.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "stats/contrast_ci.h"
#include "stats/hypothesis_tests.h"
#include "stats/multiple_testing.h"

namespace codelevel::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The key of a cell's toggle combination: its values in toggle order.
std::string combination(const AblationCell& c, const std::vector<AblationToggle>& toggles) {
  std::string key;
  for (const AblationToggle& t : toggles) {
    const auto it = c.toggles.find(t.key);
    key += (it == c.toggles.end() ? std::string("?") : it->second) + '\x1f';
  }
  return key;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? kNaN : s / static_cast<double>(v.size());
}

// The best cell per combination, given every cell's scores (`scores[i]` for cells[i]).
std::vector<std::size_t> best_of(const std::vector<AblationCell>& cells,
                                 const std::vector<std::vector<double>>& scores,
                                 const std::vector<AblationToggle>& toggles) {
  std::map<std::string, std::size_t> best;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (scores[i].empty()) continue;
    const std::string key = combination(cells[i], toggles);
    const auto it = best.find(key);
    if (it == best.end()) {
      best.emplace(key, i);
      continue;
    }
    const double m = mean(scores[i]), b = mean(scores[it->second]);
    if (m > b || (m == b && cells[i].lr_index < cells[it->second].lr_index)) it->second = i;
  }
  std::vector<std::size_t> out;
  for (const auto& [key, i] : best) out.push_back(i);
  return out;
}

// The best-lr agents' scores split by `toggle`: {on, off}.
std::pair<std::vector<double>, std::vector<double>> split(
    const std::vector<AblationCell>& cells, const std::vector<std::vector<double>>& scores,
    const std::vector<std::size_t>& best, const AblationToggle& toggle) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (std::size_t i : best) {
    const auto it = cells[i].toggles.find(toggle.key);
    if (it == cells[i].toggles.end()) continue;
    if (it->second != toggle.on && it->second != toggle.off) continue;
    auto& side = it->second == toggle.on ? out.first : out.second;
    side.insert(side.end(), scores[i].begin(), scores[i].end());
  }
  return out;
}

std::vector<std::vector<double>> scores_of(const std::vector<AblationCell>& cells) {
  std::vector<std::vector<double>> s;
  for (const AblationCell& c : cells) s.push_back(c.scores);
  return s;
}

// Each tested claim's Welch interval at the confidence of its Holm step (see the header).
void holm_step_intervals(std::vector<AblationClaim>& claims,
                         const std::vector<std::vector<double>>& on,
                         const std::vector<std::vector<double>>& off, double alpha) {
  const std::size_t m = claims.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return claims[a].p < claims[b].p; });
  std::size_t rejected = 0;
  for (const AblationClaim& c : claims) rejected += c.holm_p < alpha ? 1 : 0;
  for (std::size_t k = 0; k < m; ++k) {
    AblationClaim& c = claims[order[k]];
    if (c.outcome == AblationOutcome::not_tested) continue;
    const std::size_t step = c.holm_p < alpha ? m - k : m - rejected;
    c.ci_confidence = 1.0 - alpha / static_cast<double>(step);
    const stats::ContrastCi ci =
        stats::welch_contrast_ci(on[order[k]], off[order[k]], c.ci_confidence);
    c.ci = {ci.lo, ci.hi};
    if (ci.se == 0.0) {
      c.ci = {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
  }
}

}  // namespace

std::vector<std::size_t> best_lr_cells(const std::vector<AblationCell>& cells,
                                       const std::vector<AblationToggle>& toggles) {
  return best_of(cells, scores_of(cells), toggles);
}

std::vector<AblationClaim> ablation_claims(const std::vector<AblationTask>& tasks,
                                           const std::vector<AblationToggle>& toggles,
                                           double alpha) {
  std::vector<AblationClaim> claims;
  std::vector<std::vector<double>> ons, offs;
  for (const AblationTask& task : tasks) {
    std::size_t ready = 0;
    for (const AblationCell& c : task.cells) ready += c.scores.size() >= 2 ? 1 : 0;
    const bool testable = ready == task.expected_cells && task.cells.size() == task.expected_cells;
    const std::vector<std::vector<double>> all = scores_of(task.cells);
    const std::vector<std::size_t> best = best_of(task.cells, all, toggles);
    std::size_t top = task.cells.size();
    for (std::size_t i : best) {
      if (top == task.cells.size() || mean(all[i]) > mean(all[top])) top = i;
    }
    for (const AblationToggle& toggle : toggles) {
      AblationClaim c;
      c.env = task.env;
      c.toggle = toggle;
      c.cells_ready = ready;
      c.cells_expected = task.expected_cells;
      c.effect = kNaN;
      c.ci = {kNaN, kNaN};
      const auto [on, off] = split(task.cells, all, best, toggle);
      c.n_on = on.size();
      c.n_off = off.size();
      if (testable && on.size() >= 2 && off.size() >= 2) {
        c.effect = mean(on) - mean(off);
        c.p = stats::welch_t_test(on, off).p_value;
        if (std::isnan(c.p)) c.p = 1.0;
        const auto it = task.cells[top].toggles.find(toggle.key);
        c.best_has_on = it != task.cells[top].toggles.end() && it->second == toggle.on;
        c.outcome = AblationOutcome::not_shown;
      }
      claims.push_back(c);
      ons.push_back(on);
      offs.push_back(off);
    }
  }
  std::vector<double> p;
  for (const AblationClaim& c : claims) p.push_back(c.p);
  const std::vector<double> adjusted = stats::holm_adjusted(p);
  for (std::size_t i = 0; i < claims.size(); ++i) {
    claims[i].holm_p = adjusted[i];
    if (claims[i].outcome == AblationOutcome::not_shown && adjusted[i] < alpha) {
      claims[i].outcome = AblationOutcome::holds;
    }
  }
  holm_step_intervals(claims, ons, offs, alpha);
  return claims;
}

}  // namespace codelevel::report
