#include "report/contrast_test_declaration.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "common/error.h"

namespace codelevel::report {
namespace {

constexpr ContrastStatistic kStatistics[] = {ContrastStatistic::mean, ContrastStatistic::sd};

[[noreturn]] void fail(const Study& s, const std::string& what) {
  throw InputError("study " + s.source + ": [report.contrast_test] " + what);
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

int integer(const Study& s, const toml::node& v, const std::string& key, int lowest) {
  const std::optional<std::int64_t> x = v.value_exact<std::int64_t>();
  if (!x || *x < lowest || *x > 1000000) {
    fail(s, fmt::format("'{}' must be an integer >= {}", key, lowest));
  }
  return static_cast<int>(*x);
}

// A table of task names to integers >= `lowest`, each a task of the study.
std::map<std::string, int> per_task(const Study& s, const toml::node& v, const std::string& key,
                                    int lowest) {
  const toml::table* t = v.as_table();
  if (t == nullptr) fail(s, "'" + key + "' must be a table of task = integer");
  std::map<std::string, int> out;
  for (const auto& [k, x] : *t) {
    const std::string env(k.str());
    if (!has(s.envs, env)) fail(s, "'" + key + "': '" + env + "' is not a task of the study");
    out[env] = integer(s, x, key + "." + env, lowest);
  }
  return out;
}

// A table of algorithms to tables of task = integer >= `lowest`, as "<algo>/<env>" -> integer.
std::map<std::string, int> per_cell(const Study& s, const toml::node& v, const std::string& key,
                                    int lowest) {
  const toml::table* t = v.as_table();
  if (t == nullptr) fail(s, "'" + key + "' must be a table of algo = { task = integer }");
  std::map<std::string, int> out;
  for (const auto& [k, x] : *t) {
    const std::string algo(k.str());
    if (!has(s.algos, algo))
      fail(s, "'" + key + "': '" + algo + "' is not an algorithm of the study");
    for (const auto& [env, n] : per_task(s, x, key + "." + algo, lowest)) {
      out[algo + "/" + env] = n;
    }
  }
  return out;
}

// `value` (a TOML offset date-time to the second) as UTC "YYYY-MM-DDTHH:MM:SSZ"; only offset 0.
std::string utc_time(const Study& s, const toml::node& value) {
  const toml::value<toml::date_time>* v = value.as_date_time();
  if (v == nullptr || !v->get().offset || v->get().offset->minutes != 0 ||
      v->get().time.nanosecond != 0) {
    fail(s, "'registered_at' must be a UTC date-time to the second, such as 2026-12-25T03:46:23Z");
  }
  const toml::date_time& t = v->get();
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", t.date.year, t.date.month, t.date.day,
                     t.time.hour, t.time.minute, t.time.second);
}

// One algorithm id of a family's pair, an algorithm of the study.
std::string pair_algo(const Study& s, const toml::node& v, const std::string& where) {
  const std::optional<std::string> algo = v.value<std::string>();
  if (!algo) fail(s, where + "'pairs' must be an array of [a, b] algorithm pairs");
  if (!has(s.algos, *algo)) {
    fail(s, where + "'pairs': '" + *algo + "' is not an algorithm of the study");
  }
  return *algo;
}

// Family `index` (from 0) of [[report.contrast_test.family]], `node` one of its tables.
ContrastFamilyDeclaration family_declaration(const Study& s, const toml::node& node,
                                             std::size_t index) {
  const std::string where = fmt::format("family {}: ", index + 1);
  const toml::table* t = node.as_table();
  if (t == nullptr)
    fail(s, "'family' must be an array of tables ([[report.contrast_test.family]])");
  ContrastFamilyDeclaration f;
  std::set<std::string> seen;
  for (const auto& [k, v] : *t) {
    const std::string name(k.str());
    seen.insert(name);
    if (name == "label") {
      if (!v.is_string() || v.value<std::string>()->empty()) {
        fail(s, where + "'label' must be a non-empty string");
      }
      f.label = *v.value<std::string>();
    } else if (name == "env") {
      const std::optional<std::string> env = v.value<std::string>();
      if (!env) fail(s, where + "'env' must be a string");
      if (!has(s.envs, *env)) fail(s, where + "'env': '" + *env + "' is not a task of the study");
      f.env = *env;
    } else if (name == "pairs") {
      const toml::array* a = v.as_array();
      if (a == nullptr || a->empty()) {
        fail(s, where + "'pairs' must be a non-empty array of [a, b] algorithm pairs");
      }
      for (const toml::node& x : *a) {
        const toml::array* pair = x.as_array();
        if (pair == nullptr || pair->size() != 2) {
          fail(s, where + "'pairs' must be an array of [a, b] algorithm pairs");
        }
        const std::string first = pair_algo(s, *pair->get(0), where);
        const std::string second = pair_algo(s, *pair->get(1), where);
        if (first == second)
          fail(s, where + "'pairs': [" + first + ", " + first + "] is no contrast");
        for (const auto& [pa, pb] : f.pairs) {
          if ((pa == first && pb == second) || (pa == second && pb == first)) {
            fail(s, where + "'pairs': " + first + " and " + second + " named twice");
          }
        }
        f.pairs.emplace_back(first, second);
      }
    } else if (name == "alpha") {
      const std::optional<double> a = v.value<double>();
      if (!a || !(*a > 0.0 && *a <= 0.5)) fail(s, where + "'alpha' must be a number in (0, 0.5]");
      f.alpha = *a;
    } else {
      fail(s, where + "unknown key '" + name + "' (known: label, env, pairs, alpha)");
    }
  }
  for (const char* required : {"label", "env", "pairs", "alpha"}) {
    if (!seen.count(required)) fail(s, where + "missing key '" + required + "'");
  }
  return f;
}

}  // namespace

const char* contrast_statistic_name(ContrastStatistic statistic) {
  return statistic == ContrastStatistic::mean ? "mean" : "sd";
}

int ContrastTestDeclaration::other_first(const std::string& algo, const std::string& env) const {
  const auto it = other_from_cell.find(algo + "/" + env);
  return it == other_from_cell.end() ? other_from : it->second;
}

int ContrastTestDeclaration::baseline_size(const std::string& algo, const std::string& env) const {
  const auto cell = baseline_agents_cell.find(algo + "/" + env);
  if (cell != baseline_agents_cell.end()) return cell->second;
  const auto task = baseline_agents.find(env);
  return task == baseline_agents.end() ? 0 : task->second;
}

bool ContrastTestDeclaration::tests_statistic(ContrastStatistic statistic) const {
  return std::find(statistics.begin(), statistics.end(), statistic) != statistics.end();
}

ContrastTestDeclaration contrast_test_declaration(const Study& s, const toml::node& node,
                                                  const std::string& key) {
  const toml::table* t = node.as_table();
  if (t == nullptr) fail(s, "must be a table");
  ContrastTestDeclaration d;
  std::set<std::string> seen;
  for (const auto& [k, v] : *t) {
    const std::string name(k.str());
    seen.insert(name);
    if (name == "registered") {
      if (!v.is_string() || v.value<std::string>()->empty()) {
        fail(s, "'registered' must be a non-empty string");
      }
      d.registered = *v.value<std::string>();
    } else if (name == "registered_at") {
      d.registered_at = utc_time(s, v);
    } else if (name == "alpha") {
      const std::optional<double> a = v.value<double>();
      if (!a || !(*a > 0.0 && *a <= 0.5)) fail(s, "'alpha' must be a number in (0, 0.5]");
      d.alpha = *a;
    } else if (name == "statistics") {
      const toml::array* a = v.as_array();
      if (a == nullptr || a->empty()) fail(s, "'statistics' must be a non-empty array of strings");
      for (const toml::node& x : *a) {
        const std::optional<std::string> text = x.value<std::string>();
        const ContrastStatistic* st = std::find_if(
            std::begin(kStatistics), std::end(kStatistics),
            [&](ContrastStatistic c) { return text && *text == contrast_statistic_name(c); });
        if (st == std::end(kStatistics)) fail(s, "'statistics': known are \"mean\" and \"sd\"");
        if (d.tests_statistic(*st)) fail(s, "'statistics': '" + *text + "' named twice");
        d.statistics.push_back(*st);
      }
    } else if (name == "permutations") {
      d.permutations = integer(s, v, name, 1);
    } else if (name == "tests") {
      d.tests = integer(s, v, name, 1);
    } else if (name == "other_from") {
      d.other_from = integer(s, v, name, 0);
    } else if (name == "other_agents") {
      d.other_agents = integer(s, v, name, 2);
    } else if (name == "other_from_cell") {
      d.other_from_cell = per_cell(s, v, name, 0);
    } else if (name == "baseline_agents") {
      d.baseline_agents = per_task(s, v, name, 2);
    } else if (name == "baseline_agents_cell") {
      d.baseline_agents_cell = per_cell(s, v, name, 2);
    } else if (name == "other_label") {
      if (!v.is_string()) fail(s, "'other_label' must be a string");
      d.other_label = *v.value<std::string>();
    } else if (name == "family") {
      const toml::array* a = v.as_array();
      if (a == nullptr || !a->is_array_of_tables()) {
        fail(s, "'family' must be an array of tables ([[report.contrast_test.family]])");
      }
      for (const toml::node& f : *a) {
        d.families.push_back(family_declaration(s, f, d.families.size()));
        for (std::size_t i = 0; i + 1 < d.families.size(); ++i) {
          if (d.families[i].label == d.families.back().label) {
            fail(s, fmt::format("family {}: 'label' '{}' is family {}'s", d.families.size(),
                                d.families.back().label, i + 1));
          }
        }
      }
    } else {
      fail(s, "unknown key '" + name +
                  "' (known: registered, registered_at, alpha, statistics, permutations, tests, "
                  "other_from, other_agents, other_from_cell, baseline_agents, "
                  "baseline_agents_cell, other_label, family)");
    }
  }
  for (const char* required : {"registered", "registered_at", "alpha", "statistics", "tests",
                               "other_from", "other_agents", "baseline_agents"}) {
    if (!seen.count(required)) fail(s, std::string("missing key '") + required + "'");
  }
  for (const std::string& algo : s.algos) {
    for (const std::string& env : s.envs) {
      if (d.baseline_size(algo, env) == 0) {
        fail(s, "'baseline_agents' has no size for task '" + env + "' (cell " + algo + "/" + env +
                    ")");
      }
    }
  }
  std::size_t contrasts = s.algos.size() * s.envs.size();
  for (const StudyGridAxis& g : s.grid) {
    if (g.key != key) contrasts *= g.values.size();
  }
  if (!d.families.empty() && contrasts != s.algos.size() * s.envs.size()) {
    fail(s, "family 1: a family needs a study whose only grid key is '" + key + "'");
  }
  const std::size_t family = contrasts * d.statistics.size();
  if (static_cast<std::size_t>(d.tests) != family) {
    fail(s, fmt::format("'tests' is {}, but the study has {} contrasts x {} statistics = {}",
                        d.tests, contrasts, d.statistics.size(), family));
  }
  return d;
}

}  // namespace codelevel::report
