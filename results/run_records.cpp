#include "results/run_records.h"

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
  std::vector<StoredRunRecord> out;
  Stmt s(store_connection(store),
         "SELECT run_id, cell, replicate, algo, env, seed, config_toml, iterations_done "
         "FROM runs WHERE numerics_version = ? AND iterations_done > 0 "
         "ORDER BY algo, env, replicate, cell, run_id");
  s.bind(1, version);
  while (s.step()) {
    StoredRunRecord t;
    t.run_id = s.text(0);
    t.cell = s.text(1);
    t.replicate = static_cast<int>(s.int64(2));
    t.algo = s.text(3);
    t.env = s.text(4);
    t.numerics_version = version;
    t.seed = static_cast<std::uint64_t>(s.int64(5));
    t.config_toml = s.text(6);
    t.iterations_done = static_cast<int>(s.int64(7));
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<StoredRunRecord> timed_finished_runs(const Store& store, const std::string& host,
                                                 const std::string& numerics) {
  std::vector<StoredRunRecord> out;
  std::lock_guard g(store_mutex(store));
  Stmt q(store_connection(store),
         "SELECT algo, env, seconds, iterations_done, config_toml, cpu_seconds FROM runs WHERE "
         "status = 'finished' AND host = ? AND numerics_version = ? AND cpu_seconds > 0");
  q.bind_all(host, numerics);
  while (q.step()) {
    StoredRunRecord r;
    r.algo = q.text(0);
    r.env = q.text(1);
    r.seconds = q.real(2);
    r.iterations_done = static_cast<int>(q.int64(3));
    r.config_toml = q.text(4);
    r.cpu_seconds = q.real(5);
    r.numerics_version = numerics;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace codelevel::results
