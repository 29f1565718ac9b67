// The paper's claims a study may check (its [report] claims = [...], report/report_declaration.h):
// each with its id, the sentence the report prints and how it is computed from the cells.
#pragma once

#include <string>
#include <vector>

namespace codelevel::report {

// How a claim is computed.
enum class ClaimComputation {
  ci_above,        // on every env: algorithm `a`'s mean CI lies above algorithm `b`'s
  acli_above_aai,  // on every env: the ACLI CI lies above the AAI CI (needs aai and acli)
};

// One claim of the paper.
struct ClaimSpec {
  std::string id;    // as named in [report] claims, e.g. "trpo-plus-gt-trpo"
  std::string text;  // as printed, e.g. "TRPO+ > TRPO"
  ClaimComputation computation = ClaimComputation::ci_above;
  std::string a;                        // ci_above: the algorithm claimed higher
  std::string b;                        // ci_above: the algorithm claimed lower
  std::vector<std::string> algos;       // algorithms the study must run
  std::vector<std::string> aggregates;  // aggregates the study must declare ("aai", "acli")
};

// Every known claim, in the order the reports list them.
const std::vector<ClaimSpec>& claim_registry();

// The claim named `id`, or nullptr.
const ClaimSpec* find_claim(const std::string& id);

}  // namespace codelevel::report
