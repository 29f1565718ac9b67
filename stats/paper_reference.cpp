#include "stats/paper_reference.h"

#include <filesystem>
#include <limits>
#include <string>

#include <toml++/toml.h>

#include "common/algorithm_id.h"
#include "common/data_path.h"
#include "common/error.h"
#include "stats/data_file.h"

namespace codelevel::stats {

namespace {

using data_file::fail;
using data_file::need;
using data_file::need_number;
using data_file::need_string;
using data_file::need_strings;
using data_file::need_table;

// The label of every error about the file at `path`.
std::string label_of(const std::string& path) { return "paper reference file " + path; }

}  // namespace

const PaperCell& PaperTable::cell(std::string_view algorithm, std::string_view env) const {
  const auto a = results.find(std::string(algorithm));
  if (a != results.end()) {
    const auto e = a->second.find(std::string(env));
    if (e != a->second.end()) return e->second;
  }
  throw InputError("paper reference " + file + ": no result for algorithm '" +
                   std::string(algorithm) + "' on '" + std::string(env) + "'");
}

double PaperTable::printed_value(std::string_view metric, std::string_view env) const {
  const auto m = printed.find(std::string(metric));
  if (m != printed.end()) {
    const auto e = m->second.find(std::string(env));
    if (e != m->second.end()) return e->second;
  }
  throw InputError("paper reference " + file + ": no printed '" + std::string(metric) + "' on '" +
                   std::string(env) + "'");
}

int stated_agents(const PaperTable& table) {
  int n = 0;
  bool digits = false;
  for (char c : table.agents) {
    if (c >= '0' && c <= '9') {
      n = n * 10 + (c - '0');
      digits = true;
    } else if (digits) {
      break;
    }
  }
  return n;
}

ArmSummary paper_cell_arm(const PaperTable& table, const PaperCell& cell) {
  if (cell.ci_lo && cell.ci_hi) {
    return arm_from_published_ci(cell.mean, *cell.ci_lo, *cell.ci_hi, table.confidence,
                                 stated_agents(table));
  }
  return ArmSummary{cell.mean, 0.0, std::numeric_limits<double>::infinity(), 0};
}

CellMeans paper_cell_means(const PaperTable& table, std::string_view env) {
  const auto mean = [&](AlgorithmId a) { return table.cell(algorithm_id_string(a), env).mean; };
  return {mean(AlgorithmId::kPpo), mean(AlgorithmId::kPpoM), mean(AlgorithmId::kTrpo),
          mean(AlgorithmId::kTrpoPlus)};
}

PaperTable load_paper_table(const std::string& path) {
  const std::string label = label_of(path);
  const toml::table root = data_file::parse(label, path);
  PaperTable t;
  t.file = path;
  t.source = need_string(label, root, "source");
  t.agents = need_string(label, root, "agents");
  t.bootstrap_resamples = static_cast<int>(need_number(label, root, "bootstrap_resamples"));
  t.confidence = need_number(label, root, "confidence");
  t.envs = need_strings(label, root, "envs");
  t.algorithms = need_strings(label, root, "algorithms");
  if (const toml::node* steps = root.get("steps")) {
    if (!steps->is_integer() || *steps->value<std::int64_t>() <= 0) {
      fail(label, steps, "'steps' is not a positive integer");
    }
    t.steps = *steps->value<std::int64_t>();
  }

  const toml::table& results = need_table(label, root, "results", "");
  for (const std::string& alg : t.algorithms) {
    const toml::table& row = need_table(label, results, alg, "results.");
    for (const std::string& env : t.envs) {
      const std::string where = "results." + alg + "." + env + ".";
      const toml::table& c = need_table(label, row, env, "results." + alg + ".");
      PaperCell cell;
      cell.mean = need_number(label, c, "mean", where);
      if (c.contains("ci_lo") || c.contains("ci_hi")) {
        cell.ci_lo = need_number(label, c, "ci_lo", where);
        cell.ci_hi = need_number(label, c, "ci_hi", where);
        if (!(*cell.ci_lo <= cell.mean && cell.mean <= *cell.ci_hi)) {
          fail(label, &c, "'" + where + "' mean lies outside [ci_lo, ci_hi]");
        }
      }
      t.results[alg][env] = cell;
    }
  }

  if (const toml::table* printed = root["printed"].as_table()) {
    for (const auto& [metric, node] : *printed) {
      const toml::table* m = node.as_table();
      if (m == nullptr)
        fail(label, &node, "'printed." + std::string(metric.str()) + "' is not a table");
      for (const std::string& env : t.envs) {
        t.printed[std::string(metric.str())][env] =
            need_number(label, *m, env, "printed." + std::string(metric.str()) + ".");
      }
    }
  }
  if (const toml::table* base = root["baselines_ppo"].as_table()) {
    for (const auto& [env, node] : *base) {
      if (!node.is_number())
        fail(label, &node, "'baselines_ppo." + std::string(env.str()) + "' is not a number");
      t.baselines_ppo[std::string(env.str())] = *node.value<double>();
    }
  }
  return t;
}

PaperTable load_paper_table2() {
  return load_paper_table(data_path("reference/paper/table2.toml"));
}

PaperTable load_paper_table3() {
  return load_paper_table(data_path("reference/paper/table3.toml"));
}

const HyperValue& PaperHyperparameters::at(std::string_view env, std::string_view algorithm,
                                           std::string_view row) const {
  const auto e = values.find(std::string(env));
  if (e != values.end()) {
    const auto a = e->second.find(std::string(algorithm));
    if (a != e->second.end()) {
      const auto r = a->second.find(std::string(row));
      if (r != a->second.end()) return r->second;
    }
  }
  throw InputError("paper reference " + file + ": no hyperparameter '" + std::string(row) +
                   "' for algorithm '" + std::string(algorithm) + "' on '" + std::string(env) +
                   "'");
}

std::optional<double> PaperHyperparameters::number(std::string_view env, std::string_view algorithm,
                                                   std::string_view row) const {
  const HyperValue& v = at(env, algorithm, row);
  if (const double* d = std::get_if<double>(&v)) return *d;
  return std::nullopt;
}

PaperHyperparameters load_paper_hyperparameters(const std::string& path) {
  const std::string label = label_of(path);
  const toml::table root = data_file::parse(label, path);
  PaperHyperparameters h;
  h.file = path;
  h.source = need_string(label, root, "source");
  h.envs = need_strings(label, root, "envs");
  h.algorithms = need_strings(label, root, "algorithms");
  const toml::node& rows_node = need(label, root, "rows", "");
  const toml::array* rows = rows_node.as_array();
  if (rows == nullptr) fail(label, &rows_node, "'rows' is not an array");
  for (const toml::node& r : *rows) {
    const toml::table* rt = r.as_table();
    if (rt == nullptr) fail(label, &r, "'rows' holds a non-table");
    h.rows.push_back(
        {need_string(label, *rt, "id", "rows[]."), need_string(label, *rt, "label", "rows[].")});
  }

  for (const std::string& env : h.envs) {
    const toml::table& et = need_table(label, root, env, "");
    h.env_source[env] = need_string(label, et, "source", env + ".");
    for (const std::string& alg : h.algorithms) {
      const toml::table& at = need_table(label, et, alg, env + ".");
      const std::string where = env + "." + alg + ".";
      for (const HyperRow& row : h.rows) {
        const toml::node& n = need(label, at, row.id, where);
        HyperValue v;
        if (n.is_number()) {
          v = *n.value<double>();
        } else if (n.is_string()) {
          v = *n.value<std::string>();
        } else if (const toml::array* a = n.as_array()) {
          std::vector<double> list;
          for (const toml::node& e : *a) {
            if (!e.is_number()) fail(label, &e, "'" + where + row.id + "' holds a non-number");
            list.push_back(*e.value<double>());
          }
          v = std::move(list);
        } else {
          fail(label, &n, "'" + where + row.id + "' is not a number, string or list");
        }
        h.values[env][alg][row.id] = std::move(v);
      }
    }
  }
  return h;
}

PaperHyperparameters load_paper_hyperparameters() {
  return load_paper_hyperparameters(data_path("reference/paper/hyperparameters.toml"));
}

}  // namespace codelevel::stats
