#include "report/study_results.h"

#include <sqlite3.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "common/error.h"
#include "harness/read_only_open.h"

namespace codelevel::report {

namespace {

struct DbCloser {
  void operator()(sqlite3* db) const { sqlite3_close_v2(db); }
};
struct StmtFinalizer {
  void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
};
using Db = std::unique_ptr<sqlite3, DbCloser>;
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalizer>;

// A prepared statement; throws InputError naming the store if SQLite refuses it.
Stmt prepare(sqlite3* db, const std::string& path, const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK) {
    std::string msg = sqlite3_errmsg(db);
    sqlite3_finalize(s);
    throw InputError(path + " is not a codelevel store (" + msg + ")");
  }
  return Stmt(s);
}

std::string text_column(sqlite3_stmt* s, int i) {
  const unsigned char* t = sqlite3_column_text(s, i);
  return t == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(t));
}

// A REAL column: a number as stored; text ('NaN', 'inf', or anything SQLite could not convert)
// as strtod reads it, NaN if it is not a number, so the report sees it as non-finite, never as 0.
double real_column(sqlite3_stmt* s, int i) {
  if (sqlite3_column_type(s, i) != SQLITE_TEXT) return sqlite3_column_double(s, i);
  const std::string t = text_column(s, i);
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  return !t.empty() && end == t.c_str() + t.size() ? v : std::numeric_limits<double>::quiet_NaN();
}

Db open_store(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError("store " + path + " not found");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError("store " + path + " is not a regular file");
  }
  sqlite3* raw = nullptr;
  try {
    raw = harness::open_read_only_handle(path);  // also in read-only directories
  } catch (const harness::StoreError& e) {
    throw InputError(e.what());
  }
  Db db(raw);
  Stmt s = prepare(raw, path, "SELECT value FROM meta WHERE key = 'format'");
  std::string format;
  if (sqlite3_step(s.get()) == SQLITE_ROW) format = text_column(s.get(), 0);
  if (format != kStoreFormat) {
    throw InputError(path + " is not a codelevel store (meta.format = '" + format +
                     "', expected '" + kStoreFormat + "')");
  }
  return db;
}

std::vector<DiagnosticPoint>& diag_list(AgentRun& run, const std::string& batch) {
  return batch == "heldout" ? run.heldout_diagnostics : run.train_diagnostics;
}

// True if the store has a study_runs table listing at least one run of `study`.
bool has_study_runs(sqlite3* db, const std::string& path, const std::string& study) {
  Stmt t = prepare(db, path,
                   "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = "
                   "'study_runs'");
  if (sqlite3_step(t.get()) != SQLITE_ROW || sqlite3_column_int(t.get(), 0) == 0) return false;
  Stmt s = prepare(db, path, "SELECT count(*) FROM study_runs WHERE study = ?");
  sqlite3_bind_text(s.get(), 1, study.c_str(), -1, SQLITE_TRANSIENT);
  return sqlite3_step(s.get()) == SQLITE_ROW && sqlite3_column_int(s.get(), 0) > 0;
}

}  // namespace

const CellResults* StudyResults::find(const std::string& algo, const std::string& env) const {
  for (const CellResults& c : cells) {
    if (c.key.algo == algo && c.key.env == env && c.key.grid.empty()) return &c;
  }
  return nullptr;
}

std::vector<const CellResults*> StudyResults::missing() const {
  std::vector<const CellResults*> out;
  for (const CellResults& c : cells) {
    if (c.finished.empty()) out.push_back(&c);
  }
  return out;
}

StudyResults load_study_results(const std::string& store_path,
                                const std::string& study_name_or_path) {
  StudyResults r;
  r.study = load_study_definition(study_name_or_path);
  r.file_study = r.study;
  r.store_path = store_path;
  Db db = open_store(store_path);
  sqlite3* h = db.get();

  {  // The definition as run, if the store has it.
    Stmt s = prepare(h, store_path, "SELECT definition FROM studies WHERE name = ?");
    sqlite3_bind_text(s.get(), 1, r.study.name.c_str(), -1, SQLITE_TRANSIENT);
    if (sqlite3_step(s.get()) == SQLITE_ROW) {
      const std::string text = text_column(s.get(), 0);
      try {
        StudyDefinition stored =
            parse_study_definition(text, store_path + ":studies[" + r.study.name + "]");
        r.study = std::move(stored);
        r.definition_from_store = true;
      } catch (const InputError&) {
        // Keep the file's definition; the report names its source.
      }
    }
  }

  std::vector<CellKey> expected = expected_cells(r.study);
  for (CellKey& k : expected) r.cells.push_back(CellResults{std::move(k), "", {}, 0, 0, {}});

  std::map<std::string, AgentRun*> by_id;
  std::map<std::string, CellResults*> cell_of_store;
  std::set<std::string> extra;
  int total_runs = 0;
  {
    // Stores with study_runs list the runs of each study's current definition there.
    const bool membership = has_study_runs(h, store_path, r.study.name);
    Stmt s = prepare(
        h, store_path,
        membership ? "SELECT r.run_id, m.cell, m.replicate, r.seed, r.config_hash, "
                     "r.config_toml, r.numerics_version, r.status, r.failure_reason, r.seconds, r.algo, r.env "
                     "FROM study_runs m JOIN runs r ON r.run_id = m.run_id WHERE m.study = ? "
                     "ORDER BY m.cell, m.replicate, r.run_id"
                   : "SELECT run_id, cell, replicate, seed, config_hash, config_toml, "
                     "numerics_version, status, failure_reason, seconds, algo, env FROM runs WHERE study = ? "
                     "ORDER BY cell, replicate, run_id");
    sqlite3_bind_text(s.get(), 1, r.study.name.c_str(), -1, SQLITE_TRANSIENT);
    while (sqlite3_step(s.get()) == SQLITE_ROW) {
      ++total_runs;
      const std::string cell = text_column(s.get(), 1);
      auto it = cell_of_store.find(cell);
      CellResults* target = nullptr;
      if (it != cell_of_store.end()) {
        target = it->second;
      } else {
        CellKey key;
        try {
          key = parse_cell(cell);
        } catch (const InputError&) {
          extra.insert(cell);
          continue;
        }
        for (CellResults& c : r.cells) {
          if (same_cell(c.key, key)) target = &c;
        }
        cell_of_store[cell] = target;
        if (target != nullptr) target->store_cell = cell;
      }
      if (target == nullptr) {
        extra.insert(cell);
        continue;
      }
      const std::string status = text_column(s.get(), 7);
      if (status == "failed") {
        ++target->failed;
        const std::string reason = text_column(s.get(), 8);
        if (std::find(target->failure_reasons.begin(), target->failure_reasons.end(), reason) ==
            target->failure_reasons.end()) {
          target->failure_reasons.push_back(reason);
        }
        continue;
      }
      if (status != "finished") {
        ++target->unfinished;
        continue;
      }
      AgentRun run;
      run.run_id = text_column(s.get(), 0);
      run.replicate = sqlite3_column_int(s.get(), 2);
      run.seed = sqlite3_column_int64(s.get(), 3);
      run.config_hash = text_column(s.get(), 4);
      run.config_toml = text_column(s.get(), 5);
      run.numerics_version = text_column(s.get(), 6);
      run.algo = text_column(s.get(), 10);
      run.env = text_column(s.get(), 11);
      run.seconds = sqlite3_column_double(s.get(), 9);
      target->finished.push_back(std::move(run));
    }
  }
  if (total_runs == 0) {
    std::string names;
    Stmt s = prepare(h, store_path, "SELECT DISTINCT study FROM runs ORDER BY study");
    while (sqlite3_step(s.get()) == SQLITE_ROW) {
      names += (names.empty() ? "" : ", ") + text_column(s.get(), 0);
    }
    throw InputError(
        "store " + store_path + " has no runs for study '" + r.study.name + "'" +
        (names.empty() ? " (the store has no runs)" : " (studies in the store: " + names + ")"));
  }
  for (CellResults& c : r.cells) {
    std::stable_sort(
        c.finished.begin(), c.finished.end(),
        [](const AgentRun& a, const AgentRun& b) { return a.replicate < b.replicate; });
    for (AgentRun& run : c.finished) by_id[run.run_id] = &run;
  }
  r.extra_cells.assign(extra.begin(), extra.end());

  {
    Stmt s = prepare(h, store_path,
                     "SELECT env_steps, mean_return FROM iterations WHERE run_id = ? "
                     "ORDER BY iteration");
    for (auto& [id, run] : by_id) {
      sqlite3_reset(s.get());
      sqlite3_bind_text(s.get(), 1, id.c_str(), -1, SQLITE_TRANSIENT);
      while (sqlite3_step(s.get()) == SQLITE_ROW) {
        run->env_steps.push_back(sqlite3_column_int64(s.get(), 0));
        run->mean_returns.push_back(real_column(s.get(), 1));
      }
    }
  }
  {
    Stmt s = prepare(h, store_path,
                     "SELECT iteration, batch, mean_kl, max_kl, max_ratio FROM diagnostics "
                     "WHERE run_id = ? ORDER BY batch, iteration");
    for (auto& [id, run] : by_id) {
      sqlite3_reset(s.get());
      sqlite3_bind_text(s.get(), 1, id.c_str(), -1, SQLITE_TRANSIENT);
      while (sqlite3_step(s.get()) == SQLITE_ROW) {
        DiagnosticPoint p{sqlite3_column_int(s.get(), 0), real_column(s.get(), 2),
                          real_column(s.get(), 3), real_column(s.get(), 4)};
        diag_list(*run, text_column(s.get(), 1)).push_back(p);
      }
    }
  }
  {
    Stmt s = prepare(h, store_path,
                     "SELECT return FROM episodes WHERE run_id = ? ORDER BY idx DESC LIMIT 100");
    for (auto& [id, run] : by_id) {
      sqlite3_reset(s.get());
      sqlite3_bind_text(s.get(), 1, id.c_str(), -1, SQLITE_TRANSIENT);
      while (sqlite3_step(s.get()) == SQLITE_ROW) {
        run->last_episode_returns.push_back(real_column(s.get(), 0));
      }
      std::reverse(run->last_episode_returns.begin(), run->last_episode_returns.end());
    }
  }
  return r;
}

}  // namespace codelevel::report
