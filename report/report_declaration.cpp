#include "report/report_declaration.h"

#include <algorithm>
#include <cmath>

#include <toml++/toml.h>

#include "common/algorithm_id.h"
#include "common/error.h"
#include "report/report_section.h"

namespace codelevel::report {

namespace {

constexpr FigureKind kFigureKinds[] = {FigureKind::learning_curves, FigureKind::performance_profile,
                                       FigureKind::trust_region,    FigureKind::ablation,
                                       FigureKind::attribution,     FigureKind::paper_table};

[[noreturn]] void fail(const Study& s, const std::string& what) {
  throw InputError("study " + s.source + ": [report] " + what);
}

template <class Range, class Name>
std::string known_list(const Range& items, Name name) {
  std::string out;
  for (const auto& x : items) out += (out.empty() ? "" : ", ") + std::string(name(x));
  return out;
}

std::vector<std::string> strings(const Study& s, const toml::node& node, const std::string& key) {
  const toml::array* a = node.as_array();
  if (a == nullptr) fail(s, "'" + key + "' must be an array of strings");
  std::vector<std::string> out;
  for (const toml::node& v : *a) {
    if (!v.is_string()) fail(s, "'" + key + "' must be an array of strings");
    out.push_back(*v.value<std::string>());
  }
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

const StudyGridAxis* grid_axis(const Study& s, const std::string& key) {
  for (const StudyGridAxis& g : s.grid) {
    if (g.key == key) return &g;
  }
  return nullptr;
}

FigureDeclaration parse_figure(const Study& s, const toml::table& t) {
  FigureDeclaration f;
  const std::optional<std::string> kind = t["kind"].value<std::string>();
  if (!kind) fail(s, "[[report.figure]] without a string 'kind'");
  const FigureKind* k = std::find_if(std::begin(kFigureKinds), std::end(kFigureKinds),
                                     [&](FigureKind x) { return *kind == figure_kind_name(x); });
  if (k == std::end(kFigureKinds)) {
    fail(s, "unknown figure kind '" + *kind +
                "' (known: " + known_list(kFigureKinds, figure_kind_name) + ")");
  }
  f.kind = *k;
  for (const auto& [key, node] : t) {
    const std::string name(key.str());
    if (name == "kind") continue;
    if (f.kind == FigureKind::ablation && name == "lr_axis") {
      if (!node.is_string()) fail(s, "figure 'ablation': 'lr_axis' must be a string");
      f.lr_axis = *node.value<std::string>();
    } else if (f.kind == FigureKind::ablation && name == "toggles") {
      f.toggles = strings(s, node, "toggles");
    } else {
      fail(s, "figure '" + *kind + "': unknown key '" + name + "'");
    }
  }
  if (f.kind == FigureKind::ablation) {
    if (f.lr_axis.empty()) fail(s, "figure 'ablation' without 'lr_axis'");
    if (grid_axis(s, f.lr_axis) == nullptr) {
      fail(s, "figure 'ablation': lr_axis '" + f.lr_axis + "' is not a grid key");
    }
    if (f.toggles.empty()) fail(s, "figure 'ablation' without 'toggles'");
    for (const std::string& toggle : f.toggles) {
      const StudyGridAxis* g = grid_axis(s, toggle);
      if (g == nullptr) fail(s, "figure 'ablation': toggle '" + toggle + "' is not a grid key");
      if (toggle == f.lr_axis) fail(s, "figure 'ablation': toggle '" + toggle + "' is the lr_axis");
      if (g->values.size() != 2) {
        fail(s, "figure 'ablation': toggle '" + toggle + "' has " +
                    std::to_string(g->values.size()) + " values, not 2");
      }
    }
  }
  if (f.kind == FigureKind::attribution && !s.design) {
    fail(s, "figure 'attribution' needs a [design]");
  }
  if (f.kind == FigureKind::paper_table && s.paper_table.empty()) {
    fail(s, "figure 'paper_table' needs a paper_table");
  }
  return f;
}

// The sources named by `published`, from the suite's file, each reporting a cell of the study.
std::vector<stats::PublishedSource> published_sources(const Study& s, const toml::node& node) {
  const std::vector<std::string> ids = strings(s, node, "published");
  if (ids.empty()) fail(s, "'published' is empty");
  if (!s.grid.empty() || s.design) {
    fail(s,
         "'published' compares cells of a preset on a task; this study's cells have grid "
         "values");
  }
  const std::vector<stats::PublishedSource> known = stats::load_published_sources();
  std::vector<stats::PublishedSource> out;
  for (const std::string& id : ids) {
    const auto it = std::find_if(known.begin(), known.end(),
                                 [&](const stats::PublishedSource& x) { return x.id == id; });
    if (it == known.end()) {
      fail(s, "published: unknown source '" + id + "' (known: " +
                  known_list(known, [](const stats::PublishedSource& x) { return x.id; }) + ")");
    }
    if (std::any_of(out.begin(), out.end(),
                    [&](const stats::PublishedSource& x) { return x.id == id; })) {
      fail(s, "published: source '" + id + "' named twice");
    }
    bool reports_a_cell = false;
    for (const auto& [algo, envs] : it->results) {
      for (const auto& entry : envs) {
        reports_a_cell |= has(s.algos, algo) && has(s.envs, entry.first);
      }
    }
    if (!reports_a_cell) fail(s, "published: source '" + id + "' reports no cell of the study");
    out.push_back(*it);
  }
  return out;
}

std::map<std::string, double> standing_bounds(const Study& s, const toml::node& node) {
  const toml::table* t = node.as_table();
  if (t == nullptr || t->empty()) {
    fail(s, "'standing' must be a table of env id = max reward per env step");
  }
  std::map<std::string, double> out;
  for (const auto& [key, value] : *t) {
    const std::string env(key.str());
    if (!has(s.envs, env)) fail(s, "standing: env '" + env + "' is not a task of the study");
    const std::optional<double> bound = value.value<double>();
    if (!bound || !std::isfinite(*bound) || *bound <= 0.0) {
      fail(s, "standing: '" + env + "' must be a positive number (max reward per env step)");
    }
    out[env] = *bound;
  }
  return out;
}

// [report] contrast = { key = K, baseline = V }: K a two-valued grid axis of the study, V one of
// its values (a string or a boolean).
std::pair<std::string, std::string> contrast_declaration(const Study& s, const toml::node& node) {
  const toml::table* t = node.as_table();
  if (t == nullptr) fail(s, "'contrast' must be a table { key = \"...\", baseline = \"...\" }");
  std::optional<std::string> key, baseline;
  for (const auto& [k, v] : *t) {
    const std::string name(k.str());
    if (name == "key" && v.is_string()) {
      key = *v.value<std::string>();
    } else if (name == "baseline" && (v.is_string() || v.is_boolean())) {
      baseline = v.is_string() ? *v.value<std::string>()
                               : std::string(*v.value<bool>() ? "true" : "false");
    } else {
      fail(s, "contrast: unknown or malformed entry '" + name + "' (known: key, baseline)");
    }
  }
  if (!key || !baseline) fail(s, "contrast needs both 'key' and 'baseline'");
  const auto axis = std::find_if(s.grid.begin(), s.grid.end(),
                                 [&](const StudyGridAxis& g) { return g.key == *key; });
  if (axis == s.grid.end()) fail(s, "contrast: key '" + *key + "' is not a grid key");
  if (axis->values.size() != 2) {
    fail(s, "contrast: grid key '" + *key + "' has " + std::to_string(axis->values.size()) +
                " values (a contrast needs exactly 2)");
  }
  if (!has(axis->values, *baseline)) {
    fail(s, "contrast: baseline '" + *baseline + "' is not a value of grid key '" + *key + "'");
  }
  return {*key, *baseline};
}

}  // namespace

const char* figure_kind_name(FigureKind kind) {
  switch (kind) {
    case FigureKind::learning_curves:
      return "learning_curves";
    case FigureKind::performance_profile:
      return "performance_profile";
    case FigureKind::trust_region:
      return "trust_region";
    case FigureKind::ablation:
      return "ablation";
    case FigureKind::attribution:
      return "attribution";
    case FigureKind::paper_table:
      return "paper_table";
  }
  return "";
}

bool ReportDeclaration::has_aggregate(const std::string& name) const {
  return has(aggregates, name);
}

bool ReportDeclaration::has_figure(FigureKind kind) const {
  return std::any_of(figures.begin(), figures.end(),
                     [&](const FigureDeclaration& f) { return f.kind == kind; });
}

const std::vector<std::string>& aggregate_names() {
  static const std::vector<std::string> names = {"aai", "acli", "rliable", "scores"};
  return names;
}

ReportDeclaration default_report_declaration(const Study& study) {
  ReportDeclaration d;
  d.aggregates = {"rliable"};
  d.attribution = study.design.has_value();
  d.figures = {{FigureKind::learning_curves, "", {}},
               {FigureKind::performance_profile, "", {}},
               {FigureKind::trust_region, "", {}}};
  if (study.design) d.figures.push_back({FigureKind::attribution, "", {}});
  return d;
}

ReportDeclaration report_declaration(const Study& s) {
  if (!s.report_toml) return default_report_declaration(s);
  const toml::table root = parse_report_section(s);
  const toml::table* t = root["report"].as_table();
  if (t == nullptr) fail(s, "must be a table");
  ReportDeclaration d;
  d.declared = true;
  for (const auto& [key, node] : *t) {
    const std::string name(key.str());
    if (name == "claims") {
      for (const std::string& id : strings(s, node, name)) {
        const ClaimSpec* c = find_claim(id);
        if (c == nullptr) {
          fail(s, "unknown claim '" + id + "' (known: " +
                      known_list(claim_registry(), [](const ClaimSpec& x) { return x.id; }) + ")");
        }
        d.claims.push_back(c);
      }
    } else if (name == "aggregates") {
      for (const std::string& a : strings(s, node, name)) {
        if (!has(aggregate_names(), a)) {
          fail(s, "unknown aggregate '" + a + "' (known: " +
                      known_list(aggregate_names(), [](const std::string& x) { return x; }) + ")");
        }
        if (has(d.aggregates, a)) fail(s, "aggregate '" + a + "' named twice");
        d.aggregates.push_back(a);
      }
    } else if (name == "attribution") {
      if (!node.is_boolean()) fail(s, "'attribution' must be true or false");
      d.attribution = *node.value<bool>();
      if (d.attribution && !s.design) fail(s, "attribution = true needs a [design]");
    } else if (name == "standing") {
      d.standing = standing_bounds(s, node);
    } else if (name == "figure") {
      const toml::array* a = node.as_array();
      if (a == nullptr || !a->is_array_of_tables()) {
        fail(s, "'figure' must be an array of tables ([[report.figure]])");
      }
      for (const toml::node& f : *a) d.figures.push_back(parse_figure(s, *f.as_table()));
    } else if (name == "explains") {
      d.explains = explains_declaration(s);
    } else if (name == "hypothesis") {
      d.hypotheses = hypothesis_declarations(s);
    } else if (name == "published") {
      d.published = published_sources(s, node);
    } else if (name == "contrast") {
      d.contrast = contrast_declaration(s, node);
    } else if (name == "contrast_test") {
      continue;  // read below, once the contrast's key is known
    } else {
      fail(s, "unknown key '" + name +
                  "' (known: claims, aggregates, attribution, standing, figure, explains, "
                  "hypothesis, published, contrast, contrast_test)");
    }
  }
  if (const toml::node* test = t->get("contrast_test")) {
    if (!d.contrast) fail(s, "contrast_test needs a contrast");
    d.contrast_test = contrast_test_declaration(s, *test, d.contrast->first);
  }
  for (const std::string& a : {std::string("aai"), std::string("acli")}) {
    if (!d.has_aggregate(a)) continue;
    for (AlgorithmId id : kTableOneAlgorithms) {
      const std::string algo = algorithm_id_text(id);
      if (!has(s.algos, algo)) {
        fail(s,
             "aggregate '" + a + "' needs algorithm '" + algo + "', which the study does not run");
      }
    }
  }
  for (const ClaimSpec* c : d.claims) {
    for (const std::string& algo : c->algos) {
      if (!has(s.algos, algo)) {
        fail(s,
             "claim '" + c->id + "' needs algorithm '" + algo + "', which the study does not run");
      }
    }
    for (const std::string& a : c->aggregates) {
      if (!d.has_aggregate(a)) fail(s, "claim '" + c->id + "' needs aggregate '" + a + "'");
    }
  }
  return d;
}

}  // namespace codelevel::report
