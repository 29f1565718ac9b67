// `codelevel slurm`: writes an sbatch array job that runs a study's shards into per-shard stores.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <vector>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "apps/estimate_flags.h"
#include "common/error.h"
#include "harness/cost_estimate.h"
#include "harness/run_plan.h"
#include "harness/slurm_script.h"
#include "results/store.h"
#include "results/study.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

// --estimate: the cost of the array job, each task reusing what its shard store in `dir` holds.
int print_estimate(const results::Study& study, const std::vector<harness::PlannedRun>& plan,
                   int shards, int cpus, const std::string& dir, const EstimateFlags& flags) {
  std::vector<std::optional<results::Store>> stores(shards);
  std::vector<const results::Store*> store_ptrs(shards, nullptr);
  int present = 0;
  for (int k = 1; k <= shards; ++k) {
    const std::string path =
        dir + "/shard-" + std::to_string(k) + "-of-" + std::to_string(shards) + ".db";
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    stores[k - 1] = results::Store::open_existing(path, false);
    store_ptrs[k - 1] = &*stores[k - 1];
    ++present;
  }
  std::vector<int> slot_of_run;
  for (const auto& r : plan) slot_of_run.push_back(r.index % shards);
  const harness::CostEstimate e =
      harness::estimate_cost(plan, store_ptrs, slot_of_run, flags.options(false));
  std::printf(
      "estimate for study %s%s as %d array tasks x %d CPUs (nothing is submitted, trained or "
      "written); shard stores %s/shard-K-of-%d.db: %d of %d present\n",
      study.name.c_str(), study.reduced ? " (reduced)" : "", shards, cpus, dir.c_str(), shards,
      present, shards);
  std::printf("%s", harness::cost_estimate_text(e).c_str());
  double wall = 0.0;
  for (int k = 0; k < shards; ++k) {
    std::vector<double> mine;
    for (std::size_t i = 0; i < e.run_seconds.size(); ++i) {
      if (e.run_slot[i] == k) mine.push_back(e.run_seconds[i]);
    }
    wall = std::max(wall, harness::makespan(mine, cpus));
  }
  std::printf(
      "wall time: %s for the slowest of the %d tasks (longest run first on %d CPUs each, "
      "calibrated on this machine; a cluster node's cores may differ); allocation %d x %d CPUs "
      "x that = %.2f core-hours\n",
      harness::duration_text(wall).c_str(), shards, cpus, shards, cpus,
      shards * cpus * wall / 3600.0);
  std::printf(
      "suggested --time %s (1.5 x the slowest task's wall time, whole hours, at least 1; without "
      "--time the script asks for %s, and a task stopped by its limit resumes when resubmitted)\n",
      harness::suggested_slurm_time(wall).c_str(), harness::kDefaultSlurmTime);
  return 0;
}

}  // namespace

int run_slurm(const Args& args) {
  po::options_description desc(
      "codelevel slurm: print an sbatch array job (tasks 1..N) whose task K runs\n"
      "`codelevel sweep --shard K/N` into DIR/shard-K-of-N.db. Afterwards:\n"
      "  codelevel merge DIR/shard-*-of-N.db --into results.db\n"
      "--estimate: the runs left (after reuse of the shard stores in DIR), their predicted\n"
      "core-hours and the wall time of the array job, without writing anything");
  std::string study_arg, out_dir = ".", time_limit = harness::kDefaultSlurmTime, partition, mem,
                         account, qos;
  std::vector<std::string> sbatch_lines;
  int shards = 0, cpus = 1, checkpoint_every = 10;
  StudyOverrideFlags flags;
  EstimateFlags estimate;
  desc.add_options()("help,h", "show this help")("study", po::value(&study_arg)->required(),
                                                 "study name or path to a .toml file")(
      "shards", po::value(&shards)->required(), "number of array tasks N");
  flags.add_to(desc);
  desc.add_options()("cpus-per-task", po::value(&cpus),
                     "CPUs per array task = sweep --jobs (default 1)")(
      "dir", po::value(&out_dir),
      "directory for shard stores and logs, created if missing (default .)")(
      "time", po::value(&time_limit),
      "Slurm --time limit per task (default 24:00:00; --estimate suggests one)")(
      "partition", po::value(&partition), "Slurm partition")("mem", po::value(&mem),
                                                             "Slurm --mem per task, e.g. 4G")(
      "account", po::value(&account), "Slurm --account to charge")("qos", po::value(&qos),
                                                                   "Slurm --qos")(
      "sbatch-line", po::value(&sbatch_lines)->composing(),
      "an extra #SBATCH option, e.g. '--gres=gpu:1' or '--constraint=avx2' (repeatable)")(
      "checkpoint-every", po::value(&checkpoint_every), "sweep --checkpoint-every (default 10)");
  estimate.add_to(desc);
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  if (shards < 1) throw InputError("--shards must be >= 1, got " + std::to_string(shards));
  if (cpus < 1) throw InputError("--cpus-per-task must be >= 1, got " + std::to_string(cpus));
  if (checkpoint_every < 1) throw InputError("--checkpoint-every must be >= 1");

  // Validate everything now, so a bad study fails here rather than in N tasks.
  results::Study study = load_study_to_train(study_arg);
  results::apply_overrides(study, flags.overrides(vm));
  harness::SlurmJob job;
  job.sweep_args = flags.sweep_args(vm);
  const auto plan = harness::plan_study(study);
  if (shards > static_cast<int>(plan.size())) {
    throw InputError("--shards " + std::to_string(shards) + " exceeds the study's " +
                     std::to_string(plan.size()) + " runs");
  }
  job.sweep_args.insert(job.sweep_args.end(),
                        {"--checkpoint-every", std::to_string(checkpoint_every), "--quiet"});

  std::error_code ec;
  job.binary = std::filesystem::canonical("/proc/self/exe", ec).string();
  if (ec) throw InputError("cannot locate the codelevel executable: " + ec.message());
  const bool is_path = study_arg.size() > 5 && study_arg.ends_with(".toml");
  job.study = is_path ? std::filesystem::absolute(study_arg).string() : study_arg;
  job.study_name = study.name;
  job.shards = shards;
  job.cpus_per_task = cpus;
  job.out_dir = std::filesystem::absolute(out_dir).lexically_normal().string();
  while (job.out_dir.size() > 1 && job.out_dir.back() == '/') job.out_dir.pop_back();
  // --estimate writes nothing: a missing --dir holds no shard store yet.
  if (estimate.estimate) return print_estimate(study, plan, shards, cpus, job.out_dir, estimate);
  job.time_limit = time_limit;
  job.partition = partition;
  job.mem = mem;
  job.account = account;
  job.qos = qos;
  job.sbatch_lines = sbatch_lines;
  harness::validate_slurm_job(job);
  if (std::filesystem::exists(out_dir, ec) && !std::filesystem::is_directory(out_dir, ec)) {
    throw InputError("--dir '" + out_dir + "' is not a directory");
  }
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError("--dir '" + out_dir + "' cannot be created: " + ec.message());
  if (const char* d = std::getenv("CODELEVEL_DATA_DIR"); d != nullptr && *d != '\0') {
    job.data_dir = std::filesystem::absolute(d).string();
  }
  std::cout << harness::slurm_script(job);
  return 0;
}

}  // namespace codelevel::cli
