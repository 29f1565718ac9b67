#include "synthetic_store.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/data_path.h"

namespace codelevel::report::testing {

namespace fs = std::filesystem;

namespace {

// A REAL as SQL text: +-inf as +-9e999 (SQLite reads them as infinities), NaN as the text 'NaN'
// (a REAL column keeps text it cannot convert, as a hand-made store or a CSV import would).
std::string sql_real(double v) {
  if (std::isnan(v)) return "'NaN'";
  if (std::isinf(v)) return v > 0 ? "9e999" : "-9e999";
  std::ostringstream q;
  q.precision(17);
  q << v;
  return q.str();
}

}  // namespace

SyntheticStore::SyntheticStore(const std::string& path, const std::string& format) {
  fs::remove(path);
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) throw std::runtime_error("open " + path);
  exec("PRAGMA synchronous = OFF");
  exec(read_text(data_path("results/schema.sql")));
  exec("INSERT INTO meta (key, value) VALUES ('format', '" + format + "')");
}

SyntheticStore::~SyntheticStore() { sqlite3_close(db_); }

void SyntheticStore::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error("sqlite: " + msg + " in " + sql.substr(0, 200));
  }
}

void SyntheticStore::set_config(const std::string& cell, const std::string& config_toml) {
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_, "UPDATE runs SET config_toml = ? WHERE cell = ?", -1, &s, nullptr);
  sqlite3_bind_text(s, 1, config_toml.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, cell.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s) != SQLITE_DONE) throw std::runtime_error("sqlite: set_config failed");
  sqlite3_finalize(s);
}

void SyntheticStore::add_study(const std::string& name, const std::string& definition) {
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_, "INSERT INTO studies (name, definition, created_at) VALUES (?, ?, ?)", -1,
                     &s, nullptr);
  sqlite3_bind_text(s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, definition.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 3, "2024-01-01T00:00:00Z", -1, SQLITE_TRANSIENT);
  sqlite3_step(s);
  sqlite3_finalize(s);
}

std::string synthetic_run_id(const std::string& study, const std::string& cell, int replicate) {
  return "h" + std::to_string(std::hash<std::string>{}(study + cell)) + "-" +
         std::to_string(replicate) + "-test";
}

void SyntheticStore::add_study_run(const std::string& study, const std::string& run_id,
                                   const std::string& cell, int replicate) {
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_,
                     "INSERT INTO study_runs (study, run_id, cell, replicate) VALUES (?, ?, ?, ?)",
                     -1, &s, nullptr);
  sqlite3_bind_text(s, 1, study.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, run_id.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 3, cell.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(s, 4, replicate);
  if (sqlite3_step(s) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
  sqlite3_finalize(s);
}

std::string SyntheticStore::add_run(const SyntheticRun& r) {
  const std::string id =
      r.run_id.empty() ? synthetic_run_id(r.study, r.cell, r.replicate) : r.run_id;
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_,
                     "INSERT INTO runs (run_id, study, cell, replicate, algo, env, seed, "
                     "config_hash, config_toml, code_version, status, failure_reason, seconds, "
                     "iterations_done, numerics_version) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                     -1, &s, nullptr);
  sqlite3_bind_text(s, 1, id.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, r.study.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 3, r.cell.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int(s, 4, r.replicate);
  sqlite3_bind_text(s, 5, r.algo.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 6, r.env.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_int64(s, 7, r.seed.value_or(1000 + r.replicate));
  const std::string hash = r.config_hash.empty() ? "cfg-" + r.algo : r.config_hash;
  sqlite3_bind_text(s, 8, hash.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 9, r.config_toml.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 10, "test0001", -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 11, r.status.c_str(), -1, SQLITE_TRANSIENT);
  if (r.failure_reason.empty()) {
    sqlite3_bind_null(s, 12);
  } else {
    sqlite3_bind_text(s, 12, r.failure_reason.c_str(), -1, SQLITE_TRANSIENT);
  }
  sqlite3_bind_double(s, 13, r.seconds);
  sqlite3_bind_int(s, 14, static_cast<int>(r.mean_returns.size()));
  sqlite3_bind_text(s, 15, r.numerics_version.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
  sqlite3_finalize(s);
  if (r.cpu_seconds) {
    std::ostringstream q;
    q.precision(17);
    q << "UPDATE runs SET cpu_seconds = " << *r.cpu_seconds << " WHERE run_id = '" << id << "'";
    exec(q.str());
  }
  exec("BEGIN");
  for (std::size_t i = 0; i < r.mean_returns.size(); ++i) {
    std::ostringstream q;
    q.precision(17);
    q << "INSERT INTO iterations (run_id, iteration, env_steps, mean_return, episodes) VALUES ('"
      << id << "', " << i << ", " << (i + 1) * 2048 << ", " << sql_real(r.mean_returns[i])
      << ", 2)";
    exec(q.str());
    if (r.diagnostics && i % 2 == 0) {
      for (const char* batch : {"train", "heldout"}) {
        std::ostringstream d;
        d.precision(17);
        d << "INSERT INTO diagnostics VALUES ('" << id << "', " << i << ", '" << batch << "', "
          << 0.001 * (i + 1) << ", " << 0.01 * (i + 1) << ", " << 1.1 + 0.05 * i << ")";
        exec(d.str());
      }
    }
  }
  for (std::size_t e = 0; e < r.episodes.size(); ++e) {
    std::ostringstream q;
    q.precision(17);
    q << "INSERT INTO episodes VALUES ('" << id << "', " << e << ", " << e / 2 << ", 1000, "
      << sql_real(r.episodes[e]) << ", " << (r.episodes_truncated ? 1 : 0) << ")";
    exec(q.str());
  }
  exec("COMMIT");
  return id;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

std::string temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const fs::path p =
      fs::temp_directory_path() / ("codelevel-report-" + tag + "-" + std::to_string(::getpid()) +
                                   "-" + std::to_string(counter++));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

}  // namespace codelevel::report::testing
