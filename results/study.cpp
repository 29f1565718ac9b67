#include "results/study.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/data_path.h"
#include "common/error.h"
#include "common/input_file.h"
#include "results/study_toml.h"

namespace codelevel::results {
namespace {

constexpr int kMaxAgents = 1000000;
constexpr std::int64_t kMaxRuns = 100000;
constexpr const char* kIterationsDerived =
    "'iterations' cannot be set: it is steps / steps_per_iteration (set 'steps' or --steps)";

std::vector<std::string> string_array(const std::string& source, const toml::node& n,
                                      const std::string& key) {
  const toml::array* a = n.as_array();
  if (a == nullptr) study_fail(source, &n, "'" + key + "' must be an array of strings");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) study_fail(source, &e, "'" + key + "' must be an array of strings");
    out.push_back(*e.value<std::string>());
  }
  return out;
}

// A TOML basic string: quotes, backslashes and control characters escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\u{:04X}", u);
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string string_list(const std::vector<std::string>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + quoted(v[i]);
  return out + "]";
}

// Fails unless every key of a table under `n` is a bare TOML key (letters, digits, '-', '_'): the
// formatter that writes the [report] section into the canonical form does not quote keys.
void require_bare_keys(const std::string& source, const toml::node& n, const std::string& path) {
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& e : *a) require_bare_keys(source, e, path);
  }
  const toml::table* t = n.as_table();
  if (t == nullptr) return;
  for (const auto& [k, value] : *t) {
    const std::string key(k.str());
    const bool bare = !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
    });
    if (!bare) {
      study_fail(
          source, &value,
          "key '" + key + "' in '" + path + "' may only contain letters, digits, '-' and '_'");
    }
    require_bare_keys(source, value, path + "." + key);
  }
}

// A grid value as TOML: numbers and booleans bare, everything else quoted.
std::string toml_value(const std::string& text) {
  if (text == "true" || text == "false") return text;
  try {
    toml::table t = toml::parse("v = " + text);
    if (t["v"].is_number()) return text;
  } catch (const toml::parse_error&) {
  }
  return quoted(text);
}

void validate(const Study& s, const std::string& source) {
  auto bad = [&](const std::string& msg) { throw InputError("study " + source + ": " + msg); };
  if (s.name.empty()) bad("'name' is empty");
  if (s.name.front() == '.') {  // export writes studies/<name>.toml: no hidden file, no ".."
    bad("study name '" + s.name + "' may not start with '.'");
  }
  for (char c : s.name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') {
      bad("'name' may only contain letters, digits, '-', '_' and '.', got '" + s.name + "'");
    }
  }
  if (s.agents < 1 || s.agents > kMaxAgents) {
    bad("'agents' must be in [1, " + std::to_string(kMaxAgents) + "], got " +
        std::to_string(s.agents));
  }
  if (s.steps < 1) bad("'steps' must be >= 1, got " + std::to_string(s.steps));
  if (s.envs.empty()) bad("'envs' is empty");
  if (s.algos.empty()) bad("'algos' is empty");
  if (s.score != "final5" && s.score != "max" && s.score != "last100") {
    bad("'score' must be final5, max or last100, got '" + s.score + "'");
  }
  std::set<std::string> seen;
  for (const auto& e : s.envs) {
    if (!seen.insert("env:" + e).second) bad("env '" + e + "' listed twice");
  }
  for (const auto& a : s.algos) {
    if (!seen.insert("algo:" + a).second) bad("algorithm '" + a + "' listed twice");
  }
  for (const auto& g : s.grid) {
    if (g.key == "algo" || g.key == "env") bad("grid key '" + g.key + "' is not allowed");
    if (g.key == "iterations") bad(kIterationsDerived);
    if (g.values.empty()) bad("grid axis '" + g.key + "' has no values");
    if (!seen.insert("grid:" + g.key).second) bad("grid key '" + g.key + "' listed twice");
    std::set<std::string> values;
    for (const auto& v : g.values) {
      if (!values.insert(v).second) {
        bad("grid axis '" + g.key + "' lists the value " + v +
            " twice (values compare as printed: 1e-4 = 0.0001, 32 = 32.0)");
      }
    }
  }
  for (const auto& kv : s.sets) {
    if (kv.substr(0, kv.find('=')) == "iterations") bad(kIterationsDerived);
  }
  // Runs = algos x envs x grid points x agents; bounded so a typo cannot plan billions.
  std::int64_t runs = static_cast<std::int64_t>(s.algos.size() * s.envs.size()) * s.agents;
  for (const auto& g : s.grid) {
    runs *= static_cast<std::int64_t>(g.values.size());
    if (runs > kMaxRuns) break;
  }
  if (runs > kMaxRuns) {
    bad("the study has more than " + std::to_string(kMaxRuns) +
        " runs (algos x envs x grid points x agents)");
  }
  if (s.design) check_design_sets(*s.design, s.sets, source);
}

}  // namespace

Study parse_study(const std::string& toml_text, const std::string& source,
                  const ConfigValueCheck& check) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source);
  } catch (const toml::parse_error& e) {
    throw InputError("study " + source + ":" + std::to_string(e.source().begin.line) +
                     ": malformed TOML: " + std::string(e.description()));
  }
  Study s;
  s.source = source;
  bool have_name = false, have_agents = false, have_steps = false, have_envs = false,
       have_algos = false;
  const toml::node* design_node = nullptr;
  for (const auto& [k, entry] : root) {
    const std::string key(k.str());
    // A named reference, not the structured binding: lambdas capture it under clang 14 too.
    const toml::node& node = entry;
    auto need_string = [&]() -> std::string {
      if (!node.is_string()) study_fail(source, &node, "'" + key + "' must be a string");
      return *node.value<std::string>();
    };
    auto need_int = [&]() -> std::int64_t {
      if (!node.is_integer()) study_fail(source, &node, "'" + key + "' must be an integer");
      return *node.value<std::int64_t>();
    };
    if (key == "name") {
      s.name = need_string();
      have_name = true;
    } else if (key == "description") {
      s.description = need_string();
    } else if (key == "reduced") {
      if (!node.is_boolean()) study_fail(source, &node, "'reduced' must be true or false");
      s.reduced = *node.value<bool>();
    } else if (key == "paper_table") {
      s.paper_table = need_string();
    } else if (key == "score") {
      s.score = need_string();
    } else if (key == "agents") {
      const auto v = need_int();
      if (v < 1 || v > kMaxAgents) {
        study_fail(source, &node, "'agents' must be in [1, " + std::to_string(kMaxAgents) + "]");
      }
      s.agents = static_cast<int>(v);
      have_agents = true;
    } else if (key == "steps") {
      s.steps = need_int();
      if (s.steps < 1) study_fail(source, &node, "'steps' must be >= 1");
      have_steps = true;
    } else if (key == "envs") {
      s.envs = string_array(source, node, key);
      have_envs = true;
    } else if (key == "algos") {
      s.algos = string_array(source, node, key);
      have_algos = true;
    } else if (key == "set") {
      s.sets = string_array(source, node, key);
    } else if (key == "tolerance") {
      const toml::table* t = node.as_table();
      if (t == nullptr) study_fail(source, &node, "'tolerance' must be a table");
      for (const auto& [tk, tn] : *t) {
        if (tk.str() != "relative") {
          study_fail(source, &tn, "unknown key 'tolerance." + std::string(tk.str()) + "'");
        }
        if (!tn.is_number()) study_fail(source, &tn, "'tolerance.relative' must be a number");
        s.tolerance = tn.value<double>();
      }
    } else if (key == "grid") {
      const toml::array* a = node.as_array();
      if (a == nullptr || !a->is_array_of_tables()) {
        study_fail(source, &node, "'grid' must be an array of tables ([[grid]])");
      }
      for (const toml::node& g : *a) {
        const toml::table& t = *g.as_table();
        StudyGridAxis axis;
        bool have_key = false, have_values = false;
        for (const auto& [gk, gn] : t) {
          if (gk.str() == "key") {
            if (!gn.is_string()) study_fail(source, &gn, "'grid.key' must be a string");
            axis.key = *gn.value<std::string>();
            have_key = true;
          } else if (gk.str() == "values") {
            const toml::array* va = gn.as_array();
            if (va == nullptr) study_fail(source, &gn, "'grid.values' must be an array");
            for (const toml::node& v : *va)
              axis.values.push_back(study_scalar_text(source, v, "grid value"));
            have_values = true;
          } else {
            study_fail(source, &gn, "unknown key 'grid." + std::string(gk.str()) + "'");
          }
        }
        if (!have_key) study_fail(source, &g, "[[grid]] without 'key'");
        if (!have_values) study_fail(source, &g, "[[grid]] without 'values'");
        s.grid.push_back(std::move(axis));
      }
    } else if (key == "design") {
      s.design = parse_study_design(toml_text, source, check);
      design_node = &node;
    } else if (key == "report") {
      if (!node.is_table()) study_fail(source, &node, "'report' must be a table");
      require_bare_keys(source, node, "report");
      std::ostringstream text;
      text << toml::toml_formatter(toml::table{{"report", *node.as_table()}},
                                   toml::format_flags::allow_unicode_strings);
      s.report_toml = text.str();
    } else {
      study_fail(
          source, &node,
          "unknown key '" + key +
              "' (known: name, description, reduced, paper_table, score, agents, steps, envs, "
              "algos, set, tolerance, grid, design, report)");
    }
  }
  if (!have_name) study_fail(source, nullptr, "missing key 'name'");
  if (!have_agents) study_fail(source, nullptr, "missing key 'agents'");
  if (!have_steps) study_fail(source, nullptr, "missing key 'steps'");
  if (!have_envs) study_fail(source, nullptr, "missing key 'envs'");
  if (!have_algos) study_fail(source, nullptr, "missing key 'algos'");
  if (design_node != nullptr && !s.grid.empty()) {
    study_fail(source, design_node, "a study has either [[grid]] axes or a [design], not both");
  }
  validate(s, source);
  return s;
}

Study load_study(const std::string& name_or_path, const ConfigValueCheck& check) {
  const bool is_path =
      name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".toml") == 0;
  std::string path = name_or_path;
  if (!is_path) {
    if (name_or_path.empty() || name_or_path.find('/') != std::string::npos) {
      throw InputError("unknown study '" + name_or_path + "'");
    }
    path = data_path("reference/studies/" + name_or_path + ".toml");
    if (!std::filesystem::exists(path)) {
      std::string known;
      std::error_code ec;
      std::set<std::string> names;
      for (const auto& e :
           std::filesystem::directory_iterator(data_path("reference/studies"), ec)) {
        if (e.path().extension() == ".toml") names.insert(e.path().stem().string());
      }
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      throw InputError("unknown study '" + name_or_path + "' (known: " + known + ")");
    }
  }
  Study s = parse_study(read_input_file(path, "study file"), path, check);
  const std::string stem = std::filesystem::path(path).stem().string();
  if (s.name != stem) {
    throw InputError("study " + path + ": 'name' is '" + s.name + "', but the file name says '" +
                     stem + "' (they must match)");
  }
  return s;
}

void apply_overrides(Study& study, const StudyOverrides& o) {
  if (o.agents) {
    if (*o.agents < 1 || *o.agents > kMaxAgents) {
      throw InputError("--agents must be in [1, " + std::to_string(kMaxAgents) + "], got " +
                       std::to_string(*o.agents));
    }
    study.agents = *o.agents;
  }
  if (o.steps) {
    if (*o.steps < 1) throw InputError("--steps must be >= 1, got " + std::to_string(*o.steps));
    study.steps = *o.steps;
  }
  if (o.envs) study.envs = *o.envs;
  if (o.algos) study.algos = *o.algos;
  for (const auto& kv : o.sets) study.sets.push_back(kv);
  validate(study, study.source);
}

std::string study_to_toml(const Study& s) {
  std::ostringstream out;
  out << "name = " << quoted(s.name) << "\n";
  out << "description = " << quoted(s.description) << "\n";
  out << "reduced = " << (s.reduced ? "true" : "false") << "\n";
  if (!s.paper_table.empty()) out << "paper_table = " << quoted(s.paper_table) << "\n";
  out << "score = " << quoted(s.score) << "\n";
  out << "agents = " << s.agents << "\n";
  out << "steps = " << s.steps << "\n";
  out << "envs = " << string_list(s.envs) << "\n";
  out << "algos = " << string_list(s.algos) << "\n";
  if (!s.sets.empty()) out << "set = " << string_list(s.sets) << "\n";
  if (s.tolerance) out << "\n[tolerance]\nrelative = " << fmt::format("{}", *s.tolerance) << "\n";
  for (const auto& g : s.grid) {
    out << "\n[[grid]]\nkey = " << quoted(g.key) << "\nvalues = [";
    for (std::size_t i = 0; i < g.values.size(); ++i) {
      out << (i ? ", " : "") << toml_value(g.values[i]);
    }
    out << "]\n";
  }
  if (s.design) out << "\n" << study_design_toml(*s.design);
  if (s.report_toml) out << "\n" << *s.report_toml << "\n";
  return out.str();
}

std::vector<std::string> split_list(const std::string& text, const std::string& option) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) throw InputError(option + ": empty item in '" + text + "'");
    out.push_back(item);
  }
  if (out.empty()) throw InputError(option + ": empty list");
  if (text.back() == ',') throw InputError(option + ": empty item in '" + text + "'");
  return out;
}

bool same_study_runs(const std::string& definition_a, const std::string& definition_b) {
  if (definition_a == definition_b) return true;
  try {
    Study a = parse_study(definition_a, "stored definition");
    Study b = parse_study(definition_b, "stored definition");
    a.report_toml.reset();
    b.report_toml.reset();
    return study_to_toml(a) == study_to_toml(b);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace codelevel::results
