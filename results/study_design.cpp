#include "results/study_design.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <set>
#include <sstream>

#include "common/error.h"
#include "results/study_toml.h"

namespace codelevel::results {

namespace {

// A level as TOML: numbers and booleans bare, everything else quoted.
std::string toml_value(const std::string& text) {
  if (text == "true" || text == "false") return text;
  try {
    toml::table t = toml::parse("v = " + text);
    if (t["v"].is_number()) return text;
  } catch (const toml::parse_error&) {
  }
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string roman(int resolution) { return stats::resolution_roman(resolution); }

StudyDesignFactor parse_factor(const std::string& source, const toml::node& node,
                               std::set<std::string>& seen, const ConfigValueCheck& check) {
  const toml::table& t = *node.as_table();
  StudyDesignFactor f;
  const toml::node* levels = nullptr;
  const toml::node* key_node = nullptr;
  for (const auto& [k, n] : t) {
    if (k.str() == "key") {
      if (!n.is_string()) study_fail(source, &n, "'design.factor.key' must be a string");
      f.key = *n.value<std::string>();
      key_node = &n;
    } else if (k.str() == "levels") {
      levels = &n;
    } else {
      study_fail(source, &n,
                 "unknown key 'design.factor." + std::string(k.str()) + "' (known: key, levels)");
    }
  }
  if (key_node == nullptr) study_fail(source, &node, "[[design.factor]] without 'key'");
  if (levels == nullptr) study_fail(source, &node, "design factor '" + f.key + "' has no 'levels'");
  const toml::array* a = levels->as_array();
  if (a == nullptr)
    study_fail(source, levels, "design factor '" + f.key + "': 'levels' must be an array");
  if (a->size() != 2) {
    study_fail(source, levels,
               fmt::format("design factor '{}' must have exactly 2 levels [low, high], got {}",
                           f.key, a->size()));
  }
  f.low = study_scalar_text(source, (*a)[0], "design factor level");
  f.high = study_scalar_text(source, (*a)[1], "design factor level");
  if (f.low == f.high) {
    study_fail(source, levels,
               "design factor '" + f.key + "' has two equal levels '" + f.low + "'");
  }
  if (!seen.insert(f.key).second) {
    study_fail(source, key_node, "design factor '" + f.key + "' listed twice");
  }
  if (f.key == "algo" || f.key == "env") {
    study_fail(source, key_node, "design factor key '" + f.key + "' is not allowed");
  }
  for (const std::string& v : {f.low, f.high}) {
    if (!check) break;
    try {
      check(f.key + "=" + v);
    } catch (const InputError& e) {
      study_fail(source, key_node, "design factor '" + f.key + "': " + e.what());
    }
  }
  return f;
}

}  // namespace

StudyDesign parse_study_design(const std::string& toml_text, const std::string& source,
                               const ConfigValueCheck& check) {
  const toml::table root = toml::parse(toml_text, source);
  const toml::node* node = root.get("design");
  if (node == nullptr) study_fail(source, nullptr, "no [design] table");
  const toml::table* t = node->as_table();
  if (t == nullptr) study_fail(source, node, "'design' must be a table ([design])");
  StudyDesign d;
  const toml::node *kind = nullptr, *runs_node = nullptr, *res_node = nullptr, *gens_node = nullptr;
  std::optional<int> runs;
  std::vector<std::string> generators;
  std::set<std::string> seen;
  for (const auto& [k, n] : *t) {
    const std::string key(k.str());
    if (key == "kind") {
      if (!n.is_string()) study_fail(source, &n, "'design.kind' must be a string");
      d.kind = *n.value<std::string>();
      kind = &n;
      if (d.kind != "fractional-factorial") {
        study_fail(source, &n,
                   "unknown design kind '" + d.kind + "' (known: fractional-factorial)");
      }
    } else if (key == "runs") {
      const auto v = n.value<std::int64_t>();
      if (!n.is_integer() || *v < 2 || *v > (1 << stats::kMaxBaseFactors) || (*v & (*v - 1))) {
        study_fail(source, &n,
                   fmt::format("'design.runs' must be a power of two from 2 to {}",
                               1 << stats::kMaxBaseFactors));
      }
      runs = static_cast<int>(*v);
      runs_node = &n;
    } else if (key == "resolution") {
      const auto v = n.value<std::int64_t>();
      if (!n.is_integer() || *v < 3 || *v > stats::kMaxDesignFactors) {
        study_fail(source, &n,
                   fmt::format("'design.resolution' must be an integer from 3 (III) to {}",
                               stats::kMaxDesignFactors));
      }
      d.resolution = static_cast<int>(*v);
      res_node = &n;
    } else if (key == "generators") {
      const toml::array* a = n.as_array();
      if (a == nullptr) study_fail(source, &n, "'design.generators' must be an array of strings");
      for (const toml::node& g : *a) {
        if (!g.is_string())
          study_fail(source, &g, "'design.generators' must be an array of strings");
        generators.push_back(*g.value<std::string>());
      }
      gens_node = &n;
    } else if (key == "factor") {
      const toml::array* a = n.as_array();
      if (a == nullptr || !a->is_array_of_tables()) {
        study_fail(source, &n, "'design.factor' must be an array of tables ([[design.factor]])");
      }
      for (const toml::node& f : *a) d.factors.push_back(parse_factor(source, f, seen, check));
    } else {
      study_fail(
          source, &n,
          "unknown key 'design." + key + "' (known: kind, runs, resolution, generators, factor)");
    }
  }
  if (kind == nullptr)
    study_fail(source, node, "[design] without 'kind' (\"fractional-factorial\")");
  const int n = static_cast<int>(d.factors.size());
  if (n < 2 || n > stats::kMaxDesignFactors) {
    study_fail(source, node,
               fmt::format("a design needs 2 to {} [[design.factor]] tables, got {}",
                           stats::kMaxDesignFactors, n));
  }
  if (gens_node != nullptr) {
    try {
      d.design = stats::design_from_generators(n, generators);
    } catch (const InputError& e) {
      study_fail(source, gens_node, e.what());
    }
    if (runs && *runs != d.design.runs()) {
      study_fail(source, runs_node,
                 fmt::format("'runs' is {}, but {} generators for {} factors give {} runs", *runs,
                             generators.size(), n, d.design.runs()));
    }
  } else if (runs || d.resolution) {
    const int want = d.resolution.value_or(3);
    const int r = runs ? *runs : stats::fewest_runs(n, want);
    const int best = stats::best_resolution(n, r);
    if (runs && best == 0) {
      study_fail(source, runs_node,
                 fmt::format("the built-in table has no design of {} factors in {} runs (give "
                             "'generators')",
                             n, *runs));
    }
    if (r == 0 || best < want) {
      const int need = stats::fewest_runs(n, want);
      study_fail(
          source, res_node != nullptr ? res_node : runs_node,
          fmt::format(
              "resolution {} is out of reach{}: {}", roman(want),
              runs ? fmt::format(" in {} runs", *runs) : std::string(),
              runs ? fmt::format(
                         "{} factors in {} runs reach at most resolution {}{}", n, *runs,
                         roman(best),
                         need > 0 ? fmt::format("; resolution {} needs {} runs", roman(want), need)
                                  : std::string())
                   : fmt::format("no design of {} factors in the built-in table has it", n)));
    }
    d.design = stats::standard_design(n, r);
    d.from_table = true;
  } else {
    study_fail(source, node, "[design] needs 'resolution', 'runs' or 'generators'");
  }
  const int got = d.design.resolution();
  if (d.resolution && got < *d.resolution) {
    study_fail(source, res_node,
               fmt::format("the generators give resolution {}, below the declared {}", roman(got),
                           roman(*d.resolution)));
  }
  if (got < 3) {
    study_fail(
        source, gens_node != nullptr ? gens_node : node,
        fmt::format("the design has resolution {}: some main effects are aliased with each other",
                    roman(got)));
  }
  return d;
}

std::string study_design_toml(const StudyDesign& d) {
  std::ostringstream out;
  out << "[design]\nkind = \"" << d.kind << "\"\nruns = " << d.design.runs() << "\n";
  if (d.resolution) out << "resolution = " << *d.resolution << "\n";
  out << "generators = [";
  for (int j = d.design.base; j < d.design.factors; ++j) {
    out << (j > d.design.base ? ", " : "") << "\"" << d.design.generator_text(j) << "\"";
  }
  out << "]\n";
  for (const StudyDesignFactor& f : d.factors) {
    out << "\n[[design.factor]]\nkey = \"" << f.key << "\"\nlevels = [" << toml_value(f.low) << ", "
        << toml_value(f.high) << "]\n";
  }
  return out.str();
}

void check_design_sets(const StudyDesign& design, const std::vector<std::string>& sets,
                       const std::string& source) {
  for (const std::string& kv : sets) {
    const std::string key = kv.substr(0, kv.find('='));
    for (const StudyDesignFactor& f : design.factors) {
      if (f.key == key) {
        throw InputError("study " + source + ": '" + kv + "' sets design factor '" + key +
                         "', whose levels come from the design");
      }
    }
  }
}

std::vector<std::vector<std::pair<std::string, std::string>>> design_points(const StudyDesign& d) {
  std::vector<std::vector<std::pair<std::string, std::string>>> points;
  for (int r = 0; r < d.design.runs(); ++r) {
    std::vector<std::pair<std::string, std::string>> p;
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      const bool high = d.design.level(r, static_cast<int>(f)) > 0;
      p.emplace_back(d.factors[f].key, high ? d.factors[f].high : d.factors[f].low);
    }
    points.push_back(std::move(p));
  }
  return points;
}

std::string design_plan_text(const StudyDesign& d) {
  const stats::FractionalFactorial& x = d.design;
  const int n = x.factors;
  std::ostringstream o;
  o << fmt::format("design: 2^({}-{}) fractional factorial, {} runs, resolution {}{}\n", n,
                   x.added(), x.runs(), roman(x.resolution()),
                   d.from_table ? " (minimum aberration, built-in table)" : "");
  std::string gens;
  for (int j = x.base; j < n; ++j) gens += (gens.empty() ? "" : ", ") + x.generator_text(j);
  o << "generators: " << (gens.empty() ? "none (full factorial)" : gens) << "\n";
  const std::vector<stats::EffectWord> rel = x.defining_relation();
  if (!rel.empty()) {
    std::string words = "I";
    for (stats::EffectWord w : rel) words += " = " + stats::word_letters(w);
    o << "defining relation: " << words << "\n";
    const std::vector<int> wlp = x.word_length_pattern();
    std::string pattern;
    for (int l = 3; l <= n; ++l) pattern += fmt::format("{}A{}={}", l > 3 ? " " : "", l, wlp[l]);
    o << "word-length pattern: " << pattern << "\n";
  }
  o << "factors (low = -, high = +):\n";
  for (int f = 0; f < n; ++f) {
    o << fmt::format("  {} {}: {} | {}\n", stats::factor_letter(f), d.factors[f].key,
                     d.factors[f].low, d.factors[f].high);
  }
  o << "aliases up to two-factor interactions (longer terms omitted):\n";
  for (const stats::AliasSet& s : stats::alias_structure(x)) {
    o << "  " << stats::alias_text(s);
    if (s.higher_order > 0) {
      o << fmt::format("  (+{} longer)", s.higher_order);
    }
    o << "\n";
  }
  o << "design matrix (standard order):\n  run ";
  for (int f = 0; f < n; ++f) o << ' ' << stats::factor_letter(f);
  o << "\n";
  for (int r = 0; r < x.runs(); ++r) {
    o << fmt::format("  {:>3} ", r + 1);
    for (int f = 0; f < n; ++f) o << ' ' << (x.level(r, f) > 0 ? '+' : '-');
    o << "\n";
  }
  return o.str();
}

}  // namespace codelevel::results
