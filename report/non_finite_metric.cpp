#include "report/non_finite_metric.h"

#include <cmath>

namespace codelevel::report {

std::optional<NonFiniteMetric> non_finite_metric(const AgentRun& run) {
  for (std::size_t i = 0; i < run.mean_returns.size(); ++i) {
    if (!std::isfinite(run.mean_returns[i])) {
      return NonFiniteMetric{NonFiniteSeries::mean_return, "", run.mean_returns[i],
                             static_cast<int>(i)};
    }
  }
  const std::vector<double> last = results::last_episode_returns(run);
  const std::size_t n = last.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(last[i])) {
      return NonFiniteMetric{NonFiniteSeries::episode_return, "", last[i], static_cast<int>(n - i)};
    }
  }
  for (const auto* list : {&run.train_diagnostics, &run.heldout_diagnostics}) {
    const NonFiniteSeries series = list == &run.train_diagnostics
                                       ? NonFiniteSeries::train_diagnostic
                                       : NonFiniteSeries::heldout_diagnostic;
    for (const DiagnosticPoint& p : *list) {
      for (const auto& [name, v] :
           {std::pair{"mean_kl", p.mean_kl}, {"max_kl", p.max_kl}, {"max_ratio", p.max_ratio}}) {
        if (!std::isfinite(v)) return NonFiniteMetric{series, name, v, p.iteration};
      }
    }
  }
  return std::nullopt;
}

std::optional<CellExclusion> cell_exclusion(const std::vector<AgentRun>& finished) {
  CellExclusion e;
  for (const AgentRun& run : finished) {
    if (auto bad = non_finite_metric(run)) {
      e.runs.push_back({run.run_id, run.replicate, std::move(*bad)});
    }
  }
  if (e.runs.empty()) return std::nullopt;
  return e;
}

}  // namespace codelevel::report
