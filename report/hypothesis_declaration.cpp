#include "report/hypothesis_declaration.h"

#include <algorithm>
#include <set>

#include <toml++/toml.h>

#include "common/error.h"
#include "report/report_section.h"

namespace codelevel::report {

namespace {

[[noreturn]] void fail(const Study& s, const std::string& what) {
  throw InputError("study " + s.source + ": [report] hypothesis: " + what);
}

bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string text(const Study& s, const toml::node& value, const std::string& key) {
  if (!value.is_string() || value.value<std::string>()->empty()) {
    fail(s, "'" + key + "' must be a non-empty string");
  }
  return *value.value<std::string>();
}

int count(const Study& s, const toml::node& value, const std::string& key, int min) {
  const std::optional<std::int64_t> v = value.value_exact<std::int64_t>();
  if (!v || *v < min || *v > 1000000) {
    fail(s, "'" + key + "' must be an integer in [" + std::to_string(min) + ", 1000000]");
  }
  return static_cast<int>(*v);
}

// Checks that `cell` is "<algo>/<env>" with the algorithm and the task in the study.
void check_cell(const Study& s, const std::string& id, const std::string& cell) {
  const std::size_t slash = cell.find('/');
  const bool shaped = slash != std::string::npos && cell.find('/', slash + 1) == std::string::npos;
  if (!shaped || !has(s.algos, cell.substr(0, slash)) || !has(s.envs, cell.substr(slash + 1))) {
    fail(s, "'" + id + "': cell '" + cell +
                "' is not '<algo>/<env>' with an algorithm and a task of the study");
  }
}

HypothesisDeclaration parse_one(const Study& s, const toml::table& t) {
  HypothesisDeclaration h;
  std::set<std::string> seen;
  for (const auto& [key, value] : t) {
    const std::string name(key.str());
    seen.insert(name);
    if (name == "id") {
      h.id = text(s, value, name);
    } else if (name == "statement") {
      h.statement = text(s, value, name);
    } else if (name == "registered") {
      h.registered = text(s, value, name);
    } else if (name == "family") {
      h.family = text(s, value, name);
    } else if (name == "direction") {
      const std::string d = text(s, value, name);
      if (d != "above" && d != "below") {
        fail(s, "'direction' must be \"above\" or \"below\", got '" + d + "'");
      }
      h.above = d == "above";
    } else if (name == "score") {
      try {
        h.score = stats::parse_score(text(s, value, name));
      } catch (const InputError& e) {
        fail(s, e.what());
      }
    } else if (name == "test") {
      const std::string t = text(s, value, name);
      if (t != "cells" && t != "contrast") {
        fail(s, "'test' must be \"cells\" or \"contrast\", got '" + t + "'");
      }
      h.contrast = t == "contrast";
    } else if (name == "held_out_from") {
      h.held_out_from = count(s, value, name, 0);
    } else if (name == "held_out_agents") {
      h.held_out_agents = count(s, value, name, 2);
    } else if (name == "cells") {
      const toml::array* a = value.as_array();
      if (a == nullptr || a->empty()) fail(s, "'cells' must be a non-empty array of strings");
      for (const toml::node& c : *a) {
        if (!c.is_string()) fail(s, "'cells' must be a non-empty array of strings");
        h.cells.push_back(*c.value<std::string>());
      }
    } else {
      fail(s, "unknown key '" + name +
                  "' (known: id, statement, cells, direction, score, held_out_from, "
                  "held_out_agents, registered, family, test)");
    }
  }
  for (const char* key : {"id", "statement", "cells", "direction", "score", "held_out_from",
                          "held_out_agents", "registered"}) {
    if (!seen.count(key)) fail(s, "'" + h.id + "': missing '" + key + "'");
  }
  if (!s.grid.empty() || s.design) {
    fail(s, "'" + h.id +
                "': the study has grid axes or a design, so its cells are not '<algo>/<env>'");
  }
  if (h.contrast && h.cells.size() != 2) {
    fail(s, "'" + h.id + "': a contrast test needs exactly two cells (cells[0] - cells[1]), got " +
                std::to_string(h.cells.size()));
  }
  for (std::size_t i = 0; i < h.cells.size(); ++i) {
    check_cell(s, h.id, h.cells[i]);
    if (std::find(h.cells.begin(), h.cells.begin() + static_cast<long>(i), h.cells[i]) !=
        h.cells.begin() + static_cast<long>(i)) {
      fail(s, "'" + h.id + "': cell '" + h.cells[i] + "' named twice");
    }
  }
  return h;
}

}  // namespace

std::vector<HypothesisDeclaration> hypothesis_declarations(const Study& s) {
  const toml::table root = parse_report_section(s);
  const toml::node* node = root.at_path("report.hypothesis").node();
  if (node == nullptr) return {};
  const toml::array* a = node->as_array();
  if (a == nullptr || !a->is_array_of_tables()) {
    fail(s, "must be an array of tables ([[report.hypothesis]])");
  }
  if (s.paper_table.empty()) fail(s, "needs the study's paper_table (the means it is tested on)");
  std::vector<HypothesisDeclaration> out;
  for (const toml::node& t : *a) {
    HypothesisDeclaration h = parse_one(s, *t.as_table());
    for (const HypothesisDeclaration& other : out) {
      if (other.id == h.id) fail(s, "id '" + h.id + "' used twice");
    }
    out.push_back(std::move(h));
  }
  return out;
}

}  // namespace codelevel::report
