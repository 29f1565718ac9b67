#include "results/run_records.h"

#include "results/statement_rows.h"
#include "results/store_connection.h"

namespace codelevel::results {

ReadSnapshot::ReadSnapshot(const Store& store) : store_(store) {
  store_connection(store_).exec("BEGIN");
}

ReadSnapshot::~ReadSnapshot() {
  try {
    store_connection(store_).exec("COMMIT");
  } catch (const StoreError&) {
    // A read transaction holds nothing to lose; the connection closes with the store.
  }
}

std::map<std::string, int> runs_per_numerics_version(const Store& store) {
  std::map<std::string, int> counts;
  Stmt s(store_connection(store),
         "SELECT numerics_version, count(*) FROM runs GROUP BY numerics_version");
  while (s.step()) counts[s.text(0)] = static_cast<int>(s.int64(1));
  return counts;
}

std::vector<StoredRunRecord> runs_with_iterations(const Store& store, const std::string& version) {
  Stmt s(store_connection(store),
         "SELECT run_id, cell, replicate, algo, env, seed, config_toml, iterations_done "
         "FROM runs WHERE numerics_version = ? AND iterations_done > 0 "
         "ORDER BY algo, env, replicate, cell, run_id");
  s.bind(1, version);
  return statement_rows(s, [&version](const Stmt& row) {
    return StoredRunRecord{.run_id = row.text(0),
                           .cell = row.text(1),
                           .replicate = static_cast<int>(row.int64(2)),
                           .algo = row.text(3),
                           .env = row.text(4),
                           .numerics_version = version,
                           .seed = static_cast<std::uint64_t>(row.int64(5)),
                           .config_toml = row.text(6),
                           .iterations_done = static_cast<int>(row.int64(7))};
  });
}

std::vector<StoredRunRecord> timed_finished_runs(const Store& store, const std::string& host,
                                                 const std::string& numerics) {
  std::lock_guard g(store_mutex(store));
  Stmt q(store_connection(store),
         "SELECT algo, env, seconds, iterations_done, config_toml, cpu_seconds FROM runs WHERE "
         "status = 'finished' AND host = ? AND numerics_version = ? AND cpu_seconds > 0");
  q.bind_all(host, numerics);
  return statement_rows(q, [&numerics](const Stmt& row) {
    return StoredRunRecord{.algo = row.text(0),
                           .env = row.text(1),
                           .numerics_version = numerics,
                           .config_toml = row.text(4),
                           .iterations_done = static_cast<int>(row.int64(3)),
                           .seconds = row.real(2),
                           .cpu_seconds = row.real(5)};
  });
}

}  // namespace codelevel::results
