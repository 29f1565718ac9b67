#include "report/verdict.h"

namespace codelevel::report {

std::string resolution_text(Resolution r) {
  switch (r) {
    case Resolution::holds:
      return "holds";
    case Resolution::reversed:
      return "reversed";
    case Resolution::not_resolved:
      return "not resolved";
  }
  return "";
}

Resolution order_of(double a_lo, double a_hi, double b_lo, double b_hi) {
  if (a_lo > b_hi) return Resolution::holds;
  if (a_hi < b_lo) return Resolution::reversed;
  return Resolution::not_resolved;
}

}  // namespace codelevel::report
