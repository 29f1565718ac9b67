#include "harness/cost_estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <sstream>

#include "algos/config_options.h"
#include "common/numerics_version.h"
#include "results/run_status.h"

namespace codelevel::harness {
namespace {

using Key = std::pair<std::string, std::string>;

// A run left to train and the iteration it starts at.
struct Pending {
  const PlannedRun* run = nullptr;
  int from = 0;
  int slot = 0;
};

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// 1234567 -> "1,234,567".
std::string grouped(std::int64_t n) {
  std::string digits = std::to_string(n < 0 ? -n : n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return n < 0 ? "-" + out : out;
}

}  // namespace

double CostEstimate::total_seconds() const {
  return std::accumulate(run_seconds.begin(), run_seconds.end(), 0.0);
}

CostEstimate estimate_cost(const std::vector<PlannedRun>& runs,
                           const std::vector<const results::Store*>& stores,
                           const std::vector<int>& slot_of_run, const EstimateOptions& options) {
  CostEstimate e;
  e.planned = static_cast<int>(runs.size());
  std::vector<Pending> pending;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const PlannedRun& r = runs[i];
    const int slot = slot_of_run.empty() ? 0 : slot_of_run[i];
    const results::Store* store = slot < static_cast<int>(stores.size()) ? stores[slot] : nullptr;
    const std::optional<results::StoredRun> stored =
        store != nullptr ? store->find_run(r.run_id) : std::nullopt;
    if (stored && results::is_status(stored->status, results::RunStatus::kFinished)) {
      ++e.reused;
      continue;
    }
    if (stored && results::is_status(stored->status, results::RunStatus::kFailed)) {
      if (!options.retry_failed) {
        ++e.failed_skipped;
        continue;
      }
      pending.push_back({&r, 0, slot});
      continue;
    }
    const int from = stored && stored->checkpoint ? stored->iterations_done : 0;
    if (from > 0) ++e.resumed;
    pending.push_back({&r, std::min(from, r.config.iterations), slot});
  }
  e.to_train = static_cast<int>(pending.size());

  // Calibration: finished runs on this host first, measured costs for the rest.
  std::map<Key, StoreRate> rates;
  if (!options.measured_only) {
    std::set<const results::Store*> seen;
    for (const results::Store* s : stores) {
      if (s == nullptr || !seen.insert(s).second) continue;
      for (const auto& [k, r] : store_rates(*s, options.host, numerics_version())) {
        StoreRate& sum = rates[k];
        sum.seconds += r.seconds;
        sum.env_steps += r.env_steps;
        sum.runs += r.runs;
      }
    }
  }
  std::vector<Key> needed;
  for (const auto& p : pending) {
    if (rates.count({p.run->config.algo, p.run->config.env})) continue;
    const Key k{std::string(option_name(p.run->config.step)), p.run->config.env};
    if (std::find(needed.begin(), needed.end(), k) == needed.end()) needed.push_back(k);
  }
  std::vector<Key> measured_now;
  const std::map<Key, StepCost> costs = calibrate_step_costs(
      needed, options.recalibrate, options.calibration_iterations, &measured_now);

  std::map<Key, std::size_t> group_of;
  for (const auto& p : pending) {
    const TrainConfig& c = p.run->config;
    const Key algo_env{c.algo, c.env};
    const std::int64_t steps = simulated_env_steps(c, p.from, c.iterations);
    double seconds = 0.0;
    std::string source;
    if (auto it = rates.find(algo_env); it != rates.end()) {
      seconds = it->second.per_env_step() * static_cast<double>(steps);
      source = "store (" + std::to_string(it->second.runs) + " finished runs)";
    } else {
      const std::string step(option_name(c.step));
      seconds = predicted_seconds(costs.at({step, c.env}), c, p.from, c.iterations);
      source = "measured (" + step + ")";
    }
    auto [g, added] = group_of.try_emplace(algo_env, e.groups.size());
    if (added) e.groups.push_back(CostGroup{c.algo, c.env, 0, 0, 0, 0.0, source});
    CostGroup& group = e.groups[g->second];
    ++group.runs;
    group.iterations += c.iterations - p.from;
    group.env_steps += steps;
    group.seconds += seconds;
    e.run_seconds.push_back(seconds);
    e.run_slot.push_back(p.slot);
  }

  // Notes naming the calibration sources.
  bool any_store = false;
  for (const auto& g : e.groups) any_store = any_store || g.calibration.rfind("store", 0) == 0;
  if (any_store) {
    std::string line =
        "calibration: store: runs.cpu_seconds (training thread CPU time) per simulated env "
        "step of the finished runs trained on host " +
        options.host + " with numerics " + numerics_version() + ":";
    for (const auto& [k, r] : rates) {
      line += " " + k.first + "/" + k.second + " " + fmt("%.1f", 1e6 * r.per_env_step()) + " us (" +
              std::to_string(r.runs) + " runs);";
    }
    line.pop_back();
    e.notes.push_back(line);
  }
  if (!costs.empty()) {
    double measured_seconds = 0.0;
    for (const auto& k : measured_now) measured_seconds += costs.at(k).calibration_seconds;
    std::string line = "calibration: measured on this machine (" + calibration_key() +
                       "): " + std::to_string(options.calibration_iterations) +
                       " iterations of the ppo and trpo presets per task, diagnostics off, "
                       "thread CPU time per phase, the least of " +
                       std::to_string(kCalibrationRepeats) + " repeats;";
    if (!measured_now.empty()) {
      line += " " + std::to_string(measured_now.size()) + " measured now (" +
              fmt("%.1f", measured_seconds) + " s CPU)";
    }
    const std::size_t from_cache = costs.size() - measured_now.size();
    if (from_cache > 0) {
      line += std::string(measured_now.empty() ? "" : ",") + " " + std::to_string(from_cache) +
              " from the cache";
    }
    const std::string cache = step_cost_cache_path();
    line += cache.empty() ? " (no cache: neither XDG_CACHE_HOME nor HOME is set)"
                          : " (cache " + cache + ")";
    e.notes.push_back(line);
    for (const auto& [k, c] : costs) {
      e.notes.push_back(
          "  " + k.first + " " + k.second + ": rollout " +
          fmt("%.1f", 1e6 * c.rollout_per_env_step) + " us per env step (x " +
          fmt("%.2f", learned_rollout_factor(k.first, k.second)) +
          " for a learning policy), value " + fmt("%.3f", 1e6 * c.value_per_sample_epoch) +
          " us per sample-epoch, " +
          (k.first == option_name(PolicyStep::kPpo)
               ? "policy " + fmt("%.3f", 1e6 * c.policy_per_unit) + " us per sample-epoch"
               : "TRPO step " + fmt("%.3f", 1e6 * c.policy_per_unit) + " us per sample"));
    }
  }
  return e;
}

double makespan(std::vector<double> seconds, int workers) {
  if (seconds.empty()) return 0.0;
  std::sort(seconds.begin(), seconds.end(), std::greater<>());
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (int w = 0; w < std::max(1, workers); ++w) free_at.push(0.0);
  double end = 0.0;
  for (double s : seconds) {
    const double start = free_at.top();
    free_at.pop();
    free_at.push(start + s);
    end = std::max(end, start + s);
  }
  return end;
}

std::string duration_text(double seconds) {
  if (seconds < 60) return fmt("%.0f s", seconds);
  if (seconds < 3600) return fmt("%.0f min", seconds / 60);
  const double minutes = std::round(seconds / 60);
  const auto h = static_cast<std::int64_t>(minutes / 60);
  return std::to_string(h) + " h " + std::to_string(static_cast<int>(minutes - 60.0 * h)) + " min";
}

std::string cost_estimate_text(const CostEstimate& e) {
  std::ostringstream o;
  o << "runs: " << e.planned << " selected; " << e.reused << " finished in the store (reused), "
    << e.resumed << " resume from a checkpoint (remaining iterations only), " << e.failed_skipped
    << " failed and not retried; " << e.to_train << " to train\n";
  for (const auto& n : e.notes) o << n << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-11s %-12s %6s %11s %15s %12s %11s  %s\n", "algo", "task",
                "runs", "iterations", "env steps", "us/env step", "core-hours", "calibration");
  o << line;
  std::map<std::string, double> per_task;
  std::vector<std::string> task_order;
  for (const auto& g : e.groups) {
    std::snprintf(line, sizeof line, "%-11s %-12s %6d %11s %15s %12.1f %11.2f  %s\n",
                  g.algo.c_str(), g.env.c_str(), g.runs, grouped(g.iterations).c_str(),
                  grouped(g.env_steps).c_str(),
                  g.env_steps > 0 ? 1e6 * g.seconds / static_cast<double>(g.env_steps) : 0.0,
                  g.seconds / 3600.0, g.calibration.c_str());
    o << line;
    if (!per_task.count(g.env)) task_order.push_back(g.env);
    per_task[g.env] += g.seconds;
  }
  o << "core-hours per task:";
  for (const auto& t : task_order) o << " " << t << " " << fmt("%.2f", per_task[t] / 3600.0) << ";";
  if (task_order.empty()) o << " none;";
  o << " total " << fmt("%.2f", e.total_seconds() / 3600.0) << " core-hours ("
    << duration_text(e.total_seconds()) << " of one core)\n";
  return o.str();
}

}  // namespace codelevel::harness
