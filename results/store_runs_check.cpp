#include "results/store_runs_check.h"

#include <charconv>
#include <map>
#include <set>
#include <vector>

#include "common/error.h"
#include "results/cell.h"
#include "results/csv_text.h"
#include "results/plain_text.h"
#include "results/results_names.h"
#include "results/run_identity.h"
#include "results/run_status.h"
#include "results/store_schema.h"
#include "results/study.h"

namespace codelevel::results {
namespace {

std::string q(const std::string& text) { return "'" + escaped_text(text) + "'"; }

// The declared type and NOT NULL of every column of results/schema.sql, per table.
struct ColumnType {
  std::string name, type;
  bool not_null = false;
};

const std::map<std::string, std::vector<ColumnType>>& our_column_types() {
  static const std::map<std::string, std::vector<ColumnType>> types = [] {
    Db db(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    db.exec(store_schema_sql());
    std::map<std::string, std::vector<ColumnType>> out;
    Stmt t(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
    while (t.step()) {
      Stmt c(db, "SELECT name, type, \"notnull\" FROM pragma_table_info(?)");
      c.bind(1, t.text(0));
      while (c.step()) out[t.text(0)].push_back({c.text(0), c.text(1), c.int64(2) != 0});
    }
    return out;
  }();
  return types;
}

// The typeof() values column `c` may hold: INTEGER an integer, REAL a number (or text, checked
// to be an exact number, as the store writes NaN), TEXT text, BLOB a blob; NULL where allowed.
std::string allowed_types(const ColumnType& c) {
  const std::string null = c.not_null ? "" : ", 'null'";
  if (c.type == "INTEGER") return "'integer'" + null;
  if (c.type == "REAL") return "'real', 'integer', 'text'" + null;
  if (c.type == "BLOB") return "'blob'" + null;
  return "'text'" + null;
}

// Every value of `db`'s tables has its column's type (allowed_types). The stranger's own schema
// may declare anything, so each value is read: one scan per table.
void check_value_types(const Db& db, const std::string& where) {
  for (const auto& [table, all] : our_column_types()) {
    std::vector<ColumnType> columns;  // those the store has (an older one may lack some)
    for (const ColumnType& c : all) {
      Stmt has(db, "SELECT count(*) FROM pragma_table_info(?, 'main') WHERE name = ?");
      has.bind_all(table, c.name);
      if (has.step() && has.int64(0) > 0) columns.push_back(c);
    }
    std::string select = "SELECT rowid", off;
    for (const ColumnType& c : columns) {
      const std::string col = "\"" + c.name + "\"";
      select += ", typeof(" + col + "), " + col;
      off += std::string(off.empty() ? "" : " OR ") + "typeof(" + col + ") NOT IN (" +
             allowed_types(c) + ")" + (c.type == "REAL" ? " OR typeof(" + col + ") = 'text'" : "");
    }
    if (columns.empty()) continue;
    Stmt s(db, select + " FROM main.\"" + table + "\" WHERE " + off);
    while (s.step()) {
      for (std::size_t k = 0; k < columns.size(); ++k) {
        const ColumnType& c = columns[k];
        const int at = 1 + 2 * static_cast<int>(k);
        const std::string type = s.text(at);
        double v = 0;
        if (allowed_types(c).find("'" + type + "'") != std::string::npos &&
            (type != "text" || c.type != "REAL" || parse_exact_number(s.text(at + 1), v))) {
          continue;
        }
        throw InputError(where + ": table " + table + " row " + std::to_string(s.int64(0)) + ": " +
                         c.name + " is " + type + (type == "null" ? "" : " " + q(s.text(at + 1))) +
                         ", not " + (c.type == "REAL" ? "a number" : c.type));
      }
    }
  }
}

// One study of the store.
struct StoredStudy {
  Study study;
  std::map<std::string, Cell> cells;  // cell_string -> cell
};

// One run row of the store.
struct StoredRun {
  std::string study, cell, algo, env, config_hash, numerics_version;
  std::int64_t replicate = 0;
  std::uint64_t seed = 0;
  bool foreign = false;
  const RunConfig* config = nullptr;  // ours only
};

}  // namespace

void check_store_runs(const Db& db, const std::string& path, const ConfigValueCheck& check,
                      const ConfigReader& reader) {
  const std::string store = "store '" + escaped_text(path) + "'";
  check_value_types(db, store);
  std::map<std::string, StoredStudy> studies;
  {
    Stmt s(db, "SELECT name, definition FROM studies ORDER BY name");
    while (s.step()) {
      const std::string name = s.text(0), where = store + ": study " + q(name);
      if (!is_study_name(name)) {
        throw InputError(where + " (letters, digits, '-', '_' and '.', not starting with '.')");
      }
      StoredStudy st;
      try {
        st.study = parse_study(s.text(1), where, check);
      } catch (const InputError& e) {  // its messages quote values as they are
        throw InputError(escaped_text(e.what()));
      }
      if (st.study.name != name) {
        throw InputError(where + ": its definition names study " + q(st.study.name));
      }
      for (const Cell& c : study_cells(st.study)) st.cells.emplace(cell_string(c), c);
      studies.emplace(name, std::move(st));
    }
  }
  std::map<std::string, RunConfig> configs;  // config hash -> configuration
  std::map<std::string, StoredRun> runs;
  {
    Stmt s(
        db,
        "SELECT run_id, study, cell, replicate, algo, env, seed, config_hash, config_toml, "
        "numerics_version, status, code_version, coalesce(failure_reason, '') AS failure_reason, "
        "coalesce(host, '') AS host, coalesce(started_at, '') AS started_at, "
        "coalesce(finished_at, '') AS finished_at, "
        "iterations_done FROM runs ORDER BY run_id");
    while (s.step()) {
      const std::string id = s.text(0), where = store + ": run " + q(id);
      for (int c : {0, 1, 2, 4, 5, 7, 9, 10, 11, 12, 13, 14, 15}) {
        if (const std::string p = plain_text_problem(s.text(c), c == 12); !p.empty()) {
          throw InputError(where + ": " + sqlite3_column_name(s.get(), c) + " " + q(s.text(c)) +
                           " " + p);
        }
      }
      if (const std::string p = plain_text_problem(s.text(8), true); !p.empty()) {
        throw InputError(where + ": config_toml " + p);
      }
      StoredRun r{s.text(1), s.text(2), s.text(4),  s.text(5),
                  s.text(7), s.text(9), s.int64(3), static_cast<std::uint64_t>(s.int64(6))};
      if (!find_run_status(s.text(10))) {
        throw InputError(where + ": status " + q(s.text(10)) +
                         " (pending, running, finished or failed)");
      }
      if (r.replicate < 0 || s.int64(16) < 0 || s.int64(16) > 100000000) {
        throw InputError(where + ": replicate " + std::to_string(r.replicate) +
                         " or iterations_done " + std::to_string(s.int64(16)) + " out of range");
      }
      r.foreign = is_foreign_version(r.numerics_version);
      if (r.foreign) {
        if (has_our_run_id_shape(id)) {
          throw InputError(where + ": a foreign run with the form of our run ids (<config hash>-" +
                           "<seed>-<numerics version>); a foreign run needs an id of its own");
        }
        if (!r.config_hash.empty()) {
          throw InputError(where + ": a foreign run with a config_hash " + q(r.config_hash) +
                           " (foreign runs have none)");
        }
      } else {
        if (!is_config_hash(r.config_hash)) {
          throw InputError(where + ": config_hash " + q(r.config_hash) +
                           " is not a config hash (16 lowercase hex digits; runs without one " +
                           "must have a numerics_version starting with 'foreign')");
        }
        if (!is_numerics_version_name(r.numerics_version)) {
          throw InputError(where + ": numerics_version " + q(r.numerics_version) +
                           " (letters, digits, '+', '-', '_', '.'; or starting with 'foreign')");
        }
        if (make_run_id(r.config_hash, r.seed, r.numerics_version) != id) {
          throw InputError(where + " does not match its config hash, seed " +
                           std::to_string(r.seed) + " and numerics version");
        }
        auto found = configs.find(r.config_hash);
        if (found == configs.end()) {
          found = configs
                      .emplace(r.config_hash, check_run_config(s.text(8), r.config_hash,
                                                               where + ": config_toml", reader))
                      .first;
        } else if (found->second.text != s.text(8)) {
          throw InputError(where + ": config_toml differs from another run's of config hash " +
                           r.config_hash);
        }
        r.config = &found->second;
        if (r.config->algo != r.algo || r.config->env != r.env) {
          throw InputError(where + " is " + q(r.algo) + " on " + q(r.env) + ", its configuration " +
                           q(r.config->algo) + " on " + q(r.config->env));
        }
      }
      runs.emplace(id, r);
    }
  }
  {  // Iterations 0 .. iterations_done - 1, once each.
    Stmt s(db,
           "SELECT r.run_id, r.iterations_done, count(i.iteration), "
           "count(DISTINCT i.iteration), coalesce(min(i.iteration), 0), "
           "coalesce(max(i.iteration), -1) FROM runs r LEFT JOIN iterations i "
           "ON i.run_id = r.run_id GROUP BY r.run_id");
    while (s.step()) {
      const std::int64_t n = s.int64(1);
      if (s.int64(2) != n || s.int64(3) != n || s.int64(4) != 0 || s.int64(5) != n - 1) {
        throw InputError(store + ": run " + q(s.text(0)) + " has iterations_done " +
                         std::to_string(n) + " but " + std::to_string(s.int64(2)) +
                         " iteration rows (iterations 0 .. " + std::to_string(n - 1) +
                         " once each expected)");
      }
    }
    Stmt o(db,
           "SELECT 'iterations', run_id FROM iterations WHERE run_id NOT IN (SELECT run_id FROM "
           "runs) UNION ALL SELECT 'episodes', run_id FROM episodes WHERE run_id NOT IN (SELECT "
           "run_id FROM runs) UNION ALL SELECT 'diagnostics', run_id FROM diagnostics WHERE "
           "run_id NOT IN (SELECT run_id FROM runs) LIMIT 1");
    if (o.step()) {
      throw InputError(store + ": table " + o.text(0) + " holds rows of run " + q(o.text(1)) +
                       ", which is not in table runs");
    }
  }
  // Memberships: a cell of the study, a replicate below its agents, our seed and configuration.
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> members;  // study ->
  Stmt s(db, "SELECT study, run_id, cell, replicate FROM study_runs ORDER BY study, run_id");
  while (s.step()) {
    const std::string name = s.text(0), id = s.text(1), cell = s.text(2);
    const std::int64_t replicate = s.int64(3);
    const std::string where = store + ": study " + q(name) + ", run " + q(id);
    const auto st = studies.find(name);
    if (st == studies.end()) throw InputError(where + ": the store has no such study");
    if (!st->second.cells.count(cell)) {
      throw InputError(where + ": cell " + q(cell) + " is not a cell of the study");
    }
    if (replicate < 0 || replicate >= st->second.study.agents) {
      throw InputError(where + ": replicate " + std::to_string(replicate) +
                       " is out of range [0, " + std::to_string(st->second.study.agents - 1) + "]");
    }
    const auto r = runs.find(id);
    if (r == runs.end()) {  // a shard's store lists its study's every run: check the id's seed
      std::uint64_t seed = 0;
      const std::size_t end = id.find('-', 17);
      if (has_our_run_id_shape(id) &&
          (std::from_chars(id.data() + 17, id.data() + end, seed).ec != std::errc() ||
           seed != agent_seed(id.substr(0, 16), static_cast<int>(replicate)))) {
        throw InputError(where + " (not in this store): its id's seed is not replicate " +
                         std::to_string(replicate) + "'s seed of its configuration");
      }
      continue;
    }
    if (r->second.study == name && (r->second.cell != cell || r->second.replicate != replicate)) {
      throw InputError(where + ": table runs says cell " + q(r->second.cell) + " #" +
                       std::to_string(r->second.replicate) + ", study_runs cell " + q(cell) + " #" +
                       std::to_string(replicate));
    }
    if (r->second.foreign) continue;
    const std::uint64_t seed = agent_seed(r->second.config_hash, static_cast<int>(replicate));
    if (seed != r->second.seed) {
      throw InputError(where + " has seed " + std::to_string(r->second.seed) + ", replicate " +
                       std::to_string(replicate) + " of its configuration has seed " +
                       std::to_string(seed));
    }
    members[name].emplace_back(id, cell);
  }
  for (const auto& [name, list] : members) {
    const StoredStudy& st = studies.at(name);
    std::set<const RunConfig*> used;
    for (const auto& [id, cell] : list) used.insert(runs.at(id).config);
    const StudyCellFit fit(st.study, {used.begin(), used.end()});
    std::map<std::string, std::string> hash_of_cell;
    for (const auto& [id, cell] : list) {
      const StoredRun& r = runs.at(id);
      if (const std::string why = fit.mismatch(*r.config, st.cells.at(cell)); !why.empty()) {
        throw InputError(store + ": study " + q(name) + ", run " + q(id) + " is not cell " +
                         q(cell) + ": " + why);
      }
      const auto [h, added] = hash_of_cell.emplace(cell, r.config_hash);
      if (h->second != r.config_hash) {
        throw InputError(store + ": study " + q(name) + ", cell " + q(cell) +
                         " holds runs of configurations " + h->second + " and " + r.config_hash);
      }
    }
  }
}

}  // namespace codelevel::results
