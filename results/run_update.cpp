#include "results/run_update.h"

#include <string>
#include <variant>

#include "algos/iteration_fields.h"
#include "results/run_status.h"
#include "results/store_connection.h"

namespace codelevel::results {
namespace {

// ", ?" once per column.
std::string placeholders(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += ", ?";
  return s;
}

// The INSERT of one `iterations` row: run_id, then algos/iteration_fields.h's columns.
std::string iterations_insert_sql() {
  std::string columns;
  for (const auto& f : iteration_fields()) columns += ", " + std::string(f.name);
  return "INSERT INTO iterations (run_id" + columns + ") VALUES (?" +
         placeholders(iteration_fields().size()) + ")";
}

// The statistic columns of a `diagnostics` row ("mean_kl, max_kl, max_ratio").
std::string diagnostics_columns() {
  std::string columns;
  for (const auto& f : diagnostics_fields()) {
    columns += (columns.empty() ? "" : ", ") + std::string(f.name);
  }
  return columns;
}

}  // namespace

void Store::update_run(const RunUpdate& u) {
  std::lock_guard lock(*mu_);
  Transaction tx(db_);
  Stmt it(db_, iterations_insert_sql());
  Stmt dg(db_, "INSERT INTO diagnostics (run_id, iteration, batch, " + diagnostics_columns() +
                   ") VALUES (?, ?, ?" + placeholders(diagnostics_fields().size()) + ")");
  for (const auto& m : u.iterations) {
    it.reset();
    it.bind(1, u.run_id);
    int column = 2;
    for (const auto& f : iteration_fields()) {
      std::visit([&](auto* p) { it.bind(column++, *p); }, f.value(m));
    }
    it.run();
    if (m.has_diagnostics) {
      for (const auto& b : diagnostics_batches()) {
        dg.reset();
        dg.bind_all(u.run_id, m.iteration, std::string(b.name));
        int c = 4;
        for (const auto& f : diagnostics_fields())
          dg.bind(c++, static_cast<double>(f.value(b.stats(m))));
        dg.run();
      }
    }
  }
  Stmt ep(db_,
          "INSERT INTO episodes (run_id, idx, iteration, length, return, truncated) "
          "VALUES (?, ?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < u.episodes.size(); ++i) {
    const auto& e = u.episodes[i];
    ep.reset();
    ep.bind_all(u.run_id, u.first_episode_index + static_cast<int>(i), e.iteration, e.length, e.ret,
                e.truncated ? 1 : 0)
        .run();
  }
  Stmt s(db_,
         "UPDATE runs SET status = ?, failure_reason = ?, checkpoint = ?, iterations_done = ?, "
         "seconds = ?, cpu_seconds = ?, finished_at = ? WHERE run_id = ?");
  s.bind(1, u.status);
  if (is_status(u.status, RunStatus::kFailed)) {
    s.bind(2, u.failure_reason);
  } else {
    s.bind_null(2);
  }
  if (u.checkpoint) {
    s.bind_blob(3, *u.checkpoint);
  } else {
    s.bind_null(3);
  }
  s.bind(4, u.iterations_done).bind(5, u.seconds).bind(6, u.cpu_seconds);
  if (is_terminal(u.status)) {
    s.bind(7, utc_now());
  } else {
    s.bind_null(7);
  }
  s.bind(8, u.run_id).run();
  tx.commit();
}

}  // namespace codelevel::results
