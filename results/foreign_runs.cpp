#include "results/foreign_runs.h"
#include "results/run_identity.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "results/csv_text.h"
#include "results/foreign_env_check.h"
#include "results/foreign_fields.h"
#include "results/monitor_header.h"
#include "results/results_export.h"
#include "results/results_names.h"
#include "results/run_status.h"
#include "results/study.h"
#include "results/tensorboard_csv.h"
#include "results/wandb_export.h"
#include "stats/scores.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

// The paper's budget, 488 iterations of 2048 env steps: a study with fewer steps is reduced.
constexpr std::int64_t kPaperSteps = 488LL * 2048;

// A monitor file's episodes: the running sum of the lengths is the env step each ended at.
std::vector<ForeignEpisode> read_monitor(const CsvTable& t) {
  const int r = required_foreign_column(t, {"r"}), l = required_foreign_column(t, {"l"});
  const int time = t.column("t", false);
  std::vector<ForeignEpisode> out;
  std::int64_t steps = 0;
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    ForeignEpisode e;
    e.ret = finite_foreign_field(t, i, r, "return r");
    e.length = count_foreign_field(t, i, l, "length l");
    if (time >= 0) e.time = finite_foreign_field(t, i, time, "time t");
    steps += e.length;
    e.end_step = steps;
    out.push_back(e);
  }
  return out;
}

std::vector<ForeignEpisode> read_cleanrl(const CsvTable& t) {
  const int step = required_foreign_column(t, {"global_step"});
  const int ret = required_foreign_column(t, {"episodic_return", "charts/episodic_return"});
  const int len = required_foreign_column(t, {"episodic_length", "charts/episodic_length"});
  std::vector<ForeignEpisode> out;
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    // openrlbenchmark's run_df.csv has a row per logged step; rows of other metrics leave the
    // episode columns empty.
    if (empty_foreign_field(t.records[i][ret])) continue;
    ForeignEpisode e;
    e.ret = finite_foreign_field(t, i, ret, "episodic_return");
    e.length = count_foreign_field(t, i, len, "episodic_length");
    e.end_step = count_foreign_field(t, i, step, "global_step");
    if (!out.empty() && e.end_step < out.back().end_step) {
      throw InputError(foreign_at(t, i) + ": global_step " + t.records[i][step] + " is below the " +
                       std::to_string(out.back().end_step) + " of an earlier episode");
    }
    out.push_back(e);
  }
  return out;
}

// Refuses a file of a format that is not read, by its name or its first bytes, naming those read.
void refuse_unread_format(const std::string& path, const std::string& text) {
  const std::string name = fs::path(path).filename().string();
  std::string what;
  if (name.find("tfevents") != std::string::npos) {
    what = "a TensorBoard event file is not read (export its charts/episodic_return as CSV)";
  } else if (name.ends_with(".npz")) {
    what = "SB3's evaluations.npz (evaluation returns in a NumPy archive) is not read";
  } else if (text.rfind("PK\x03\x04", 0) == 0) {
    what = "a zip archive is not read";
  } else if (text.find('\0') != std::string::npos) {
    what = "a binary file is not read";
  }
  if (!what.empty())
    throw InputError(path + ": " + what + "; formats read: " + foreign_formats_read());
}

// The format's name as --format takes it.
const char* format_name(ForeignFormat f) {
  switch (f) {
    case ForeignFormat::monitor:
      return "monitor.csv";
    case ForeignFormat::cleanrl:
      return "CleanRL CSV";
    case ForeignFormat::tensorboard:
      return "TensorBoard CSV";
    case ForeignFormat::wandb:
      return "W&B panel CSV";
    case ForeignFormat::sb3_progress:
      return "SB3 progress.csv";
  }
  return "";
}

// "a, b and c" of the last `count` files of `sources`.
std::string file_list(const std::vector<std::string>& sources) {
  std::string out;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == sources.size() ? " and " : ", ") + sources[i];
  }
  return out;
}

// Refuses returns whose magnitudes sum to inf: every mean of them (an iteration's, last100's)
// would overflow, however finite each return is.
void check_summable(const std::vector<ForeignEpisode>& episodes, const std::string& source) {
  double sum = 0.0;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    sum += std::fabs(episodes[i].ret);
    if (!std::isfinite(sum)) {
      throw InputError(source + ": the returns' sum overflows to inf at episode " +
                       std::to_string(i) + " (return " + exact_number(episodes[i].ret) +
                       "); no mean of them is finite");
    }
  }
}

// --out is replaced whole: refuse a directory that holds anything but an earlier conversion (a
// results directory of ours, a store's export, would be lost).
void check_replaceable(const std::string& out_dir) {
  std::error_code ec;
  if (!fs::exists(out_dir, ec)) return;
  const auto refuse = [&](const std::string& why) {
    throw InputError("--out '" + out_dir + "' " + why +
                     "; convert replaces its --out whole, so give a new directory");
  };
  if (!fs::is_directory(out_dir, ec)) refuse("is not a directory");
  if (fs::is_empty(out_dir, ec)) return;
  const fs::path runs = fs::path(out_dir) / "runs.csv";
  if (!fs::exists(runs) || fs::exists(fs::path(out_dir) / "configs")) {
    refuse("holds files that are not an earlier conversion");
  }
  const CsvTable t = parse_csv(read_maybe_gzip(runs.string()), runs.string());
  const int v = t.column("numerics_version", false);
  for (const auto& record : t.records) {
    if (v < 0 || !is_foreign_version(record[v])) {
      refuse("holds runs of ours, not an earlier conversion");
    }
  }
}

}  // namespace

std::string foreign_formats_read() {
  return "monitor (baselines/SB3 monitor.csv), cleanrl (CleanRL/openrlbenchmark CSV), tensorboard "
         "(TensorBoard CSV export: Wall time,Step,Value), wandb (W&B panel CSV export), "
         "sb3-progress (SB3 progress.csv, last100 only)";
}

ForeignFormat parse_foreign_format(const std::string& text, const std::string& option) {
  if (text == "monitor") return ForeignFormat::monitor;
  if (text == "cleanrl") return ForeignFormat::cleanrl;
  if (text == "tensorboard") return ForeignFormat::tensorboard;
  if (text == "wandb") return ForeignFormat::wandb;
  if (text == "sb3-progress") return ForeignFormat::sb3_progress;
  throw InputError("unknown " + option + " '" + text +
                   "' (monitor, cleanrl, tensorboard, wandb, sb3-progress; formats read: " +
                   foreign_formats_read() + ")");
}

std::vector<ForeignLog> read_foreign_logs(ForeignFormat format, const std::string& path,
                                          bool wandb_step_is_env_step) {
  std::string text = without_utf8_bom(read_maybe_gzip(path));
  refuse_unread_format(path, text);
  ForeignLog log;
  log.source = path;
  int skipped = 0;
  if (format == ForeignFormat::monitor && text.rfind("#", 0) == 0) {
    // The monitor's first line is "#{...json...}"; the CSV header follows it.
    const auto eol = text.find('\n');
    const MonitorHeader h = parse_monitor_header(
        text.substr(1, eol == std::string::npos ? std::string::npos : eol - 1), path);
    log.env_id = h.env_id;
    log.t_start = h.t_start;
    text = eol == std::string::npos ? "" : text.substr(eol + 1);
    skipped = 1;
  }
  CsvTable t = parse_csv(text, path);
  if (t.header.empty()) throw InputError(path + ": no header line");
  for (int& line : t.lines) line += skipped;
  switch (format) {
    case ForeignFormat::monitor:
      log.episodes = read_monitor(t);
      return {log};
    case ForeignFormat::cleanrl:
      log.episodes = read_cleanrl(t);
      return {log};
    case ForeignFormat::tensorboard:
      return {read_tensorboard_csv(t)};
    case ForeignFormat::wandb:
      return read_wandb_export(t, wandb_step_is_env_step);
    case ForeignFormat::sb3_progress:
      break;
  }
  throw InputError(path +
                   ": an SB3 progress.csv holds no episodes (codelevel convert "
                   "--format sb3-progress writes its last100 scores)");
}

std::vector<ForeignEpisode> read_foreign_episodes(ForeignFormat format, const std::string& path) {
  const std::vector<ForeignLog> logs = read_foreign_logs(format, path);
  if (logs.size() != 1) throw InputError(path + ": holds " + std::to_string(logs.size()) + " runs");
  return logs.front().episodes;
}

std::vector<ForeignIteration> bin_foreign_episodes(const std::vector<ForeignEpisode>& episodes,
                                                   std::int64_t steps, int steps_per_iteration,
                                                   const std::string& source,
                                                   std::vector<std::int64_t>& iteration_of) {
  const std::int64_t t = steps_per_iteration;
  const std::int64_t n = (steps + t - 1) / t;
  std::vector<ForeignIteration> its(static_cast<std::size_t>(n));
  std::vector<double> sums(its.size(), 0.0);
  for (std::int64_t k = 0; k < n; ++k) its[k].env_steps = std::min((k + 1) * t, steps);
  iteration_of.clear();
  for (const ForeignEpisode& e : episodes) {
    if (e.end_step > steps) {
      throw InputError(source + ": an episode ends at env step " + std::to_string(e.end_step) +
                       ", after the budget --steps " + std::to_string(steps) +
                       " (a longer run? --cut-at-steps " + std::to_string(steps) +
                       " drops the episodes after it)");
    }
    const std::int64_t k = (e.end_step + t - 1) / t - 1;
    sums[k] += e.ret;
    ++its[k].episodes;
    iteration_of.push_back(k);
  }
  for (std::size_t k = 0; k < its.size(); ++k) {
    if (its[k].episodes == 0) continue;
    its[k].mean_return = sums[k] / static_cast<double>(its[k].episodes);
    if (!std::isfinite(its[k].mean_return)) {
      throw InputError(source + ": the returns of the " + std::to_string(its[k].episodes) +
                       " episodes of iteration " + std::to_string(k) + " sum to " +
                       exact_number(sums[k]) + "; their mean is not finite");
    }
  }
  return its;
}

ForeignSummary convert_foreign_runs(const ForeignConversion& c) {
  if (c.files.empty()) throw InputError("convert: no input files");
  if (c.implementation.empty()) throw InputError("--implementation must not be empty");
  // A converted run's id is "<study>-<agent>"; it must never have the shape of one of ours, which
  // import refuses for a foreign run (results/results_names.h).
  if (has_our_run_id_shape(c.study + "-0")) {
    throw InputError("--study '" + c.study +
                     "': its runs' ids '<study>-<agent>' would have the shape of our run ids "
                     "(<16 hex digits>-<seed>-...); choose another name");
  }
  if (c.steps < 0 || (c.steps == 0 && c.cut_at_steps == 0)) {
    throw InputError("--steps must be >= 1, got " + std::to_string(c.steps));
  }
  if (c.cut_at_steps < 0) {
    throw InputError("--cut-at-steps must be >= 1, got " + std::to_string(c.cut_at_steps));
  }
  if (c.cut_at_steps > 0 && c.steps > 0 && c.cut_at_steps > c.steps) {
    throw InputError("--cut-at-steps " + std::to_string(c.cut_at_steps) +
                     " is above their budget --steps " + std::to_string(c.steps));
  }
  if (c.format == ForeignFormat::sb3_progress) {
    throw InputError(
        "--format sb3-progress holds no episodes, only their running mean: it "
        "gives last100 scores (codelevel convert --format sb3-progress --scores-out)");
  }
  const std::int64_t budget = c.cut_at_steps > 0 ? c.cut_at_steps : c.steps;
  if (c.steps_per_iteration < 1) {
    throw InputError("--steps-per-iteration must be >= 1, got " +
                     std::to_string(c.steps_per_iteration));
  }
  if (budget / c.steps_per_iteration > 100000000) {
    throw InputError("--steps / --steps-per-iteration: more than 100000000 iterations");
  }
  if (c.time_limit < 0) {
    throw InputError("--time-limit must be >= 0, got " + std::to_string(c.time_limit));
  }
  if (c.out_dir.empty()) throw InputError("--out must not be empty");
  check_replaceable(c.out_dir);

  ForeignSummary summary;
  summary.budget = budget;
  std::vector<ForeignLog> logs;
  for (const std::string& f : c.files) {
    for (ForeignLog& log : read_foreign_logs(c.format, f, c.wandb_step_is_env_step)) {
      if (!c.allow_env_mismatch) {
        check_foreign_env(log.env_id, c.run_env, c.env, log.source, "--allow-env-mismatch");
      }
      if (c.format == ForeignFormat::tensorboard && tensorboard_sampled(log)) {
        summary.notes.push_back(log.source +
                                ": exactly 1000 rows, TensorBoard's default sample of a scalar: "
                                "probably not every episode (start TensorBoard with "
                                "--samples_per_plugin scalars=0 and export again)");
      }
      logs.push_back(std::move(log));
    }
  }
  summary.files = static_cast<int>(c.files.size());
  std::vector<ForeignAgent> agents =
      group_foreign_logs(logs, c.grouping, c.format == ForeignFormat::monitor, "--group-by");

  const std::string version = "foreign:" + c.implementation;
  const std::string cell = c.algo + "/" + c.env;
  std::string runs =
      csv_record({"run_id", "algo", "env", "seed", "config_hash", "numerics_version",
                  "code_version", "status", "iterations_done", "final5", "max", "last100"});
  std::string members = csv_record({"study", "cell", "replicate", "run_id"});
  std::string iterations =
      csv_record({"run_id", "iteration", "env_steps", "mean_return", "episodes"});
  std::string episodes =
      csv_record({"run_id", "idx", "iteration", "length", "return", "truncated"});
  for (std::size_t r = 0; r < agents.size(); ++r) {
    ForeignAgent& a = agents[r];
    const std::string source = file_list(a.sources);
    if (a.sources.size() > 1) {
      summary.notes.push_back("agent " + std::to_string(r) + ": " +
                              std::to_string(a.sources.size()) +
                              " env files of one agent merged (" + source + ")");
    }
    std::string provenance = "codelevel convert of " + source;
    if (c.cut_at_steps > 0) {
      const BudgetCut cut = cut_at_budget(a.episodes, c.cut_at_steps);
      summary.cut.add(cut);
      if (cut.episodes > 0) ++summary.runs_cut;
      provenance += "; cut at env step " + std::to_string(c.cut_at_steps) + ": " +
                    std::to_string(cut.episodes) + " later episode(s) dropped";
    }
    if (a.episodes.empty()) {
      throw InputError(source + ": no episode" +
                       (c.cut_at_steps > 0
                            ? " ends by --cut-at-steps " + std::to_string(c.cut_at_steps)
                            : std::string(" (an empty log is not a finished run)")));
    }
    check_summable(a.episodes, source);
    std::vector<std::int64_t> iteration_of;
    const std::vector<ForeignIteration> its =
        bin_foreign_episodes(a.episodes, budget, c.steps_per_iteration, source, iteration_of);
    const std::string id = c.study + "-" + std::to_string(r);
    std::vector<double> returns, last;
    for (std::size_t k = 0; k < its.size(); ++k) {
      iterations += csv_record({id, std::to_string(k), std::to_string(its[k].env_steps),
                                exact_number(its[k].mean_return), std::to_string(its[k].episodes)});
      returns.push_back(its[k].mean_return);
    }
    const std::vector<ForeignEpisode>& eps = a.episodes;
    for (std::size_t e = 0; e < eps.size(); ++e) {
      const bool truncated = c.time_limit > 0 && eps[e].length >= c.time_limit;
      episodes += csv_record({id, std::to_string(e), std::to_string(iteration_of[e]),
                              std::to_string(eps[e].length), exact_number(eps[e].ret),
                              truncated ? "1" : "0"});
      if (eps.size() - e <= 100) last.push_back(eps[e].ret);
    }
    auto score = [](double v) { return std::isnan(v) ? std::string() : exact_number(v); };
    const std::string run_env = !c.run_env.empty()  ? c.run_env
                                : !a.env_id.empty() ? a.env_id
                                                    : c.env;
    runs += csv_record({id, c.implementation, run_env, std::to_string(r), "", version, provenance,
                        std::string(run_status_text(RunStatus::kFinished)),
                        std::to_string(its.size()), score(stats::score_final5(returns)),
                        score(stats::score_max(returns)), score(stats::score_last100(last))});
    members += csv_record({c.study, cell, std::to_string(r), id});
    ++summary.runs;
    summary.episodes += static_cast<std::int64_t>(eps.size());
    summary.iterations = static_cast<int>(its.size());
  }

  Study s;
  s.name = c.study;
  s.description = "Runs of " + c.implementation + " (" + std::to_string(summary.runs) +
                  " agent(s) from " + std::to_string(c.files.size()) + " " + format_name(c.format) +
                  " file(s), codelevel convert), compared as the cell " + c.algo + "/" + c.env;
  if (c.cut_at_steps > 0) {
    s.description += "; cut at env step " + std::to_string(c.cut_at_steps) +
                     (c.steps > 0 ? " of their " + std::to_string(c.steps) : std::string()) + ": " +
                     std::to_string(summary.cut.episodes) + " episode(s) of " +
                     std::to_string(summary.runs_cut) + " agent(s) ending after it dropped";
  }
  s.reduced = budget < kPaperSteps;
  s.paper_table = c.paper_table;
  s.agents = summary.runs;
  s.steps = budget;
  s.envs = {c.env};
  s.algos = {c.algo};
  const std::string definition = study_to_toml(s);
  // The name, cell and counts as a study file must have them (an InputError names --study).
  parse_study(definition, "--study '" + c.study + "'");
  replace_directory(c.out_dir, [&](const fs::path& partial) {
    write_text((partial / "studies" / (c.study + ".toml")).string(), definition);
    write_text((partial / "runs.csv").string(), runs);
    write_text((partial / "study_runs.csv").string(), members);
    write_text((partial / "iterations.csv").string(), iterations);
    write_text((partial / "episodes.csv").string(), episodes);
  });
  return summary;
}

}  // namespace codelevel::results
