#include "harness/divergence_check.h"

#include <cmath>

#include "algos/iteration_fields.h"

namespace codelevel::harness {

namespace {

std::string value_text(double v) {
  if (std::isnan(v)) return "nan";
  return v > 0 ? "inf" : "-inf";
}

}  // namespace

std::string divergence_reason(const IterationMetrics& m) {
  auto reason = [&](const std::string& name, double v) {
    return "non-finite " + name + " (" + value_text(v) + ") at iteration " +
           std::to_string(m.iteration);
  };
  for (const auto& f : iteration_fields()) {
    const double v = iteration_value(f, m);
    if (f.checked_finite && !std::isfinite(v)) return reason(f.name, v);
  }
  if (!m.has_diagnostics) return "";
  for (const auto& b : diagnostics_batches()) {
    for (const auto& f : diagnostics_fields()) {
      const double v = f.value(b.stats(m));
      if (!std::isfinite(v)) return reason(std::string("diagnostics.") + b.name + "." + f.name, v);
    }
  }
  return "";
}

}  // namespace codelevel::harness
