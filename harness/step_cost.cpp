#include "harness/step_cost.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "algos/config_options.h"
#include "algos/trainer.h"
#include "common/numerics_version.h"
#include "common/thread_cpu_time.h"
#include "envs/task.h"
#include "results/run_records.h"

namespace codelevel::harness {
namespace {

using Key = std::pair<std::string, std::string>;

// Iterations in [from, to) with i % every == 0 (every > 0).
std::int64_t multiples_in(int from, int to, int every) {
  if (every <= 0 || to <= from) return 0;
  auto upto = [every](int n) {
    return n <= 0 ? 0 : (static_cast<std::int64_t>(n) - 1) / every + 1;
  };
  return upto(to) - upto(from);
}

// The CPU model name of /proc/cpuinfo ("unknown CPU" if absent).
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) break;
    std::string name = line.substr(colon + 1);
    while (!name.empty() && name.front() == ' ') name.erase(name.begin());
    for (char& c : name) {
      if (c == '\t') c = ' ';
    }
    return name;
  }
  return "unknown CPU";
}

// The cache file's calibrations for `key`.
std::map<Key, StepCost> read_cache(const std::string& path, const std::string& key) {
  std::map<Key, StepCost> out;
  if (path.empty()) return out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, '\t')) f.push_back(field);
    if (f.size() != 8 || f[0] != key) continue;
    StepCost c;
    c.step = f[1];
    c.env = f[2];
    try {
      c.rollout_per_env_step = std::stod(f[3]);
      c.gae_per_sample = std::stod(f[4]);
      c.value_per_sample_epoch = std::stod(f[5]);
      c.policy_per_unit = std::stod(f[6]);
      c.calibration_seconds = std::stod(f[7]);
    } catch (const std::exception&) {
      continue;  // a damaged line is measured again
    }
    out[{c.step, c.env}] = c;
  }
  return out;
}

// Appends `costs` under `key` to the cache file, keeping the lines of other keys and pairs.
void write_cache(const std::string& path, const std::string& key,
                 const std::map<Key, StepCost>& costs) {
  if (path.empty()) return;
  std::vector<std::string> kept;
  {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string k, step, env;
      std::getline(ss, k, '\t');
      std::getline(ss, step, '\t');
      std::getline(ss, env, '\t');
      if (k == key && costs.count({step, env})) continue;
      kept.push_back(line);
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    if (!out) return;
    for (const auto& l : kept) out << l << '\n';
    out.precision(17);
    for (const auto& [k, c] : costs) {
      out << key << '\t' << c.step << '\t' << c.env << '\t' << c.rollout_per_env_step << '\t'
          << c.gae_per_sample << '\t' << c.value_per_sample_epoch << '\t' << c.policy_per_unit
          << '\t' << c.calibration_seconds << '\n';
    }
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
}

}  // namespace

std::int64_t simulated_env_steps(const TrainConfig& config, int from, int to) {
  if (to <= from) return 0;
  const std::int64_t t = config.steps_per_iteration;
  return t * (to - from) + t * multiples_in(from, to, config.diagnostics_every);
}

double learned_rollout_factor(const std::string& step, const std::string& env) {
  const TaskInfo& info = task_info(env);
  return step == option_name(PolicyStep::kTrpo) ? info.rollout_factor_trpo
                                                : info.rollout_factor_ppo;
}

double predicted_seconds(const StepCost& cost, const TrainConfig& config, int from, int to) {
  if (to <= from) return 0.0;
  const double t = config.steps_per_iteration;
  const double iterations = to - from;
  const double policy_units = config.step == PolicyStep::kPpo ? config.ppo_epochs * t : t;
  const double update = cost.gae_per_sample * t +
                        cost.value_per_sample_epoch * config.value_epochs * t +
                        cost.policy_per_unit * policy_units;
  return learned_rollout_factor(std::string(option_name(config.step)), config.env) *
             cost.rollout_per_env_step *
             static_cast<double>(simulated_env_steps(config, from, to)) +
         update * iterations;
}

std::string step_cost_cache_path() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0') {
    return (std::filesystem::path(x) / "codelevel" / "step-costs.tsv").string();
  }
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') {
    return (std::filesystem::path(h) / ".cache" / "codelevel" / "step-costs.tsv").string();
  }
  return "";
}

std::string calibration_key() {
  return cpu_model() + " | numerics " + numerics_version() + " | least of " +
         std::to_string(kCalibrationRepeats);
}

namespace {

// One timing of `iterations` iterations of `config` from seed 0: the phases in wall clock and the
// iterations' thread CPU time.
struct PhaseTimes {
  double rollout = 0, gae = 0, value = 0, policy = 0, cpu = 0;
};

PhaseTimes time_phases(const TrainConfig& config) {
  Trainer trainer(config, 0);
  PhaseTimes p;
  while (!trainer.finished()) {
    const double i0 = thread_cpu_seconds();
    const IterationMetrics m = trainer.run_iteration();
    p.cpu += thread_cpu_seconds() - i0;
    p.rollout += m.seconds_rollout;
    p.gae += m.seconds_gae;
    p.value += m.seconds_value;
    p.policy += m.seconds_policy;
  }
  return p;
}

}  // namespace

StepCost measure_step_cost(const std::string& step, const std::string& env, int iterations) {
  const TrainConfig config = resolve_config(
      step, env, {"iterations=" + std::to_string(iterations), "diagnostics_every=0"});
  const double c0 = thread_cpu_seconds();
  // Every repeat does the same work (same seed); the one with the least CPU time was disturbed
  // least by the other processes on the machine.
  PhaseTimes best = time_phases(config);
  for (int r = 1; r < kCalibrationRepeats; ++r) {
    const PhaseTimes p = time_phases(config);
    if (p.cpu < best.cpu) best = p;
  }
  const double rollout = best.rollout, gae = best.gae, value = best.value, policy = best.policy,
               cpu = best.cpu;
  const double wall = rollout + gae + value + policy;
  // The phases are timed in wall clock; their shares of the iterations' thread CPU time are the
  // cost (robust to other processes on the machine).
  const double to_cpu = wall > 0 ? cpu / wall : 1.0;
  const double t = static_cast<double>(config.steps_per_iteration) * iterations;
  StepCost c;
  c.step = step;
  c.env = env;
  c.rollout_per_env_step = rollout * to_cpu / t;
  c.gae_per_sample = gae * to_cpu / t;
  c.value_per_sample_epoch = value * to_cpu / (t * config.value_epochs);
  c.policy_per_unit =
      policy * to_cpu / (config.step == PolicyStep::kPpo ? t * config.ppo_epochs : t);
  c.calibration_seconds = thread_cpu_seconds() - c0;
  return c;
}

std::map<Key, StepCost> calibrate_step_costs(const std::vector<Key>& needed, bool recalibrate,
                                             int iterations, std::vector<Key>* measured_now) {
  const std::string path = step_cost_cache_path();
  const std::string key = calibration_key();
  std::map<Key, StepCost> cached = recalibrate ? std::map<Key, StepCost>{} : read_cache(path, key);
  std::map<Key, StepCost> out, fresh;
  for (const auto& k : needed) {
    if (auto it = cached.find(k); it != cached.end()) {
      out[k] = it->second;
      continue;
    }
    if (out.count(k)) continue;
    const StepCost c = measure_step_cost(k.first, k.second, iterations);
    out[k] = c;
    fresh[k] = c;
    if (measured_now != nullptr) measured_now->push_back(k);
  }
  if (!fresh.empty()) write_cache(path, key, fresh);
  return out;
}

std::map<Key, StoreRate> store_rates(const results::Store& store, const std::string& host,
                                     const std::string& numerics) {
  std::map<Key, StoreRate> out;
  for (const results::StoredRunRecord& q : results::timed_finished_runs(store, host, numerics)) {
    TrainConfig config;
    try {
      config = parse_config_toml(q.config_toml, "stored config");
    } catch (const std::exception&) {
      continue;
    }
    const Key k{q.algo, q.env};
    const auto steps = simulated_env_steps(config, 0, q.iterations_done);
    if (steps <= 0) continue;
    StoreRate& r = out[k];
    r.seconds += q.cpu_seconds;
    r.env_steps += static_cast<double>(steps);
    ++r.runs;
  }
  return out;
}

}  // namespace codelevel::harness
