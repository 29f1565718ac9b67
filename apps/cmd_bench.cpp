// `codelevel bench ...`: performance measurements.
//   physics-limit  times a training run (Trainer::run_iteration) and the physics alone for the
//                  same number of simulated env steps with uniform random actions, interleaved
//                  iteration by iteration, and prints the ratio (wall clock and thread CPU time,
//                  median over repeats);
//   micro          runs the Google Benchmark micro-benchmarks (build-dir/bench/codelevel_bench);
//   peer           runs bench/peers/compare.py: our PPO/TRPO updates next to libtorch's and
//                  Python PyTorch's (whichever is installed; neither is a one-line error).
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "algos/real.h"
#include "algos/train_config.h"
#include "algos/trainer.h"
#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/fma_peak.h"
#include "common/rng.h"
#include "common/thread_cpu_time.h"
#include "envs/mujoco_task.h"
#include "envs/task.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

// Wall-clock and thread-CPU seconds of one timed section.
struct Timing {
  double wall = 0.0;
  double cpu = 0.0;
};

// Runs `f` once and returns its wall and CPU time.
template <typename F>
Timing timed(F&& f) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  f();
  Timing t;
  t.cpu = thread_cpu_seconds() - c0;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Uniform random action inside the control range.
void random_action(const TaskInfo& info, Rng& rng, std::vector<double>& a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    a[i] = rng.uniform(info.action_low[i], info.action_high[i]);
}

// Task::step with uniform random actions, resetting when an episode ends; run() continues the
// same episode stream across calls.
class EnvPhysics {
 public:
  EnvPhysics(const std::string& env, std::uint64_t seed)
      : task_(make_task(env)), rng_(derive_seed(seed, "bench_actions")) {
    task_->seed(seed);
    action_.resize(task_->info().act_dim);
    task_->reset();
  }
  // Times `steps` more env steps.
  Timing run(std::int64_t steps) {
    return timed([&] {
      for (std::int64_t s = 0; s < steps; ++s) {
        random_action(task_->info(), rng_, action_);
        const StepResult r = task_->step(action_);
        sink_ += r.reward;
        if (r.terminated || r.truncated) task_->reset();
      }
    });
  }
  // Whether every reward so far was finite.
  bool finite() const { return std::isfinite(sink_); }

 private:
  std::unique_ptr<Task> task_;
  Rng rng_;
  std::vector<double> action_;
  double sink_ = 0.0;
};

// The bare mj_step loop of the same model: frame_skip mj_step calls per env step on a private
// mjData, random ctrl per env step, mj_resetData + mj_forward every 1000 env steps.
class BarePhysics {
 public:
  BarePhysics(const std::string& env, std::uint64_t seed)
      : task_(make_task(env)), rng_(derive_seed(seed, "bench_actions")) {
    const auto* mt = dynamic_cast<const MujocoTask*>(task_.get());
    if (mt == nullptr) throw InputError(env + " is not a MuJoCo task");
    m_ = mt->model();
    frame_skip_ = static_cast<int>(std::lround(task_->info().dt / m_->opt.timestep));
    d_ = mj_makeData(m_);
    mj_resetData(m_, d_);
    mj_forward(m_, d_);
    action_.resize(task_->info().act_dim);
  }
  ~BarePhysics() { mj_deleteData(d_); }
  BarePhysics(const BarePhysics&) = delete;
  BarePhysics& operator=(const BarePhysics&) = delete;
  // Times `steps` more env steps' worth of mj_step calls.
  Timing run(std::int64_t steps) {
    return timed([&] {
      for (std::int64_t s = 0; s < steps; ++s) {
        random_action(task_->info(), rng_, action_);
        for (int i = 0; i < m_->nu; ++i) d_->ctrl[i] = action_[i];
        for (int k = 0; k < frame_skip_; ++k) mj_step(m_, d_);
        if (++done_ % 1000 == 0) {
          mj_resetData(m_, d_);
          mj_forward(m_, d_);
        }
      }
    });
  }

 private:
  std::unique_ptr<Task> task_;
  Rng rng_;
  const mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  int frame_skip_ = 1;
  std::int64_t done_ = 0;
  std::vector<double> action_;
};

// One repeat: the training run, each iteration followed by the physics alone (and the bare
// loop) for the env steps that iteration simulated, so that a drift of the machine's speed
// during the repeat affects both sides alike.
struct RepeatTiming {
  Timing trainer, physics, bare;
  double rollout = 0, gae = 0, value = 0, policy = 0;  // per-phase wall seconds (summed)
  std::int64_t simulated_steps = 0;                    // training + heldout env steps
};

RepeatTiming time_repeat(const TrainConfig& config, std::uint64_t seed,
                         std::uint64_t physics_seed) {
  Trainer trainer(config, seed);
  EnvPhysics physics(config.env, physics_seed);
  BarePhysics bare(config.env, physics_seed);
  RepeatTiming r;
  auto add = [](Timing& sum, const Timing& t) {
    sum.wall += t.wall;
    sum.cpu += t.cpu;
  };
  while (!trainer.finished()) {
    IterationMetrics m;
    add(r.trainer, timed([&] { m = trainer.run_iteration(); }));
    const std::int64_t steps =
        static_cast<std::int64_t>(config.steps_per_iteration) * (m.has_diagnostics ? 2 : 1);
    add(r.physics, physics.run(steps));
    add(r.bare, bare.run(steps));
    r.simulated_steps += steps;
    r.rollout += m.seconds_rollout;
    r.gae += m.seconds_gae;
    r.value += m.seconds_value;
    r.policy += m.seconds_policy;
  }
  if (!physics.finite()) std::fprintf(stderr, "warning: non-finite reward sum\n");
  return r;
}

// Multiply-adds of one sample's forward + backward pass through in -> hidden... -> out: every
// layer's product forward and its weight gradient, plus the input gradient of every layer but
// the first (the input needs none).
double mlp_multiply_adds(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  double macs = 0.0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const double layer = static_cast<double>(sizes[l]) * sizes[l + 1];
    macs += (l == 0 ? 2.0 : 3.0) * layer;
  }
  return macs;
}

std::filesystem::path binary_dir() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::current_path() : self.parent_path();
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string bench_binary() { return (binary_dir() / ".." / "bench" / "codelevel_bench").string(); }

int run_physics_limit(const Args& args) {
  po::options_description desc(
      "codelevel bench physics-limit: time a training run and the physics alone for the same\n"
      "number of simulated env steps (uniform random actions, Task::step with resets), and the\n"
      "bare mj_step loop of the same model; prints trainer / physics (one core, this thread)");
  std::string algo, env;
  int iterations = 0, repeats = 3;
  std::uint64_t seed = 0;
  std::vector<std::string> sets;
  desc.add_options()("help,h", "show this help")("algo", po::value(&algo)->default_value("ppo"),
                                                 "preset: ppo | ppo-m | ppo-noclip | trpo | ...")(
      "env", po::value(&env)->default_value("Hopper-v2"), "env id")(
      "iterations", po::value(&iterations),
      "training iterations per repeat (default: 10, Humanoid 4)")(
      "repeats", po::value(&repeats)->default_value(3), "repetitions; medians are reported")(
      "seed", po::value(&seed)->default_value(0), "agent seed")(
      "set", po::value(&sets)->composing(), "config override key=value (repeatable)");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  if (iterations <= 0) iterations = env.rfind("Humanoid", 0) == 0 ? 4 : 10;
  if (repeats < 1) throw InputError("--repeats must be >= 1");
  sets.push_back("iterations=" + std::to_string(iterations));
  const TrainConfig config = resolve_config(algo, env, sets);

  std::vector<double> tw, tc, pw, pc, bw, bc, rw, rc, roll, peaks;
  std::int64_t steps = 0;
  RepeatTiming last;
  std::printf("physics-limit %s %s: %d iterations x %d steps, %d repeats, seed %llu\n",
              algo.c_str(), env.c_str(), iterations, config.steps_per_iteration, repeats,
              static_cast<unsigned long long>(seed));
  std::printf("%-6s %12s %12s %12s %12s %12s %10s %10s\n", "repeat", "trainer_s", "trainer_cpu",
              "physics_s", "physics_cpu", "bare_mj_s", "ratio", "ratio_cpu");
  for (int r = 0; r < repeats; ++r) {
    last = time_repeat(config, seed, seed + 1000 + r);
    steps = last.simulated_steps;
    tw.push_back(last.trainer.wall);
    tc.push_back(last.trainer.cpu);
    pw.push_back(last.physics.wall);
    pc.push_back(last.physics.cpu);
    bw.push_back(last.bare.wall);
    bc.push_back(last.bare.cpu);
    rw.push_back(last.trainer.wall / last.physics.wall);
    rc.push_back(last.trainer.cpu / last.physics.cpu);
    roll.push_back(last.rollout);
    peaks.push_back(measure_fma_peak());  // after each repeat, so the VM's speed phases average in
    std::printf("%-6d %12.3f %12.3f %12.3f %12.3f %12.3f %10.3f %10.3f\n", r, last.trainer.wall,
                last.trainer.cpu, last.physics.wall, last.physics.cpu, last.bare.wall, rw.back(),
                rc.back());
    std::fflush(stdout);
  }
  const double mt = median(tw), mp = median(pw), mb = median(bw);
  std::printf("\nsimulated env steps per repeat: %lld (training %lld + heldout)\n",
              static_cast<long long>(steps),
              static_cast<long long>(config.iterations) * config.steps_per_iteration);
  std::printf("median trainer      %8.3f s wall %8.3f s cpu  (%.0f env steps/s)\n", mt, median(tc),
              static_cast<double>(steps) / mt);
  std::printf("median physics      %8.3f s wall %8.3f s cpu  (%.0f env steps/s, Task::step)\n", mp,
              median(pc), static_cast<double>(steps) / mp);
  std::printf("median bare mj_step %8.3f s wall %8.3f s cpu  (%.0f env steps/s)\n", mb, median(bc),
              static_cast<double>(steps) / mb);
  std::printf(
      "last run phases: rollout %.3f s, value+gae %.3f s, value step %.3f s, "
      "policy step %.3f s\n",
      last.rollout, last.gae, last.value, last.policy);
  // The rollout phase covers the training batches only; compare it per env step.
  const double train_share = static_cast<double>(config.iterations) * config.steps_per_iteration /
                             static_cast<double>(steps);
  std::printf(
      "ratio trainer/physics: %.3f (median of per-repeat ratios; cpu %.3f); "
      "trainer/bare mj_step: %.3f; rollout/physics per env step: %.3f\n",
      median(rw), median(rc), mt / mb, median(roll) / (mp * train_share));
  if (config.step == "ppo") {
    // The arithmetic of the PPO update (value epochs + policy epochs over every sample), to set
    // its measured time against the core's multiply-add rate.
    const TaskInfo info = make_task(env)->info();
    const double per_iteration =
        (config.value_epochs * mlp_multiply_adds(info.obs_dim, config.hidden_sizes, 1) +
         config.ppo_epochs * mlp_multiply_adds(info.obs_dim, config.hidden_sizes, info.act_dim)) *
        config.steps_per_iteration;
    std::printf(
        "PPO update arithmetic: %.3f G multiply-adds per iteration; measured value + policy "
        "steps %.1f ms per iteration = %.1f G multiply-adds/s (%s)\n",
        1e-9 * per_iteration, 1e3 * (last.value + last.policy) / config.iterations,
        1e-9 * per_iteration * config.iterations / (last.value + last.policy),
        real_precision_name());
    // The floor: those multiply-adds at the core's measured peak, everything else free.
    const double peak = median(peaks);
    const double physics_per_iteration = median(pc) / config.iterations;
    std::printf(
        "arithmetic floor: at this core's float32 FMA peak (%.1f G multiply-adds/s, median of "
        "one measurement per repeat) the update alone takes %.1f ms per iteration, so "
        "trainer/physics >= %.3f\n",
        1e-9 * peak, 1e3 * per_iteration / peak,
        1.0 + per_iteration / peak / physics_per_iteration);
  }
  return 0;
}

int run_micro(const Args& args) {
  const std::string bin = bench_binary();
  if (!std::filesystem::exists(bin)) {
    throw InputError("micro-benchmark binary not found at " + bin +
                     " (build the codelevel_bench target)");
  }
  std::string cmd = shell_quote(bin);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  std::fprintf(stderr, "codelevel bench micro: %s\n", cmd.c_str());
  std::fflush(stderr);
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
}

// The Python interpreter for torch_peer.py: $CODELEVEL_PEER_PYTHON, else Debian's /usr/bin/python3.
std::string peer_python() {
  const char* p = std::getenv("CODELEVEL_PEER_PYTHON");
  return p != nullptr && *p != '\0' ? p : "/usr/bin/python3";
}

// The libtorch peer binary: $CODELEVEL_LIBTORCH_PEER, else this build's
// bench/peers/codelevel_libtorch_peer (built when libtorch-dev is installed).
std::string libtorch_peer() {
  const char* p = std::getenv("CODELEVEL_LIBTORCH_PEER");
  if (p != nullptr && *p != '\0') return p;
  return (binary_dir() / ".." / "bench" / "peers" / "codelevel_libtorch_peer").string();
}

// Whether `python` runs and imports torch.
bool python_has_torch(const std::string& python) {
  if (access(python.c_str(), X_OK) != 0) return false;
  const std::string cmd = shell_quote(python) + " -c 'import torch' >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) && WEXITSTATUS(rc) == 0;
}

int run_peer(const Args& args) {
  const std::string python = peer_python();
  const std::string libtorch = libtorch_peer();
  const bool have_python = python_has_torch(python);
  const bool have_libtorch = access(libtorch.c_str(), X_OK) == 0;
  if (!have_python && !have_libtorch) {
    throw std::runtime_error(
        "no peer is installed: Python torch (Debian python3-torch, for " + python +
        ") and the libtorch peer (Debian libtorch-dev, then rebuild; expected at " + libtorch +
        "); install them with scripts/install-peers.sh");
  }
  const std::string runner = "/usr/bin/python3";
  if (access(runner.c_str(), X_OK) != 0) {
    throw std::runtime_error("bench peer runs bench/peers/compare.py with " + runner +
                             ", which is missing (Debian python3)");
  }
  const std::string bench = bench_binary();
  if (!std::filesystem::exists(bench)) {
    throw InputError("micro-benchmark binary not found at " + bench +
                     " (build the codelevel_bench target)");
  }
  if (!have_python) {
    std::fprintf(stderr,
                 "codelevel bench peer: Python torch is not installed for %s (Debian "
                 "python3-torch; scripts/install-peers.sh): that peer is skipped\n",
                 python.c_str());
  }
  if (!have_libtorch) {
    std::fprintf(stderr,
                 "codelevel bench peer: the libtorch peer is not built at %s (Debian "
                 "libtorch-dev, then rebuild; scripts/install-peers.sh): that peer is skipped\n",
                 libtorch.c_str());
  }
  std::string cmd = shell_quote(runner) + " " + shell_quote(data_path("bench/peers/compare.py")) +
                    " --bench " + shell_quote(bench);
  if (have_python) cmd += " --python " + shell_quote(python);
  if (have_libtorch) cmd += " --libtorch " + shell_quote(libtorch);
  for (const auto& a : args) cmd += " " + shell_quote(a);
  std::fprintf(stderr, "codelevel bench peer: %s\n", cmd.c_str());
  std::fflush(stderr);
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : 1;
}

void print_bench_usage() {
  std::cout << "usage: codelevel bench <subcommand> [options]\n\n"
               "  physics-limit  --algo A --env E [--iterations N] [--repeats R] [--set k=v]\n"
               "                 training run vs physics alone for the same env steps; ratio\n"
               "  micro [ARGS]   Google Benchmark micro-benchmarks (ARGS go to codelevel_bench,\n"
               "                 e.g. --benchmark_filter=Ppo); JSON in ./codelevel_bench.json\n"
               "  peer [ARGS]    ours vs the libtorch and Python PyTorch peers (PPO minibatch\n"
               "                 update, PPO iteration, TRPO step); ratios. Peers need\n"
               "                 libtorch-dev / python3-torch (scripts/install-peers.sh)\n";
}

}  // namespace

int run_bench(const Args& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    print_bench_usage();
    return args.empty() ? 2 : 0;
  }
  const Args rest(args.begin() + 1, args.end());
  if (args[0] == "physics-limit") return run_physics_limit(rest);
  if (args[0] == "micro") return run_micro(rest);
  if (args[0] == "peer") return run_peer(rest);
  throw InputError("unknown bench subcommand '" + args[0] + "' (physics-limit, micro, peer)");
}

}  // namespace codelevel::cli
