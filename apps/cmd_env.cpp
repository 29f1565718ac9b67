// `codelevel env list` and `codelevel env replay`.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "envs/action_sequence.h"
#include "envs/replay.h"
#include "envs/task.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

int env_list() {
  std::printf("%-12s %4s %4s  %-12s %s\n", "id", "obs", "act", "action", "flavor");
  for (const auto& id : task_ids()) {
    auto task = make_task(id);
    const auto& info = task->info();
    char bounds[32];
    std::snprintf(bounds, sizeof(bounds), "[%g, %g]", info.action_low[0], info.action_high[0]);
    std::printf("%-12s %4d %4d  %-12s %s\n", id.c_str(), info.obs_dim, info.act_dim, bounds,
                info.flavor_note.c_str());
  }
  return 0;
}

// Refuses an --out that is an SQLite database (a result store): the CSV would replace it.
void refuse_store_as_output(const std::string& out) {
  std::error_code ec;
  if (out.empty() || !std::filesystem::is_regular_file(out, ec)) return;
  static constexpr char kMagic[] = "SQLite format 3";  // with its NUL, the file's first 16 bytes
  char head[sizeof kMagic] = {};
  std::ifstream(out, std::ios::binary).read(head, sizeof head);
  if (std::equal(head, head + sizeof head, kMagic)) {
    throw InputError("--out '" + out +
                     "' is an SQLite database (a result store?); env replay writes a CSV and "
                     "does not replace it");
  }
}

int env_replay(const Args& args) {
  po::options_description desc(
      "codelevel env replay: step one episode under an open-loop action sequence and write CSV\n"
      "(step,reward,<terms>,terminated,truncated,obs_*; the reset is row 0)");
  std::string env, actions, out;
  int steps = 1000;
  double noise = -1.0;
  Seed seed;
  desc.add_options()("help,h", "show this help")("env", po::value(&env)->required(),
                                                 "env id (codelevel env list)")(
      "actions", po::value(&actions)->required(),
      "zero | sin (a_i(t) = 0.8 hi_i sin(0.05 t + 0.7 i)) | FILE.csv (one row per step)")(
      "steps", po::value(&steps), "maximum env steps (default 1000)")(
      "reset-noise", po::value(&noise), "reset noise half-width (default: the task's Gym value)")(
      "seed", po::value(&seed), "reset-noise seed (default 0)")(
      "out", po::value(&out), "output CSV file (default: standard output)");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  if (steps < 0) throw InputError("--steps must be >= 0, got " + std::to_string(steps));
  refuse_store_as_output(out);
  auto task = make_task(env);
  task->seed(seed.value);
  if (vm.count("reset-noise")) {
    if (!(noise >= 0.0)) throw InputError("--reset-noise must be >= 0");
    task->set_reset_noise(noise);
  }
  auto seq = ActionSequence::parse(actions, task->info().action_high);
  auto rows = replay_episode(*task, seq, steps);
  if (out.empty()) {
    write_replay_csv(task->info(), rows, std::cout);
  } else {
    std::ostringstream csv;
    write_replay_csv(task->info(), rows, csv);
    write_file_atomically(out, csv.str());
  }
  double ret = 0;
  for (const auto& r : rows) ret += r.result.reward;
  std::fprintf(stderr, "%s %s: %d steps, return %.10g, %s\n", env.c_str(), seq.name().c_str(),
               rows.back().step, ret,
               rows.back().result.terminated  ? "terminated"
               : rows.back().result.truncated ? "truncated"
                                              : "end of actions");
  return 0;
}

}  // namespace

int run_env(const Args& args) {
  const std::string usage =
      "usage: codelevel env list\n"
      "       codelevel env replay --env ID --actions zero|sin|FILE.csv [--steps N]\n"
      "                            [--reset-noise SCALE] [--seed S] [--out FILE.csv]\n";
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << usage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "list") {
    if (args.size() == 2 && (args[1] == "--help" || args[1] == "-h")) {
      std::cout << "codelevel env list: the task ids with their observation and action sizes, "
                   "action bounds and physics flavor (no options)\n";
      return 0;
    }
    if (args.size() > 1) throw InputError("env list takes no arguments, got '" + args[1] + "'");
    return env_list();
  }
  if (args[0] == "replay") return env_replay(Args(args.begin() + 1, args.end()));
  throw InputError("unknown env subcommand '" + args[0] + "' (list, replay)");
}

}  // namespace codelevel::cli
