#include "report/non_finite_metric.h"

#include <cmath>

namespace codelevel::report {

std::string non_finite_text(double value) {
  if (std::isnan(value)) return "NaN";
  return value > 0 ? "+infinity" : "-infinity";
}

std::optional<std::string> non_finite_metric(const AgentRun& run) {
  for (std::size_t i = 0; i < run.mean_returns.size(); ++i) {
    if (!std::isfinite(run.mean_returns[i])) {
      return "mean_return = " + non_finite_text(run.mean_returns[i]) + " at iteration " +
             std::to_string(i);
    }
  }
  const std::vector<double> last = results::last_episode_returns(run);
  const std::size_t n = last.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(last[i])) {
      return "episode return = " + non_finite_text(last[i]) + " in the " + std::to_string(n - i) +
             "th-last episode";
    }
  }
  for (const auto* list : {&run.train_diagnostics, &run.heldout_diagnostics}) {
    const char* batch = list == &run.train_diagnostics ? "train" : "heldout";
    for (const DiagnosticPoint& p : *list) {
      for (const auto& [name, v] :
           {std::pair{"mean_kl", p.mean_kl}, {"max_kl", p.max_kl}, {"max_ratio", p.max_ratio}}) {
        if (!std::isfinite(v)) {
          return std::string(batch) + " " + name + " = " + non_finite_text(v) + " at iteration " +
                 std::to_string(p.iteration);
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace codelevel::report
