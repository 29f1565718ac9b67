#include "harness/divergence_check.h"

#include <cmath>
#include <string_view>
#include <vector>

namespace codelevel::harness {

namespace {

std::string value_text(double v) {
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

}  // namespace

std::string divergence_reason(const IterationMetrics& m) {
  std::vector<std::pair<std::string_view, double>> fields = {
      {"mean_return", m.mean_return}, {"policy_loss", m.policy_loss}, {"value_loss", m.value_loss},
      {"entropy", m.entropy},         {"mean_std", m.mean_std},       {"policy_lr", m.policy_lr},
      {"value_lr", m.value_lr},       {"kl_bound", m.kl_bound},
  };
  if (m.has_diagnostics) {
    const auto& t = m.diagnostics.train;
    const auto& h = m.diagnostics.heldout;
    fields.insert(fields.end(), {{"diagnostics.train.mean_kl", t.mean_kl},
                                 {"diagnostics.train.max_kl", t.max_kl},
                                 {"diagnostics.train.max_ratio", t.max_ratio},
                                 {"diagnostics.heldout.mean_kl", h.mean_kl},
                                 {"diagnostics.heldout.max_kl", h.max_kl},
                                 {"diagnostics.heldout.max_ratio", h.max_ratio}});
  }
  for (const auto& [name, v] : fields) {
    if (!std::isfinite(v)) {
      return "non-finite " + std::string(name) + " (" + value_text(v) + ") at iteration " +
             std::to_string(m.iteration);
    }
  }
  return "";
}

}  // namespace codelevel::harness
