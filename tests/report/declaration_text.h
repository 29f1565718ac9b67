// Helpers of the tests of a study's [report] declaration: the one-line error a study text raises,
// and a declaration's text with one key's line taken out.
#pragma once

#include <string>

#include "common/error.h"
#include "report/report_declaration.h"
#include "results/study.h"

namespace codelevel::report::testing {

// The message of the InputError that declaring the report of `study_text` raises ("" if none).
inline std::string declaration_error(const std::string& study_text) {
  try {
    report_declaration(results::parse_study(study_text, "studies/p.toml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// `text` without its lines that set `key` ("key = ..."), plus `extra` at the end.
inline std::string without_key(const std::string& text, const std::string& key,
                               const std::string& extra = "") {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = text.substr(at, end - at + 1);
    if (line.rfind(key + " =", 0) != 0) out += line;
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return out + extra;
}

}  // namespace codelevel::report::testing
