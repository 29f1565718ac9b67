#include "results/run_digest.h"

#include <cstdio>

#include "common/rng.h"
#include "results/statement_rows.h"
#include "results/store_connection.h"

namespace codelevel::results {
namespace {

// Appends every row of `sql` (bound to run_id) in a canonical text form.
void append_rows(const Db& db, const std::string& sql, const std::string& run_id,
                 std::string& out) {
  Stmt s(db, sql);
  s.bind(1, run_id);
  while (s.step()) {
    for (int c = 0; c < s.columns(); ++c) {
      switch (sqlite3_column_type(s.get(), c)) {
        case SQLITE_NULL:
          out += "N";
          break;
        case SQLITE_INTEGER:
          out += "I" + std::to_string(s.int64(c));
          break;
        case SQLITE_FLOAT: {
          char buf[40];
          std::snprintf(buf, sizeof(buf), "F%a", s.real(c));
          out += buf;
          break;
        }
        default: {
          const std::string t = s.text(c);
          out += "T" + std::to_string(t.size()) + ":" + t;
        }
      }
      out += '|';
    }
    out += '\n';
  }
  out += "--\n";
}

}  // namespace

std::string run_digest(const Store& store, const std::string& run_id) {
  const Db& db = store_connection(store);
  std::string text;
  append_rows(db,
              "SELECT run_id, algo, env, seed, config_hash, config_toml, numerics_version, status, "
              "failure_reason, iterations_done FROM runs WHERE run_id = ?",
              run_id, text);
  if (text == "--\n") return "";
  append_rows(db,
              "SELECT iteration, env_steps, mean_return, episodes, policy_loss, value_loss, "
              "entropy, mean_std, policy_lr, value_lr, kl_bound, trpo_accepted_step "
              "FROM iterations WHERE run_id = ? ORDER BY iteration",
              run_id, text);
  append_rows(db,
              "SELECT iteration, batch, mean_kl, max_kl, max_ratio FROM diagnostics "
              "WHERE run_id = ? ORDER BY iteration, batch",
              run_id, text);
  append_rows(db,
              "SELECT idx, iteration, length, return, truncated FROM episodes WHERE run_id = ? "
              "ORDER BY idx",
              run_id, text);
  char buf[20];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  return buf;
}

std::vector<RunDigest> store_digests(const Store& store, const std::string& study) {
  const Db& db = store_connection(store);
  Stmt s(db,
         "SELECT run_id, study, cell, replicate, status FROM runs "
         "WHERE ? = '' OR run_id IN (SELECT run_id FROM study_runs WHERE study = ?) "
         "ORDER BY run_id");
  s.bind_all(study, study);
  std::vector<RunDigest> out = statement_rows(s, [](const Stmt& row) {
    return RunDigest{.run_id = row.text(0),
                     .study = row.text(1),
                     .cell = row.text(2),
                     .replicate = static_cast<int>(row.int64(3)),
                     .status = row.text(4),
                     .digest = ""};
  });
  for (auto& d : out) d.digest = run_digest(store, d.run_id);
  return out;
}

}  // namespace codelevel::results
