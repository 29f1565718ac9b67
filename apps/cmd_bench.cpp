// `codelevel bench ...`: performance measurements.
//   physics-limit  (bench/physics_limit/physics_limit.h) times a training run and the physics alone
//   for the
//                  same number of simulated env steps with uniform random actions, interleaved
//                  iteration by iteration, and prints the ratio (wall clock and thread CPU time,
//                  median over repeats);
//   micro          runs the Google Benchmark micro-benchmarks (build-dir/bench/codelevel_bench);
//   peer           runs bench/peers/compare.py: our PPO/TRPO updates next to libtorch's and
//                  Python PyTorch's (whichever is installed; neither is a one-line error).
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "algos/real.h"
#include "algos/train_config.h"
#include "apps/cli_options.h"
#include "apps/commands.h"
#include "bench/physics_limit/physics_limit.h"
#include "common/algorithm_id.h"
#include "common/data_path.h"
#include "common/error.h"
#include "envs/task.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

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
  Seed seed_flag;
  std::vector<std::string> sets;
  std::string presets = "preset:";
  for (AlgorithmId a : kAllAlgorithms) {
    presets += (a == kAllAlgorithms.front() ? " " : " | ") + algorithm_id_text(a);
  }
  desc.add_options()("help,h", "show this help")(
      "algo", po::value(&algo)->default_value(algorithm_id_text(AlgorithmId::kPpo)),
      presets.c_str())("env", po::value(&env)->default_value("Hopper-v2"), "env id")(
      "iterations", po::value(&iterations),
      "training iterations per repeat (default: 10, Humanoid 4)")(
      "repeats", po::value(&repeats)->default_value(3), "repetitions; medians are reported")(
      "seed", po::value(&seed_flag)->default_value(Seed{}, "0"), "agent seed")(
      "set", po::value(&sets)->composing(), "config override key=value (repeatable)");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  const std::uint64_t seed = seed_flag.value;
  if (vm.count("iterations") && iterations < 1) {
    throw InputError("--iterations must be >= 1, got " + std::to_string(iterations));
  }
  if (!vm.count("iterations")) iterations = task_info(env).bench_iterations;
  if (repeats < 1) throw InputError("--repeats must be >= 1, got " + std::to_string(repeats));
  sets.push_back("iterations=" + std::to_string(iterations));
  const TrainConfig config = resolve_config(algo, env, sets);

  std::printf("physics-limit %s %s: %d iterations x %d steps, %d repeats, seed %llu\n",
              algo.c_str(), env.c_str(), iterations, config.steps_per_iteration, repeats,
              static_cast<unsigned long long>(seed));
  std::printf("%-6s %12s %12s %12s %12s %12s %10s %10s\n", "repeat", "trainer_s", "trainer_cpu",
              "physics_s", "physics_cpu", "bare_mj_s", "ratio", "ratio_cpu");
  const bench::PhysicsLimitResult res =
      bench::run_physics_limit(config, repeats, seed, [](int r, const bench::RepeatTiming& t) {
        std::printf("%-6d %12.3f %12.3f %12.3f %12.3f %12.3f %10.3f %10.3f\n", r, t.trainer.wall,
                    t.trainer.cpu, t.physics.wall, t.physics.cpu, t.bare.wall,
                    t.trainer.wall / t.physics.wall, t.trainer.cpu / t.physics.cpu);
        std::fflush(stdout);
      });
  const bench::RepeatTiming& last = res.repeats.back();
  const std::int64_t steps = last.simulated_steps;
  const double mt = res.trainer_wall, mp = res.physics_wall, mb = res.bare_wall;
  std::printf("\nsimulated env steps per repeat: %lld (training %lld + heldout)\n",
              static_cast<long long>(steps),
              static_cast<long long>(config.iterations) * config.steps_per_iteration);
  std::printf("median trainer      %8.3f s wall %8.3f s cpu  (%.0f env steps/s)\n", mt,
              res.trainer_cpu, static_cast<double>(steps) / mt);
  std::printf("median physics      %8.3f s wall %8.3f s cpu  (%.0f env steps/s, Task::step)\n", mp,
              res.physics_cpu, static_cast<double>(steps) / mp);
  std::printf("median bare mj_step %8.3f s wall %8.3f s cpu  (%.0f env steps/s)\n", mb,
              res.bare_cpu, static_cast<double>(steps) / mb);
  std::printf(
      "last run phases: rollout %.3f s, value+gae %.3f s, value step %.3f s, "
      "policy step %.3f s\n",
      last.rollout, last.gae, last.value, last.policy);
  std::printf(
      "ratio trainer/physics: %.3f (median of per-repeat ratios; cpu %.3f); "
      "trainer/bare mj_step: %.3f; rollout/physics per env step: %.3f\n",
      res.ratio_wall, res.ratio_cpu, mt / mb, res.rollout / (mp * res.train_share));
  if (res.update_multiply_adds > 0) {
    // The PPO update's arithmetic against its measured time and the core's multiply-add rate.
    const double per_iteration = res.update_multiply_adds;
    std::printf(
        "PPO update arithmetic: %.3f G multiply-adds per iteration; measured value + policy "
        "steps %.1f ms per iteration = %.1f G multiply-adds/s (%s)\n",
        1e-9 * per_iteration, 1e3 * (last.value + last.policy) / config.iterations,
        1e-9 * per_iteration * config.iterations / (last.value + last.policy),
        real_precision_name());
    // The floor: those multiply-adds at the core's measured peak, everything else free.
    const double peak = res.fma_peak;
    const double physics_per_iteration = res.physics_cpu / config.iterations;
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

// What `bench peer --help` prints (compare.py's own options, without needing a peer installed).
void print_peer_usage() {
  std::cout
      << "usage: codelevel bench peer [--reps N] [--json FILE]\n"
         "Runs bench/peers/compare.py: our PPO minibatch update, PPO iteration and TRPO step\n"
         "next to the libtorch peer (Debian libtorch-dev, then rebuild) and the Python\n"
         "PyTorch peer (Debian python3-torch); a missing peer is skipped with a note, and\n"
         "with neither the command exits 1 (scripts/install-peers.sh installs them):\n"
         "  --reps N       repetitions of each measurement (default 3)\n"
         "  --json FILE    also write the table as JSON to FILE\n";
}

int run_peer(const Args& args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    print_peer_usage();
    return 0;
  }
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
