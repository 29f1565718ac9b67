#include "results/study_results.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

#include "common/error.h"
#include "common/printable.h"
#include "results/read_only_open.h"
#include "results/real_text.h"
#include "results/run_status.h"
#include "results/sqlite.h"
#include "results/store_schema.h"

namespace codelevel::results {

namespace {

// A prepared statement; throws InputError naming the store if SQLite refuses it (a file that is
// no codelevel store lacks the tables).
Stmt prepare(const Db& db, const std::string& path, const std::string& sql) {
  try {
    return Stmt(db, sql);
  } catch (const StoreError&) {
    throw InputError(path + " is not a codelevel store (" + sqlite3_errmsg(db.get()) + ")");
  }
}

// A REAL column: a number as stored; text ('NaN', 'inf', a decimal) as the number it spells, NaN
// if it spells none (results/real_text.h), so the report sees it as non-finite, never as 0.
double real_column(const Stmt& s, int i) { return stored_real(s, i); }

// Opens the store read-only (also in read-only directories) and checks its format.
Db open_store(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError("store " + path + " not found");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError("store " + path + " is not a regular file");
  }
  Db db;
  try {
    db = open_read_only(path);
  } catch (const StoreError& e) {
    throw InputError(e.what());
  }
  std::string format;
  {
    Stmt s = prepare(db, path, "SELECT value FROM meta WHERE key = 'format'");
    if (s.step()) format = s.text(0);
  }
  if (!readable_store_format(format)) {
    throw InputError(path + " is not a codelevel store (meta.format = '" + format +
                     "', expected '" + kStoreFormat + "')");
  }
  adapt_store_format(db, format, false);
  return db;
}

std::vector<DiagnosticPoint>& diag_list(AgentRun& run, const std::string& batch) {
  return batch == "heldout" ? run.heldout_diagnostics : run.train_diagnostics;
}

// Runs `sql` (its one parameter a run id) once for each run of `by_id`, passing each row with
// its run to `read`.
template <typename Read>
void for_each_run_row(const Db& db, const std::string& path, const std::string& sql,
                      const std::map<std::string, AgentRun*>& by_id, Read read) {
  Stmt s = prepare(db, path, sql);
  for (const auto& [id, run] : by_id) {
    s.reset();
    s.bind(1, id);
    while (s.step()) read(*run, s);
  }
}

// True if the store has a study_runs table listing at least one run of `study`.
bool has_study_runs(const Db& db, const std::string& path, const std::string& study) {
  Stmt t = prepare(db, path,
                   "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = "
                   "'study_runs'");
  if (!t.step() || t.int64(0) == 0) return false;
  Stmt s = prepare(db, path, "SELECT count(*) FROM study_runs WHERE study = ?");
  s.bind(1, study);
  return s.step() && s.int64(0) > 0;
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
                                const std::string& study_name_or_path,
                                const ConfigValueCheck& check) {
  return load_study_results(store_path, load_study(study_name_or_path, check), check);
}

StudyResults load_study_results(const std::string& store_path, const Study& file_study,
                                const ConfigValueCheck& check) {
  StudyResults r;
  r.study = file_study;
  r.file_study = r.study;
  r.store_path = store_path;
  const Db db = open_store(store_path);
  const Db& h = db;

  {  // The definition as run, if the store has it.
    Stmt s = prepare(h, store_path, "SELECT definition FROM studies WHERE name = ?");
    s.bind(1, r.study.name);
    if (s.step()) {
      const std::string text = s.text(0);
      try {
        Study stored = parse_study(text, store_path + ":studies[" + r.study.name + "]", check);
        r.study = std::move(stored);
        r.definition_from_store = true;
      } catch (const InputError&) {
        // Keep the file's definition; the report names its source.
      }
    }
  }

  std::map<std::string, CellResults*> cell_of_store;  // cell name -> its cell of the study
  for (Cell& k : study_cells(r.study))
    r.cells.push_back(CellResults{std::move(k), "", {}, 0, 0, {}, {}, {}});
  for (CellResults& c : r.cells) cell_of_store[cell_string(c.key)] = &c;

  std::map<std::string, AgentRun*> by_id;
  std::set<std::string> extra;
  int total_runs = 0;
  {
    // Stores with study_runs list the runs of each study's current definition there.
    const bool membership = has_study_runs(h, store_path, r.study.name);
    Stmt s = prepare(
        h, store_path,
        membership ? "SELECT r.run_id, m.cell, m.replicate, r.seed, r.config_hash, "
                     "r.config_toml, r.numerics_version, r.status, r.failure_reason, "
                     "r.seconds, r.algo, r.env, r.cpu_seconds, coalesce(r.started_at, '') "
                     "FROM study_runs m JOIN runs r ON r.run_id = m.run_id WHERE m.study = ? "
                     "ORDER BY m.cell, m.replicate, r.run_id"
                   : "SELECT run_id, cell, replicate, seed, config_hash, config_toml, "
                     "numerics_version, status, failure_reason, seconds, algo, env, cpu_seconds, "
                     "coalesce(started_at, '') "
                     "FROM runs "
                     "WHERE study = ? "
                     "ORDER BY cell, replicate, run_id");
    s.bind(1, r.study.name);
    while (s.step()) {
      ++total_runs;
      const std::string cell = s.text(1);
      const auto it = cell_of_store.find(cell);
      if (it == cell_of_store.end()) {
        extra.insert(cell);
        continue;
      }
      CellResults* target = it->second;
      target->store_cell = cell;
      const std::string status = s.text(7);
      target->starts.push_back({static_cast<int>(s.int64(2)), status, s.text(13)});
      if (is_status(status, RunStatus::kFailed)) {
        ++target->failed;
        target->failed_replicates.push_back(static_cast<int>(s.int64(2)));
        const std::string reason = printable(s.text(8));  // echoed on one line by reports
        if (std::find(target->failure_reasons.begin(), target->failure_reasons.end(), reason) ==
            target->failure_reasons.end()) {
          target->failure_reasons.push_back(reason);
        }
        continue;
      }
      if (!is_status(status, RunStatus::kFinished)) {
        ++target->unfinished;
        continue;
      }
      AgentRun run;
      run.run_id = s.text(0);
      run.replicate = static_cast<int>(s.int64(2));
      run.seed = s.int64(3);
      run.config_hash = s.text(4);
      run.config_toml = s.text(5);
      run.numerics_version = s.text(6);
      run.algo = s.text(10);
      run.env = s.text(11);
      run.seconds = s.real(9);
      if (!s.is_null(12)) run.cpu_seconds = s.real(12);
      target->finished.push_back(std::move(run));
    }
  }
  if (total_runs == 0) {
    std::string names;
    Stmt s = prepare(h, store_path, "SELECT DISTINCT study FROM runs ORDER BY study");
    while (s.step()) {
      names += (names.empty() ? "" : ", ") + s.text(0);
    }
    throw InputError(
        "store " + store_path + " has no runs for study '" + r.study.name + "'" +
        (names.empty() ? " (the store has no runs)" : " (studies in the store: " + names + ")"));
  }
  for (CellResults& c : r.cells) {
    std::stable_sort(
        c.finished.begin(), c.finished.end(),
        [](const AgentRun& a, const AgentRun& b) { return a.replicate < b.replicate; });
    std::stable_sort(
        c.starts.begin(), c.starts.end(),
        [](const RunStartTime& a, const RunStartTime& b) { return a.replicate < b.replicate; });
    for (AgentRun& run : c.finished) by_id[run.run_id] = &run;
  }
  r.extra_cells.assign(extra.begin(), extra.end());

  for_each_run_row(h, store_path,
                   "SELECT env_steps, mean_return, episodes FROM iterations WHERE run_id = ? "
                   "ORDER BY iteration",
                   by_id, [](AgentRun& run, const Stmt& s) {
                     run.env_steps.push_back(s.int64(0));
                     run.mean_returns.push_back(real_column(s, 1));
                     run.episodes_per_iteration.push_back(static_cast<int>(s.int64(2)));
                   });
  for_each_run_row(h, store_path,
                   "SELECT iteration, batch, mean_kl, max_kl, max_ratio FROM diagnostics "
                   "WHERE run_id = ? ORDER BY batch, iteration",
                   by_id, [](AgentRun& run, const Stmt& s) {
                     DiagnosticPoint p{static_cast<int>(s.int64(0)), real_column(s, 2),
                                       real_column(s, 3), real_column(s, 4)};
                     diag_list(run, s.text(1)).push_back(p);
                   });
  for_each_run_row(
      h, store_path,
      "SELECT iteration, length, return, truncated, idx FROM episodes WHERE "
      "run_id = ? ORDER BY idx",
      by_id, [](AgentRun& run, const Stmt& s) {
        run.episodes.push_back({static_cast<int>(s.int64(0)), static_cast<int>(s.int64(1)),
                                real_column(s, 2), s.int64(3) != 0, static_cast<int>(s.int64(4))});
      });
  return r;
}

std::vector<double> last_episode_returns(const AgentRun& run) {
  std::vector<double> out;
  const int count = run.episodes.empty() ? 0 : run.episodes.back().idx + 1;
  for (const StoredEpisode& e : run.episodes) {
    if (e.idx >= count - 100) out.push_back(e.ret);
  }
  return out;
}

}  // namespace codelevel::results
