#include "results/imported_run.h"

#include <algorithm>
#include <map>

#include "results/csv_text.h"
#include "results/plain_text.h"
#include "results/real_text.h"
#include "results/run_status.h"

namespace codelevel::results {
namespace {

std::string differs(const std::string& what, const std::string& stored,
                    const std::string& imported) {
  return what + " stored '" + escaped_text(stored) + "', imported '" + escaped_text(imported) + "'";
}

std::string runs_row_difference(const Db& db, const ImportedRun& r) {
  Stmt s(db,
         "SELECT status, coalesce(failure_reason, ''), iterations_done, algo, env, seed, "
         "config_hash, config_toml, numerics_version FROM runs WHERE run_id = ?");
  s.bind(1, r.run_id);
  if (!s.step()) return "not in the store";
  const std::string reason = is_status(r.status, RunStatus::kFailed) ? r.failure_reason : "";
  const std::pair<std::string, std::pair<std::string, std::string>> fields[] = {
      {"status", {s.text(0), r.status}},
      {"failure_reason", {s.text(1), reason}},
      {"iterations_done", {std::to_string(s.int64(2)), std::to_string(r.iterations_done)}},
      {"algo", {s.text(3), r.algo}},
      {"env", {s.text(4), r.env}},
      {"seed", {std::to_string(static_cast<std::uint64_t>(s.int64(5))), std::to_string(r.seed)}},
      {"config_hash", {s.text(6), r.config_hash}},
      {"config_toml", {s.text(7), r.config_toml}},
      {"numerics_version", {s.text(8), r.numerics_version}},
  };
  for (const auto& [name, values] : fields) {
    if (values.first != values.second) return differs(name, values.first, values.second);
  }
  return "";
}

}  // namespace

std::string stored_run_difference(const Db& db, const ImportedRun& r) {
  if (std::string d = runs_row_difference(db, r); !d.empty()) return d;
  {
    Stmt q(db,
           "SELECT iteration, env_steps, mean_return, episodes FROM iterations WHERE run_id = ? "
           "ORDER BY iteration");
    q.bind(1, r.run_id);
    std::size_t k = 0;
    for (; q.step(); ++k) {
      if (k >= r.iterations.size())
        return "iteration " + std::to_string(q.int64(0)) + " only stored";
      const auto& x = r.iterations[k];
      const std::string at = "iteration " + std::to_string(x.iteration) + ": ";
      if (q.int64(0) != x.iteration) return at + "not stored";
      if (q.int64(1) != x.env_steps) {
        return differs(at + "env_steps", std::to_string(q.int64(1)), std::to_string(x.env_steps));
      }
      if (stored_real_text(q, 2) != real_text(x.mean_return)) {
        return differs(at + "mean_return", stored_real_text(q, 2), real_text(x.mean_return));
      }
      if (q.int64(3) != x.episodes) {
        return differs(at + "episodes", std::to_string(q.int64(3)), std::to_string(x.episodes));
      }
    }
    if (k != r.iterations.size()) return "iteration " + std::to_string(k) + " not stored";
  }
  {
    Stmt q(db,
           "SELECT iteration, batch, mean_kl, max_kl, max_ratio FROM diagnostics WHERE run_id = ? "
           "ORDER BY iteration, batch");
    q.bind(1, r.run_id);
    std::size_t k = 0;
    for (; q.step(); ++k) {
      const std::string key = "diagnostics (iteration " + std::to_string(q.int64(0)) + ", " +
                              escaped_text(q.text(1)) + ")";
      if (k >= r.diagnostics.size()) return key + " only stored";
      const auto& x = r.diagnostics[k];
      if (q.int64(0) != x.iteration || q.text(1) != x.batch) return key + " not imported";
      const double values[] = {x.mean_kl, x.max_kl, x.max_ratio};
      const char* names[] = {"mean_kl", "max_kl", "max_ratio"};
      for (int c = 0; c < 3; ++c) {
        if (stored_real_text(q, 2 + c) != real_text(values[c])) {
          return differs(key + " " + names[c], stored_real_text(q, 2 + c), real_text(values[c]));
        }
      }
    }
    if (k != r.diagnostics.size()) {
      return "diagnostics (iteration " + std::to_string(r.diagnostics[k].iteration) + ", " +
             escaped_text(r.diagnostics[k].batch) + ") not stored";
    }
  }
  {
    std::map<std::int64_t, const ImportedRun::Episode*> imported;
    for (const auto& e : r.episodes) imported[e.idx] = &e;
    Stmt q(db,
           "SELECT idx, iteration, length, return, truncated, "
           "idx > (SELECT max(idx) FROM episodes WHERE run_id = ?1) - ?2 FROM episodes "
           "WHERE run_id = ?1 ORDER BY idx");
    q.bind_all(r.run_id, kExportedRecentEpisodes);
    std::size_t matched = 0;
    while (q.step()) {
      const std::int64_t idx = q.int64(0);
      const std::string at = "episode " + std::to_string(idx) + ": ";
      const auto f = imported.find(idx);
      if (f == imported.end()) {
        if (q.int64(4) != 0 || q.int64(5) != 0) return at + "stored, not imported";
        continue;
      }
      const auto& x = *f->second;
      ++matched;
      if (q.int64(1) != x.iteration) {
        return differs(at + "iteration", std::to_string(q.int64(1)), std::to_string(x.iteration));
      }
      if (q.int64(2) != x.length) {
        return differs(at + "length", std::to_string(q.int64(2)), std::to_string(x.length));
      }
      if (stored_real_text(q, 3) != real_text(x.ret)) {
        return differs(at + "return", stored_real_text(q, 3), real_text(x.ret));
      }
      if (q.int64(4) != x.truncated) {
        return differs(at + "truncated", std::to_string(q.int64(4)), std::to_string(x.truncated));
      }
    }
    if (matched != r.episodes.size()) {
      for (const auto& e : r.episodes) {
        Stmt one(db, "SELECT 1 FROM episodes WHERE run_id = ? AND idx = ?");
        one.bind_all(r.run_id, e.idx);
        if (!one.step()) return "episode " + std::to_string(e.idx) + ": not stored";
      }
    }
  }
  return "";
}

}  // namespace codelevel::results
