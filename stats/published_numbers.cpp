#include "stats/published_numbers.h"

#include <set>

#include <toml++/toml.h>

#include "common/data_path.h"
#include "common/error.h"
#include "stats/data_file.h"

namespace codelevel::stats {

namespace {

using data_file::fail;
using data_file::need;
using data_file::need_number;
using data_file::need_string;
using data_file::need_table;

PublishedSource parse_source(const std::string& label, const toml::table& t) {
  PublishedSource s;
  s.id = need_string(label, t, "id", "source.");
  const std::string where = "source " + s.id + ".";
  s.implementation = need_string(label, t, "implementation", where);
  s.citation = need_string(label, t, "citation", where);
  s.env_version = need_string(label, t, "env_version", where);
  s.metric = need_string(label, t, "metric", where);
  const toml::node& seeds = need(label, t, "seeds", where);
  if (!seeds.is_integer() || *seeds.value<std::int64_t>() < 1) {
    fail(label, &seeds, "'" + where + "seeds' is not a positive integer");
  }
  s.seeds = static_cast<int>(*seeds.value<std::int64_t>());
  const toml::node& steps = need(label, t, "steps", where);
  if (!steps.is_integer() || *steps.value<std::int64_t>() < 1) {
    fail(label, &steps, "'" + where + "steps' is not a positive integer");
  }
  s.steps = *steps.value<std::int64_t>();
  const toml::node& score = need(label, t, "score", where);
  try {
    s.score = parse_score(need_string(label, t, "score", where));
  } catch (const InputError& e) {
    fail(label, &score, "'" + where + "score': " + e.what());
  }
  const toml::table& results = need_table(label, t, "results", where);
  for (const auto& [algo, row_node] : results) {
    const std::string row_where = where + "results." + std::string(algo.str()) + ".";
    const toml::table* row = row_node.as_table();
    if (row == nullptr) fail(label, &row_node, "'" + row_where + "' is not a table");
    for (const auto& [env, cell_node] : *row) {
      const std::string cell_where = row_where + std::string(env.str()) + ".";
      const toml::table* cell = cell_node.as_table();
      if (cell == nullptr) fail(label, &cell_node, "'" + cell_where + "' is not a table");
      PublishedValue v{need_number(label, *cell, "mean", cell_where),
                       need_number(label, *cell, "sd", cell_where)};
      if (!(v.sd >= 0)) fail(label, cell, "'" + cell_where + "sd' is negative");
      s.results[std::string(algo.str())][std::string(env.str())] = v;
    }
  }
  if (s.results.empty()) fail(label, &results, "'" + where + "results' is empty");
  return s;
}

}  // namespace

std::vector<PublishedSource> load_published_sources(const std::string& path) {
  const std::string label = "published numbers file " + path;
  const toml::table root = data_file::parse(label, path);
  const toml::node& list = need(label, root, "source", "");
  const toml::array* sources = list.as_array();
  if (sources == nullptr) fail(label, &list, "'source' is not an array of tables ([[source]])");
  std::vector<PublishedSource> out;
  std::set<std::string> ids;
  for (const toml::node& n : *sources) {
    const toml::table* t = n.as_table();
    if (t == nullptr) fail(label, &n, "'source' holds a non-table");
    out.push_back(parse_source(label, *t));
    if (!ids.insert(out.back().id).second) {
      fail(label, t, "duplicate source id '" + out.back().id + "'");
    }
  }
  return out;
}

std::vector<PublishedSource> load_published_sources() {
  return load_published_sources(data_path("reference/published/other-implementations.toml"));
}

}  // namespace codelevel::stats
