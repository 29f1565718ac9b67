// Three-valued verdicts: a claim or an order between two estimates either holds, is reversed,
// or is not resolved by the data -- and then the report says why (CIs overlap, too few agents,
// a cell missing or excluded).
#pragma once

#include <string>

namespace codelevel::report {

// What the data say about a claim "a > b".
enum class Resolution {
  holds,         // a's CI lies entirely above b's
  reversed,      // a's CI lies entirely below b's
  not_resolved,  // the CIs overlap, or a CI is missing (reason given alongside)
};

// The resolution's text ("holds", "reversed", "not resolved").
std::string resolution_text(Resolution r);

// "a > b" from two CIs [a_lo, a_hi] and [b_lo, b_hi]: holds if a_lo > b_hi, reversed if
// a_hi < b_lo, otherwise not resolved (also when any end is NaN).
Resolution order_of(double a_lo, double a_hi, double b_lo, double b_hi);

}  // namespace codelevel::report
