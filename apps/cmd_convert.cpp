// `codelevel convert`: episode logs of another implementation (monitor.csv, CleanRL CSV) as a
// results directory that `codelevel import` loads (results/foreign_runs.h).
#include <boost/program_options.hpp>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "algos/train_config.h"
#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/printable.h"
#include "results/conversion_size.h"
#include "results/csv_text.h"
#include "results/ecosystem_export.h"
#include "results/foreign_runs.h"
#include "results/sb3_progress.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

// An input file named twice (the same path, or two paths of one file) would be two agents with the
// same episodes; refused, naming both arguments.
void refuse_repeated_files(const std::vector<std::string>& files) {
  std::vector<std::filesystem::path> seen;
  for (const std::string& f : files) {
    std::error_code ec;
    std::filesystem::path p = std::filesystem::weakly_canonical(f, ec);
    if (ec) p = std::filesystem::path(f).lexically_normal();
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (seen[i] == p) {
        throw InputError("input file '" + f + "' is '" + files[i] +
                         "' again: each file is given once (one agent's episodes)");
      }
    }
    seen.push_back(p);
  }
}

// --format sb3-progress: each file's last100 at the budget, as scores.json and scores.csv.
int write_progress_scores(const results::ForeignConversion& c, const std::string& score,
                          const std::string& out) {
  results::check_sb3_progress_score(score);
  if (out.empty()) {
    throw InputError("--format sb3-progress writes scores, not runs: give --scores-out DIR");
  }
  if (c.files.empty()) throw InputError("convert: no input files");
  const std::int64_t budget = c.cut_at_steps > 0 ? c.cut_at_steps : c.steps;
  if (budget < 1) throw InputError("--steps must be >= 1, got " + std::to_string(budget));
  std::vector<results::AgentScore> scores;
  for (std::size_t r = 0; r < c.files.size(); ++r) {
    const results::ProgressLast100 p = results::read_sb3_progress_last100(c.files[r], budget);
    scores.push_back(
        {c.implementation, c.env, c.files[r], static_cast<std::int64_t>(r), "last100", p.last100});
    std::printf(
        "%s: last100 %s at env step %lld (rollout/ep_rew_mean; %lld later row(s) left "
        "out)\n",
        c.files[r].c_str(), results::exact_number(p.last100).c_str(),
        static_cast<long long>(p.step), static_cast<long long>(p.later_rows));
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec || !std::filesystem::is_directory(out)) {
    throw InputError("--scores-out '" + out + "' is not a directory that can be created");
  }
  results::write_text(out + "/scores.json", results::rliable_scores_json(scores));
  results::write_text(out + "/scores.csv", results::scores_csv(scores));
  std::printf("wrote the last100 scores of %zu file(s) to %s/scores.json and scores.csv\n",
              scores.size(), out.c_str());
  return 0;
}

}  // namespace

int run_convert(const Args& args) {
  po::options_description desc(
      "codelevel convert --format monitor|cleanrl|tensorboard|wandb --algo A --env E\n"
      "                  --implementation LABEL --steps S [--cut-at-steps B] --study NAME\n"
      "                  --out DIR FILE...\n"
      "Writes the episode logs of another implementation as a results directory\n"
      "(reference/results/README.md) of a study NAME with one cell A/E; then\n"
      "`codelevel import DIR --into S` and `codelevel report --store S --study\n"
      "DIR/studies/NAME.toml [--check --reference-store OURS --reference-study STUDY]`.\n"
      "A monitor file is one env's: SB3's <n>.monitor.csv files of one directory are one agent\n"
      "(--group-by); any other file is one agent (a W&B export one per run). Episodes are binned\n"
      "into iterations of --steps-per-iteration env steps by the step at which they ended, so\n"
      "final5, max and last100 mean what they mean for our runs. A 1,000,000-step run is compared\n"
      "with our 488 x 2048 = 999,424 with --cut-at-steps 999424 (the episodes ending after it are\n"
      "dropped, and the study says how many). --format sb3-progress (progress.csv) holds only a\n"
      "100-episode running mean: with --scores-out it writes each file's last100 score");
  results::ForeignConversion c;
  std::string format;
  std::string grouping = "auto", score = "last100", scores_out;
  desc.add_options()("help,h", "show this help")(
      "format", po::value(&format)->required(),
      "monitor (baselines / Stable-Baselines3 monitor.csv: r,l,t) | cleanrl (global_step, "
      "episodic_return, episodic_length) | tensorboard (TensorBoard CSV export of "
      "charts/episodic_return: Wall time,Step,Value) | wandb (W&B panel CSV export of "
      "charts/episodic_return over global_step) | sb3-progress (progress.csv: last100 only)")(
      "algo", po::value(&c.algo)->required(),
      "the preset whose cell the runs stand for (ppo, ...)")(
      "env", po::value(&c.env)->required(), "the env id of that cell (Hopper-v2, ...)")(
      "implementation", po::value(&c.implementation)->required(),
      "their label (e.g. sb3-ppo-2.3): runs' algo and numerics_version foreign:LABEL")(
      "run-env", po::value(&c.run_env), "their env id, for runs.csv (default: --env)")(
      "steps", po::value(&c.steps),
      "the env-step budget every agent trained for (with --cut-at-steps: their nominal budget, "
      "stated in the study; SB3 trains on to the end of the rollout that passes it)")(
      "cut-at-steps", po::value(&c.cut_at_steps),
      "compare at this budget: drop the episodes that end after it (e.g. 999424 for a "
      "1000000-step run); the study and the runs state the cut")(
      "group-by", po::value(&grouping),
      "which monitor files are one agent: auto (a directory's <n>.monitor.csv files, SB3's "
      "vectorised envs; default) | dir (every directory's files) | file (each file)")(
      "allow-env-mismatch", po::bool_switch(&c.allow_env_mismatch),
      "convert a monitor file whose header's env_id is not --run-env (or --env's task)")(
      "wandb-step-is-env-step", po::bool_switch(&c.wandb_step_is_env_step),
      "a W&B export's Step column counts env steps (the run logged with step=global_step)")(
      "steps-per-iteration", po::value(&c.steps_per_iteration)->default_value(2048),
      "env steps per iteration of the binning (ours: 2048)")(
      "time-limit", po::value(&c.time_limit)->default_value(1000),
      "an episode this long reached the time limit (0: none did)")(
      "paper-table", po::value(&c.paper_table),
      "the study's paper_table (a table of reference/paper/, e.g. table2)")(
      "study", po::value(&c.study), "the study's name")(
      "score", po::value(&score),
      "sb3-progress only: the score written (last100, the one it holds; others are refused)")(
      "scores-out", po::value(&scores_out),
      "sb3-progress: the directory its scores.json and scores.csv are written to")(
      "out", po::value(&c.out_dir),
      "the results directory, replaced whole (refused if it holds anything but an earlier "
      "conversion)")("files", po::value(&c.files)->composing(),
                     "input files (positional), one per agent");
  po::positional_options_description pos;
  pos.add("files", -1);
  po::variables_map vm;
  if (!parse_or_help(desc, pos, args, vm)) return 0;
  c.format = results::parse_foreign_format(format, "--format");
  c.grouping = results::parse_foreign_grouping(grouping, "--group-by");
  if (!vm.count("steps") && !vm.count("cut-at-steps")) {
    throw InputError(
        "convert: --steps (their budget) or --cut-at-steps (the budget compared) is "
        "required");
  }
  if (vm.count("cut-at-steps") && c.cut_at_steps < 1) {
    throw InputError("--cut-at-steps must be >= 1, got " + std::to_string(c.cut_at_steps));
  }
  // The label is written into runs.csv, which import refuses with a control character in it.
  if (printable(c.implementation) != c.implementation) {
    throw InputError("--implementation '" + printable(c.implementation) +
                     "' holds a control character or invalid UTF-8");
  }
  refuse_repeated_files(c.files);
  // The cell must be one of ours: a preset and env id that resolve to a configuration.
  resolve_config(c.algo, c.env, {});
  if (c.format == results::ForeignFormat::sb3_progress) {
    return write_progress_scores(c, score, scores_out);
  }
  if (vm.count("score") || vm.count("scores-out")) {
    throw InputError(
        "--score and --scores-out are for --format sb3-progress; the episodes of "
        "this format give every score (codelevel export-scores after import)");
  }
  if (c.study.empty()) throw InputError("convert: --study is required");
  if (c.out_dir.empty()) throw InputError("convert: --out is required");
  // An absurd number of iteration rows is refused before any file is read.
  const std::int64_t budget = c.cut_at_steps > 0 ? c.cut_at_steps : c.steps;
  if (budget > 0 && c.steps_per_iteration > 0) {
    results::check_conversion_size(budget, c.steps_per_iteration, c.files.size());
  }
  if (!c.paper_table.empty() && (c.paper_table.find('/') != std::string::npos ||
                                 !std::filesystem::is_regular_file(
                                     data_path("reference/paper/" + c.paper_table + ".toml")))) {
    throw InputError("--paper-table '" + c.paper_table +
                     "': no such paper table in reference/paper/");
  }
  const results::ForeignSummary s = results::convert_foreign_runs(c);
  std::printf(
      "converted %d file(s) as %d agent(s), %lld episodes, into %d iterations of %d env steps "
      "each (budget %lld): %s\n",
      s.files, s.runs, static_cast<long long>(s.episodes), s.iterations, c.steps_per_iteration,
      static_cast<long long>(s.budget), c.out_dir.c_str());
  if (c.cut_at_steps > 0) {
    std::printf(
        "cut at env step %lld: dropped %lld episode(s) (%lld env steps) that ended after it, in "
        "%d of %d agent(s)%s\n",
        static_cast<long long>(c.cut_at_steps), static_cast<long long>(s.cut.episodes),
        static_cast<long long>(s.cut.episode_steps), s.runs_cut, s.runs,
        s.cut.episodes > 0
            ? (", the last ending at env step " + std::to_string(s.cut.last_end)).c_str()
            : "");
  }
  for (const std::string& note : s.notes) std::printf("%s\n", note.c_str());
  return 0;
}

}  // namespace codelevel::cli
