// `codelevel convert`: episode logs of another implementation (monitor.csv, CleanRL CSV) as a
// results directory that `codelevel import` loads (results/foreign_runs.h).
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>

#include "algos/train_config.h"
#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/data_path.h"
#include "common/error.h"
#include "results/foreign_runs.h"

namespace po = boost::program_options;

namespace codelevel::cli {

int run_convert(const Args& args) {
  po::options_description desc(
      "codelevel convert --format monitor|cleanrl --algo A --env E --implementation LABEL\n"
      "                  --steps S --study NAME --out DIR FILE...\n"
      "Writes the episode logs of another implementation, one agent per FILE, as a results\n"
      "directory (reference/results/README.md) of a study NAME with one cell A/E; then\n"
      "`codelevel import DIR --into S` and `codelevel report --store S --study\n"
      "DIR/studies/NAME.toml [--check --reference-store OURS --reference-study STUDY]`.\n"
      "Episodes are binned into iterations of --steps-per-iteration env steps by the step at\n"
      "which they ended, so final5, max and last100 mean what they mean for our runs");
  results::ForeignConversion c;
  std::string format;
  desc.add_options()("help,h", "show this help")("format", po::value(&format)->required(),
                                                 "monitor (baselines / Stable-Baselines3 "
                                                 "monitor.csv: r,l,t) | cleanrl (global_step, "
                                                 "episodic_return, episodic_length)")(
      "algo", po::value(&c.algo)->required(),
      "the preset whose cell the runs stand for (ppo, ...)")(
      "env", po::value(&c.env)->required(), "the env id of that cell (Hopper-v2, ...)")(
      "implementation", po::value(&c.implementation)->required(),
      "their label (e.g. sb3-ppo-2.3): runs' algo and numerics_version foreign:LABEL")(
      "run-env", po::value(&c.run_env), "their env id, for runs.csv (default: --env)")(
      "steps", po::value(&c.steps)->required(), "the env-step budget every agent trained for")(
      "steps-per-iteration", po::value(&c.steps_per_iteration)->default_value(2048),
      "env steps per iteration of the binning (ours: 2048)")(
      "time-limit", po::value(&c.time_limit)->default_value(1000),
      "an episode this long reached the time limit (0: none did)")(
      "paper-table", po::value(&c.paper_table),
      "the study's paper_table (a table of reference/paper/, e.g. table2)")(
      "study", po::value(&c.study)->required(), "the study's name")(
      "out", po::value(&c.out_dir)->required(),
      "the results directory, replaced whole (refused if it holds anything but an earlier "
      "conversion)")("files", po::value(&c.files)->composing(),
                     "input files (positional), one per agent");
  po::positional_options_description pos;
  pos.add("files", -1);
  po::variables_map vm;
  if (!parse_or_help(desc, pos, args, vm)) return 0;
  c.format = results::parse_foreign_format(format, "--format");
  // The cell must be one of ours: a preset and env id that resolve to a configuration.
  resolve_config(c.algo, c.env, {});
  if (!c.paper_table.empty() && (c.paper_table.find('/') != std::string::npos ||
                                 !std::filesystem::is_regular_file(
                                     data_path("reference/paper/" + c.paper_table + ".toml")))) {
    throw InputError("--paper-table '" + c.paper_table +
                     "': no such paper table in reference/paper/");
  }
  const results::ForeignSummary s = results::convert_foreign_runs(c);
  std::printf("converted %d file(s), %lld episodes, into %d iterations of %d env steps each: %s\n",
              s.runs, static_cast<long long>(s.episodes), s.iterations, c.steps_per_iteration,
              c.out_dir.c_str());
  return 0;
}

}  // namespace codelevel::cli
