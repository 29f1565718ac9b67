#include "report/diverged_run.h"

namespace codelevel::report {

bool is_divergence_reason(const std::string& failure_reason) {
  return failure_reason.rfind("non-finite ", 0) == 0;
}

std::vector<std::string> divergence_reasons(const CellResults& cell) {
  std::vector<std::string> out;
  for (const std::string& r : cell.failure_reasons) {
    if (is_divergence_reason(r)) out.push_back(r);
  }
  return out;
}

}  // namespace codelevel::report
