#include "results/store.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "common/data_path.h"
#include "common/error.h"
#include "common/input_file.h"
#include "common/numerics_version.h"
#include "results/read_only_open.h"
#include "results/store_connection.h"
#include "results/store_schema.h"
#include "results/store_shape.h"

namespace codelevel::results {
namespace {

void init_connection(const Db& db) {
  db.exec("PRAGMA journal_mode=WAL");
  db.exec("PRAGMA synchronous=NORMAL");
  db.exec("PRAGMA foreign_keys=OFF");
}

}  // namespace

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

Store::Store(Db db) : db_(std::move(db)), mu_(std::make_unique<std::mutex>()) {}

namespace {

// The meta.format of the codelevel store at `path`; throws InputError unless it is a readable
// codelevel store (checked read-only).
std::string readable_format(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError("store '" + path + "' does not exist");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError("store '" + path + "' is a directory, not a codelevel store");
  }
  // Opened without blocking and checked to be a regular file: a named pipe is refused, not read.
  const int fd = open_input_fd(path, "store '" + path + "': ", false);
  char header[16] = {0};
  const ssize_t got = ::read(fd, header, sizeof(header));
  ::close(fd);
  if (got != static_cast<ssize_t>(sizeof(header)) ||
      std::memcmp(header, "SQLite format 3", 16) != 0) {
    throw InputError("store '" + path + "' is not a codelevel store (not an SQLite database)");
  }
  std::string format;
  try {
    Db ro = open_read_only(path);
    Stmt has(ro, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
    has.step();
    if (has.int64(0) == 0) {
      throw InputError("store '" + path + "' is not a codelevel store (no meta table)");
    }
    Stmt s(ro, "SELECT value FROM meta WHERE key = 'format'");
    if (s.step()) format = s.text(0);
    if (const std::string problem = store_shape_problem(ro); !problem.empty()) {
      throw InputError("store '" + path + "' is not a codelevel store: it " + problem);
    }
  } catch (const StoreError& e) {
    throw InputError("store '" + path + "' is not a readable codelevel store: " + e.what());
  }
  if (!readable_store_format(format)) {
    throw InputError("store '" + path + "' has format '" + format + "', expected '" + kStoreFormat +
                     "' (or '" + kStoreFormat2 + "')");
  }
  return format;
}

}  // namespace

void Store::validate_file(const std::string& path) { readable_format(path); }

Store Store::open_existing(const std::string& path, bool writable) {
  const std::string format = readable_format(path);
  if (!writable) {
    Db db = open_read_only(path);
    adapt_store_format(db, format, false);
    return Store(std::move(db));
  }
  if (access(path.c_str(), W_OK) != 0) {
    throw InputError("store '" + path + "' is not writable: " + std::strerror(errno));
  }
  Db db(path, SQLITE_OPEN_READWRITE);
  init_connection(db);
  db.exec(store_schema_sql());  // CREATE ... IF NOT EXISTS: adds tables added since
  adapt_store_format(db, format, true);
  return Store(std::move(db));
}

Store Store::open_scratch() {
  Db db(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.exec(store_schema_sql());
  return Store(std::move(db));
}

Store Store::open_or_create(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return open_existing(path, true);
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    throw InputError("store '" + path + "': directory '" + parent.string() + "' does not exist");
  }
  // Built under a temporary name and linked into place complete, so `path` never names a
  // half-made store (a creator killed mid-way leaves only `tmp`, removed by the next creator; the
  // caller holds the store's lock, so no other codelevel process builds `tmp` meanwhile).
  const std::string tmp = path + ".creating";
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
    std::filesystem::remove(tmp + suffix, ec);
  }
  {
    Db db(tmp, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    init_connection(db);
    Transaction tx(db);
    db.exec(store_schema_sql());
    Stmt meta(db, "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)");
    meta.bind_all(std::string("format"), std::string(kStoreFormat)).run();
    meta.reset();
    meta.bind_all(std::string("created_by"), std::string(code_version())).run();
    meta.reset();
    meta.bind_all(std::string("created_at"), utc_now()).run();
    meta.reset();
    meta.bind_all(std::string("numerics_version"), numerics_version()).run();
    tx.commit();
  }  // the last connection's close checkpoints the WAL into `tmp` and removes it
  // link() never replaces `path`; on file systems without hard links fall back to rename().
  const bool linked = ::link(tmp.c_str(), path.c_str()) == 0;
  const int err = errno;
  if (!linked && (err == EEXIST || ::rename(tmp.c_str(), path.c_str()) != 0)) {
    std::filesystem::remove(tmp, ec);
    throw InputError("store '" + path + "': cannot create: " + std::strerror(err));
  }
  std::filesystem::remove(tmp, ec);
  return open_existing(path, true);
}

const Db& store_connection(const Store& store) { return store.db_; }

std::mutex& store_mutex(const Store& store) { return *store.mu_; }

void Store::register_study(const Study& study, const std::vector<RunIdentity>& plan,
                           const std::vector<RunIdentity>& mine) {
  std::lock_guard lock(*mu_);
  const std::string definition = study_to_toml(study);
  Transaction tx(db_);
  std::optional<std::string> old;
  {
    Stmt s(db_, "SELECT definition FROM studies WHERE name = ?");
    s.bind(1, study.name);
    if (s.step()) old = s.text(0);
  }
  if (!old) {
    Stmt s(db_, "INSERT INTO studies (name, definition, created_at) VALUES (?, ?, ?)");
    s.bind_all(study.name, definition, utc_now()).run();
  } else if (*old != definition) {
    Stmt s(db_, "UPDATE studies SET definition = ? WHERE name = ?");
    s.bind_all(definition, study.name).run();
  }
  {
    Stmt del(db_, "DELETE FROM study_runs WHERE study = ?");
    del.bind(1, study.name).run();
    Stmt ins(db_, "INSERT INTO study_runs (study, run_id, cell, replicate) VALUES (?, ?, ?, ?)");
    for (const auto& r : plan) {
      ins.reset();
      ins.bind_all(r.study, r.run_id, r.cell, r.replicate).run();
    }
  }
  Stmt ins(db_,
           "INSERT OR IGNORE INTO runs (run_id, study, cell, replicate, algo, env, seed, "
           "config_hash, config_toml, code_version, numerics_version, status) "
           "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 'pending')");
  for (const auto& r : mine) {
    ins.reset();
    ins.bind_all(r.run_id, r.study, r.cell, r.replicate, r.algo, r.env,
                 static_cast<std::int64_t>(r.seed), r.config_hash, r.config_toml,
                 std::string(code_version()), numerics_version())
        .run();
  }
  tx.commit();
}

std::optional<StoredRun> Store::find_run(const std::string& run_id) const {
  std::lock_guard lock(*mu_);
  Stmt s(db_,
         "SELECT status, iterations_done, seconds, checkpoint, study, cpu_seconds FROM runs "
         "WHERE run_id = ?");
  s.bind(1, run_id);
  if (!s.step()) return std::nullopt;
  StoredRun r;
  r.status = s.text(0);
  r.iterations_done = static_cast<int>(s.int64(1));
  r.seconds = s.is_null(2) ? 0.0 : s.real(2);
  if (!s.is_null(3)) r.checkpoint = s.text(3);
  r.owner_study = s.text(4);
  if (!s.is_null(5)) r.cpu_seconds = s.real(5);
  return r;
}

void Store::start_run(const std::string& run_id, const std::string& host, bool fresh) {
  std::lock_guard lock(*mu_);
  Transaction tx(db_);
  if (fresh) {
    for (const char* table : {"iterations", "diagnostics", "episodes"}) {
      Stmt d(db_, std::string("DELETE FROM ") + table + " WHERE run_id = ?");
      d.bind(1, run_id).run();
    }
    Stmt s(db_,
           "UPDATE runs SET status = 'running', host = ?, started_at = ?, finished_at = NULL, "
           "failure_reason = NULL, seconds = 0, cpu_seconds = 0, iterations_done = 0, "
           "checkpoint = NULL "
           "WHERE run_id = ?");
    s.bind_all(host, utc_now(), run_id).run();
  } else {
    Stmt s(db_,
           "UPDATE runs SET status = 'running', host = ?, "
           "started_at = coalesce(started_at, ?) WHERE run_id = ?");
    s.bind_all(host, utc_now(), run_id).run();
  }
  tx.commit();
}

}  // namespace codelevel::results
