#include "report/study_definition.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "common/data_path.h"
#include "common/error.h"

namespace codelevel::report {

namespace {

[[noreturn]] void fail(const std::string& source, const toml::node* where, const std::string& msg) {
  std::string m = "study " + source + ": " + msg;
  if (where != nullptr && where->source().begin.line > 0) {
    m += " (line " + std::to_string(where->source().begin.line) + ")";
  }
  throw InputError(m);
}

// A TOML scalar as text: strings unquoted, numbers in shortest round-trip form.
std::string scalar_text(const std::string& source, const toml::node& n) {
  if (const auto* s = n.as_string()) return s->get();
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return fmt::format("{}", f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  fail(source, &n, "grid value is not a string, number or boolean");
}

std::vector<std::string> strings(const std::string& source, const toml::table& t,
                                 std::string_view key, bool required) {
  const toml::node* n = t.get(key);
  std::vector<std::string> out;
  if (n == nullptr) {
    if (required) fail(source, &t, "missing key '" + std::string(key) + "'");
    return out;
  }
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(source, n, "'" + std::string(key) + "' is not an array");
  for (const toml::node& e : *a) {
    if (!e.is_string()) fail(source, &e, "'" + std::string(key) + "' holds a non-string");
    out.push_back(*e.value<std::string>());
  }
  if (required && out.empty()) fail(source, n, "'" + std::string(key) + "' is empty");
  return out;
}

}  // namespace

StudyDefinition parse_study_definition(const std::string& toml_text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    throw InputError("study " + source + ": malformed TOML at line " +
                     std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  StudyDefinition d;
  d.source = source;
  const toml::node* name = root.get("name");
  if (name == nullptr || !name->is_string()) fail(source, name, "missing string key 'name'");
  d.name = *name->value<std::string>();
  d.description = root["description"].value_or(std::string());
  d.reduced = root["reduced"].value_or(false);
  d.paper_table = root["paper_table"].value_or(std::string());
  d.score = root["score"].value_or(std::string("final5"));
  d.agents = static_cast<int>(root["agents"].value_or(std::int64_t{0}));
  d.steps = root["steps"].value_or(std::int64_t{0});
  d.envs = strings(source, root, "envs", true);
  d.algos = strings(source, root, "algos", true);
  d.sets = strings(source, root, "set", false);
  if (const toml::table* tol = root["tolerance"].as_table()) {
    const toml::node* rel = tol->get("relative");
    if (rel != nullptr) {
      if (!rel->is_number()) fail(source, rel, "'tolerance.relative' is not a number");
      d.tolerance = *rel->value<double>();
    }
  }
  if (const toml::node* g = root.get("grid")) {
    const toml::array* axes = g->as_array();
    if (axes == nullptr) fail(source, g, "'grid' is not an array of tables");
    for (const toml::node& an : *axes) {
      const toml::table* at = an.as_table();
      if (at == nullptr) fail(source, &an, "'grid' entry is not a table");
      GridAxis axis;
      const toml::node* key = at->get("key");
      if (key == nullptr || !key->is_string()) fail(source, &an, "grid axis without string 'key'");
      axis.key = *key->value<std::string>();
      const toml::node* vals = at->get("values");
      if (vals == nullptr || !vals->is_array() || vals->as_array()->empty()) {
        fail(source, &an, "grid axis '" + axis.key + "' without non-empty 'values'");
      }
      for (const toml::node& v : *vals->as_array()) axis.values.push_back(scalar_text(source, v));
      d.grid.push_back(std::move(axis));
    }
  }
  return d;
}

StudyDefinition load_study_definition(const std::string& name_or_path) {
  const bool is_path =
      name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".toml";
  const std::string path =
      is_path ? name_or_path : data_path("reference/studies/" + name_or_path + ".toml");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (is_path) throw InputError("study file " + path + " not found");
    throw InputError("unknown study '" + name_or_path + "' (no file " + path +
                     "; give a study name from reference/studies/ or a path to a .toml)");
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_study_definition(text.str(), path);
}

}  // namespace codelevel::report
