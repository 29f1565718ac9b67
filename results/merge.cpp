#include "results/merge.h"

#include <filesystem>
#include <map>
#include <set>

#include "common/error.h"
#include "results/cell_versions.h"
#include "results/run_digest.h"
#include "results/run_status.h"
#include "results/store.h"
#include "results/store_connection.h"
#include "results/store_lock.h"
#include "results/store_runs_check.h"
#include "results/study.h"

namespace codelevel::results {
namespace {

// Copies the rows of `table` with `run_id` from `src` to `dst` (same schema).
void copy_rows(const Db& src, const Db& dst, const std::string& table, const std::string& key,
               const std::string& value) {
  Stmt s(src, "SELECT * FROM " + table + " WHERE " + key + " = ?");
  s.bind(1, value);
  std::unique_ptr<Stmt> ins;
  while (s.step()) {
    if (!ins) {
      std::string cols, marks;
      for (int c = 0; c < s.columns(); ++c) {
        cols += (c ? ", " : "") + std::string("\"") + sqlite3_column_name(s.get(), c) + "\"";
        marks += c ? ", ?" : "?";
      }
      ins = std::make_unique<Stmt>(
          dst, "INSERT INTO " + table + " (" + cols + ") VALUES (" + marks + ")");
    }
    ins->reset();
    for (int c = 0; c < s.columns(); ++c) {
      if (sqlite3_bind_value(ins->get(), c + 1, sqlite3_column_value(s.get(), c)) != SQLITE_OK) {
        dst.fail("bind");
      }
    }
    ins->run();
  }
}

void delete_run(const Db& db, const std::string& run_id) {
  for (const char* t : {"runs", "iterations", "diagnostics", "episodes"}) {
    Stmt d(db, std::string("DELETE FROM ") + t + " WHERE run_id = ?");
    d.bind(1, run_id).run();
  }
}

void copy_run(const Db& src, const Db& dst, const std::string& run_id) {
  for (const char* t : {"runs", "iterations", "diagnostics", "episodes"}) {
    copy_rows(src, dst, t, "run_id", run_id);
  }
}

}  // namespace

MergeSummary merge_stores(const std::vector<std::string>& sources, const std::string& target,
                          const ConfigValueCheck& check, const ConfigReader& reader) {
  if (sources.empty()) throw InputError("merge: no source stores given");
  std::error_code ec;
  for (const auto& s : sources) {
    Store::validate_file(s);
    if (std::filesystem::exists(target, ec) && std::filesystem::equivalent(s, target, ec)) {
      throw InputError("merge: source '" + s + "' is the target store");
    }
  }
  const bool existed = std::filesystem::exists(target, ec);
  if (existed) Store::validate_file(target);
  StoreLock lock(target);
  MergeSummary summary;
  summary.sources = static_cast<int>(sources.size());
  std::string conflict;
  int conflicts = 0;
  try {
    Store dst = Store::open_or_create(target);
    if (!existed) lock.lock_store_file();
    const Db& d = store_connection(dst);
    Transaction tx(d);
    std::set<std::string> studies;  // the studies of the sources
    for (const auto& path : sources) {
      Store src = Store::open_existing(path, false);
      const Db& s = store_connection(src);
      check_store_runs(s, path, check, reader);
      {  // Studies: same name must mean the same definition.
        Stmt q(s, "SELECT name, definition FROM studies ORDER BY name");
        while (q.step()) {
          const std::string name = q.text(0), def = q.text(1);
          studies.insert(name);
          Stmt t(d, "SELECT definition FROM studies WHERE name = ?");
          t.bind(1, name);
          if (t.step()) {
            if (!same_study_runs(t.text(0), def)) {
              throw InputError("merge: study '" + name + "' in '" + path +
                               "' has a different definition than in '" + target +
                               "'; nothing was written");
            }
          } else {
            copy_rows(s, d, "studies", "name", name);
          }
          Stmt sr(s, "SELECT run_id, cell, replicate FROM study_runs WHERE study = ?");
          sr.bind(1, name);
          Stmt ins(d,
                   "INSERT OR IGNORE INTO study_runs (study, run_id, cell, replicate) "
                   "VALUES (?, ?, ?, ?)");
          while (sr.step()) {
            ins.reset();
            ins.bind_all(name, sr.text(0), sr.text(1), sr.int64(2)).run();
          }
        }
      }
      Stmt q(s, "SELECT run_id, status, cell, replicate FROM runs ORDER BY run_id");
      while (q.step()) {
        const std::string id = q.text(0), status = q.text(1);
        Stmt t(d, "SELECT status FROM runs WHERE run_id = ?");
        t.bind(1, id);
        if (!t.step()) {
          copy_run(s, d, id);
          ++summary.runs_copied;
          continue;
        }
        const std::string have = t.text(0);
        if (is_terminal(status) && is_terminal(have)) {
          if (run_digest(src, id) == run_digest(dst, id)) {
            ++summary.runs_identical;
          } else {
            if (conflicts++ == 0) {
              conflict = "run " + id + " (" + q.text(2) + " #" + std::to_string(q.int64(3)) + ", " +
                         status + " in '" + path + "', " + have + " in the target)";
            }
          }
        } else if (is_terminal(status)) {
          delete_run(d, id);
          copy_run(s, d, id);
          ++summary.runs_replaced;
        } else {
          ++summary.runs_skipped;
        }
      }
    }
    if (conflicts > 0) {
      throw InputError("merge: " + std::to_string(conflicts) +
                       " conflicting duplicate run(s) with different results, first " + conflict +
                       "; nothing was written to '" + target + "'");
    }
    // A cell of the merged store holds runs of one numerics version.
    check_cell_members(stored_cell_members(d, studies, ""), "merge");
    tx.commit();
  } catch (...) {
    if (!existed) {  // do not leave a half-made new target behind
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(target + suffix, ec);
    }
    throw;
  }
  return summary;
}

}  // namespace codelevel::results
