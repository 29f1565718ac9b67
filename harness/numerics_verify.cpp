#include "harness/numerics_verify.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "algos/train_config.h"
#include "algos/trainer.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "harness/divergence_check.h"
#include "results/run_records.h"
#include "results/run_status.h"
#include "results/run_update.h"

namespace codelevel::harness {
namespace {

// "a (3 runs), b (1 run)": the versions a store holds, for error messages.
std::string list_versions(const std::map<std::string, int>& counts) {
  std::string out;
  for (const auto& [v, n] : counts) {
    if (!out.empty()) out += ", ";
    out += "'" + v + "' (" + std::to_string(n) + (n == 1 ? " run)" : " runs)");
  }
  return out;
}

// The runs of `version` with stored iterations, ordered by algo, env, replicate, cell, run_id.
std::vector<VerifyTarget> stored_runs(const results::Store& store, const std::string& version) {
  std::vector<VerifyTarget> out;
  for (const results::StoredRunRecord& s : results::runs_with_iterations(store, version)) {
    VerifyTarget t;
    static_cast<results::StoredRunRecord&>(t) = s;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace

VerifyPlan plan_numerics_verify(const VerifyOptions& o) {
  if (o.iterations < 1) {
    throw InputError("--iterations must be at least 1, got " + std::to_string(o.iterations));
  }
  if (o.runs_per_pair < 1) {
    throw InputError("--runs must be at least 1, got " + std::to_string(o.runs_per_pair));
  }
  if (o.jobs < 1) throw InputError("--jobs must be at least 1, got " + std::to_string(o.jobs));
  if (o.version && o.version->empty()) throw InputError("--version must not be empty");
  const results::Store store = results::Store::open_existing(o.store_path, false);
  // One read snapshot: a sweep writing meanwhile changes nothing we read.
  const results::ReadSnapshot snapshot(store);
  const std::string where = "store '" + o.store_path + "'";
  const std::map<std::string, int> counts = results::runs_per_numerics_version(store);
  if (counts.empty()) throw InputError(where + " has no runs");
  VerifyPlan plan;
  const std::string raw = raw_numerics_version();
  if (o.version) {
    if (counts.count(*o.version) == 0) {
      throw InputError(where + " has no runs of numerics version '" + *o.version + "' (it holds " +
                       list_versions(counts) + ")");
    }
    plan.versions.push_back(*o.version);
  } else {
    // Versions this build computes or is already proven equal to have nothing left to prove.
    const std::string mine = numerics_version();
    for (const auto& [v, n] : counts) {
      if (v != raw && v != mine) plan.versions.push_back(v);
    }
    if (plan.versions.empty()) {
      const std::string v = counts.count(mine) ? mine : raw;
      throw InputError(where + " holds only runs of this build's numerics version '" + v +
                       "' (pass --version " + v + " to verify them anyway)");
    }
  }
  const std::string k = std::to_string(o.iterations);
  for (const std::string& version : plan.versions) {
    const auto runs = stored_runs(store, version);
    if (runs.empty()) {
      throw InputError(where + ": no run of numerics version '" + version +
                       "' has any iteration stored");
    }
    for (std::size_t i = 0; i < runs.size();) {
      std::size_t end = i;
      int most = 0, taken = 0;
      for (; end < runs.size() && runs[end].algo == runs[i].algo && runs[end].env == runs[i].env;
           ++end) {
        most = std::max(most, runs[end].iterations_done);
        if (runs[end].iterations_done >= o.iterations && taken < o.runs_per_pair) {
          plan.runs.push_back(runs[end]);
          ++taken;
        }
      }
      if (taken == 0) {
        throw InputError("--iterations " + k + ": no run of " + runs[i].algo + "/" + runs[i].env +
                         " (numerics version '" + version + "') in " + where + " has " + k +
                         " iterations stored (most: " + std::to_string(most) + ")");
      }
      i = end;
    }
  }
  for (auto& t : plan.runs) t.stored = results::read_stored_rows(store, t.run_id, o.iterations);
  return plan;
}

VerifyResult verify_run(const VerifyTarget& target, int iterations) {
  VerifyResult r;
  r.target = target;
  results::StoredRows recomputed;
  std::string diverged;  // why the recomputation stopped early
  int completed = 0;
  try {
    TrainConfig config =
        parse_config_toml(target.config_toml, "runs.config_toml of " + target.run_id);
    config.validate();
    Trainer trainer(config, target.seed);
    results::RunUpdate u;
    u.run_id = target.run_id;
    u.status = results::run_status_text(results::RunStatus::kRunning);
    for (; completed < iterations && !trainer.finished(); ++completed) {
      IterationMetrics m;
      try {
        m = trainer.run_iteration();
        diverged = divergence_reason(m);
      } catch (const DivergenceError& e) {
        diverged = e.what();
      }
      if (!diverged.empty()) break;
      u.iterations.push_back(m);
    }
    for (const auto& e : trainer.episodes()) {
      if (e.iteration < completed) u.episodes.push_back(e);
    }
    u.iterations_done = completed;
    results::Store scratch = results::Store::open_scratch();
    scratch.update_run(u);  // the rows exactly as a sweep stores them
    recomputed = results::read_stored_rows(scratch, target.run_id, iterations);
  } catch (const InputError& e) {
    r.difference = std::string("this build cannot rebuild the run: ") + e.what();
    return r;
  }
  // After a divergence, the iterations before it first: a difference there explains it.
  results::RowComparison c = results::compare_stored_rows(
      target.stored, recomputed, diverged.empty() ? iterations : completed);
  if (c.difference.empty() && !diverged.empty()) {
    c.difference = "iteration " + std::to_string(completed) + ": the recomputation diverged (" +
                   diverged + "), the stored run did not";
  }
  r.difference = c.difference;
  r.compared = c.compared;
  r.not_stored = c.not_stored;
  r.identical = r.difference.empty();
  return r;
}

std::vector<VerifyResult> verify_numerics(
    const VerifyPlan& plan, int iterations, int jobs,
    const std::function<void(const VerifyResult&)>& on_result) {
  const std::size_t n = plan.runs.size();
  std::vector<VerifyResult> results(n);
  std::vector<bool> done(n, false);
  std::size_t reported = 0;
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      VerifyResult r;
      try {
        r = verify_run(plan.runs[i], iterations);
      } catch (...) {
        std::lock_guard lock(mu);
        if (!error) error = std::current_exception();
        next = n;
        return;
      }
      std::lock_guard lock(mu);
      results[i] = std::move(r);
      done[i] = true;
      for (; reported < n && done[reported] && !error; ++reported) {
        if (on_result) on_result(results[reported]);
      }
    }
  };
  std::vector<std::thread> pool;
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), n);
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return results;
}

}  // namespace codelevel::harness
