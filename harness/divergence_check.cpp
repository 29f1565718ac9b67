#include "harness/divergence_check.h"

#include <cmath>
#include <utility>

namespace codelevel::harness {

namespace {

// Names the first NaN field of `m`, or returns "" if there is none.
std::string nan_field(const IterationMetrics& m) {
  const std::pair<const char*, double> fields[] = {
      {"mean_return", m.mean_return}, {"policy_loss", m.policy_loss}, {"value_loss", m.value_loss},
      {"entropy", m.entropy},         {"mean_std", m.mean_std},       {"policy_lr", m.policy_lr},
      {"value_lr", m.value_lr},       {"kl_bound", m.kl_bound},
  };
  for (const auto& [name, v] : fields) {
    if (std::isnan(v)) return name;
  }
  if (m.has_diagnostics) {
    for (const auto* s : {&m.diagnostics.train, &m.diagnostics.heldout}) {
      if (std::isnan(s->mean_kl) || std::isnan(s->max_kl) || std::isnan(s->max_ratio)) {
        return "diagnostics";
      }
    }
  }
  return "";
}

}  // namespace

std::string divergence_reason(const IterationMetrics& m) {
  const std::string bad = nan_field(m);
  if (bad.empty()) return "";
  return "NaN in " + bad + " at iteration " + std::to_string(m.iteration);
}

}  // namespace codelevel::harness
