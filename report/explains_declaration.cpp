#include "report/explains_declaration.h"

#include <toml++/toml.h>

#include "common/error.h"
#include "report/report_section.h"

namespace codelevel::report {

namespace {

[[noreturn]] void fail(const Study& s, const std::string& what) {
  throw InputError("study " + s.source + ": [report] explains: " + what);
}

// A grid-free cell name: exactly "<algo>/<env>", both non-empty, without spaces.
bool is_table_cell(const std::string& cell) {
  const std::size_t slash = cell.find('/');
  return slash != std::string::npos && slash > 0 && slash + 1 < cell.size() &&
         cell.find('/', slash + 1) == std::string::npos &&
         cell.find_first_of(" \t") == std::string::npos;
}

}  // namespace

std::optional<ExplainsDeclaration> explains_declaration(const Study& s) {
  const toml::table root = parse_report_section(s);
  const toml::node* node = root.at_path("report.explains").node();
  if (node == nullptr) return std::nullopt;
  const toml::table* t = node->as_table();
  if (t == nullptr) fail(s, "must be a table { study = ..., cell = ..., candidate = ... }");
  ExplainsDeclaration d;
  for (const auto& [key, value] : *t) {
    const std::string name(key.str());
    std::string* field = name == "study"       ? &d.study
                         : name == "cell"      ? &d.cell
                         : name == "candidate" ? &d.candidate
                                               : nullptr;
    if (field == nullptr) fail(s, "unknown key '" + name + "' (known: study, cell, candidate)");
    if (!value.is_string() || value.value<std::string>()->empty()) {
      fail(s, "'" + name + "' must be a non-empty string");
    }
    *field = *value.value<std::string>();
  }
  if (d.study.empty()) fail(s, "missing 'study'");
  if (d.cell.empty()) fail(s, "missing 'cell'");
  if (d.candidate.empty()) fail(s, "missing 'candidate'");
  if (!is_table_cell(d.cell)) {
    fail(s, "cell '" + d.cell + "' is not '<algo>/<env>' (a cell of the paper table)");
  }
  if (d.study == s.name) fail(s, "study '" + d.study + "' is this study");
  return d;
}

}  // namespace codelevel::report
