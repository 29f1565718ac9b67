#include "results/study_toml.h"

#include <fmt/format.h>

#include <cmath>

#include "common/error.h"

namespace codelevel::results {

void study_fail(const std::string& source, const toml::node* where, const std::string& msg) {
  std::string loc = source;
  if (where != nullptr && where->source().begin.line > 0) {
    loc += ":" + std::to_string(where->source().begin.line);
  }
  throw InputError("study " + loc + ": " + msg);
}

std::string study_scalar_text(const std::string& source, const toml::node& n,
                              const std::string& what) {
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) {
    // -0.0 keeps its point: "-0" would read back as the integer 0 and lose the sign.
    if (f->get() == 0.0 && std::signbit(f->get())) return "-0.0";
    return fmt::format("{}", f->get());
  }
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  study_fail(source, &n, what + " is not a string, number or boolean");
}

}  // namespace codelevel::results
