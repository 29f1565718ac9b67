// The rows a prepared statement gives, each read into a value: the loop of the results layer's
// queries that list rows.
#pragma once

#include <type_traits>
#include <vector>

#include "results/sqlite.h"

namespace codelevel::results {

// Steps `s` to its end and returns `read` of each row it gives, in order.
template <typename Read>
auto statement_rows(Stmt& s, Read read) -> std::vector<std::invoke_result_t<Read&, const Stmt&>> {
  std::vector<std::invoke_result_t<Read&, const Stmt&>> out;
  while (s.step()) out.push_back(read(static_cast<const Stmt&>(s)));
  return out;
}

}  // namespace codelevel::results
