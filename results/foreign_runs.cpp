#include "results/foreign_runs.h"
#include "results/run_identity.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "results/csv_text.h"
#include "results/results_export.h"
#include "results/study.h"
#include "stats/scores.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

// The paper's budget, 488 iterations of 2048 env steps: a study with fewer steps is reduced.
constexpr std::int64_t kPaperSteps = 488LL * 2048;

// "<file>:<line>".
std::string at(const CsvTable& t, std::size_t record) {
  return t.source + ":" + std::to_string(t.lines[record]);
}

// The first of `names` that is a column of `t`, or -1.
int first_column(const CsvTable& t, const std::vector<std::string>& names) {
  for (const std::string& n : names) {
    const int c = t.column(n, false);
    if (c >= 0) return c;
  }
  return -1;
}

// A column that must be there; the error lists the names accepted.
int required_column(const CsvTable& t, const std::vector<std::string>& names) {
  const int c = first_column(t, names);
  if (c >= 0) return c;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "'" : " or '") + n + "'";
  throw InputError(t.source + ": no column " + list);
}

// A finite number, or an InputError naming the field.
double finite_field(const CsvTable& t, std::size_t record, int column, const char* what) {
  double v = 0.0;
  const std::string& text = t.records[record][column];
  if (!parse_exact_number(text, v) || !std::isfinite(v)) {
    throw InputError(at(t, record) + ": " + what + " '" + text + "' is not a finite number");
  }
  return v;
}

// A whole number >= 1 (written as an integer or as a float such as "1000.0").
std::int64_t count_field(const CsvTable& t, std::size_t record, int column, const char* what) {
  const double v = finite_field(t, record, column, what);
  if (v < 1 || v != std::floor(v) || v > 1e15) {
    throw InputError(at(t, record) + ": " + what + " '" + t.records[record][column] +
                     "' is not a whole number >= 1");
  }
  return static_cast<std::int64_t>(v);
}

std::vector<ForeignEpisode> read_monitor(const CsvTable& t) {
  const int r = required_column(t, {"r"}), l = required_column(t, {"l"});
  std::vector<ForeignEpisode> out;
  std::int64_t steps = 0;
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    ForeignEpisode e;
    e.ret = finite_field(t, i, r, "return r");
    e.length = count_field(t, i, l, "length l");
    steps += e.length;
    e.end_step = steps;
    out.push_back(e);
  }
  return out;
}

std::vector<ForeignEpisode> read_cleanrl(const CsvTable& t) {
  const int step = required_column(t, {"global_step"});
  const int ret = required_column(t, {"episodic_return", "charts/episodic_return"});
  const int len = required_column(t, {"episodic_length", "charts/episodic_length"});
  std::vector<ForeignEpisode> out;
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    // openrlbenchmark's run_df.csv has a row per logged step; rows of other metrics leave the
    // episode columns empty.
    const std::string& text = t.records[i][ret];
    if (text.empty() || text == "nan" || text == "NaN") continue;
    ForeignEpisode e;
    e.ret = finite_field(t, i, ret, "episodic_return");
    e.length = count_field(t, i, len, "episodic_length");
    e.end_step = count_field(t, i, step, "global_step");
    if (!out.empty() && e.end_step < out.back().end_step) {
      throw InputError(at(t, i) + ": global_step " + t.records[i][step] + " is below the " +
                       std::to_string(out.back().end_step) + " of an earlier episode");
    }
    out.push_back(e);
  }
  return out;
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

ForeignFormat parse_foreign_format(const std::string& text, const std::string& option) {
  if (text == "monitor") return ForeignFormat::monitor;
  if (text == "cleanrl") return ForeignFormat::cleanrl;
  throw InputError("unknown " + option + " '" + text + "' (monitor, cleanrl)");
}

std::vector<ForeignEpisode> read_foreign_episodes(ForeignFormat format, const std::string& path) {
  std::string text = read_maybe_gzip(path);
  int skipped = 0;
  if (format == ForeignFormat::monitor && text.rfind("#", 0) == 0) {
    // The monitor's first line is "#{...json...}"; the CSV header follows it.
    const auto eol = text.find('\n');
    text = eol == std::string::npos ? "" : text.substr(eol + 1);
    skipped = 1;
  }
  CsvTable t = parse_csv(text, path);
  if (t.header.empty()) throw InputError(path + ": no header line");
  for (int& line : t.lines) line += skipped;
  return format == ForeignFormat::monitor ? read_monitor(t) : read_cleanrl(t);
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
                       ", after the budget --steps " + std::to_string(steps));
    }
    const std::int64_t k = (e.end_step + t - 1) / t - 1;
    sums[k] += e.ret;
    ++its[k].episodes;
    iteration_of.push_back(k);
  }
  for (std::size_t k = 0; k < its.size(); ++k) {
    if (its[k].episodes > 0) its[k].mean_return = sums[k] / static_cast<double>(its[k].episodes);
  }
  return its;
}

ForeignSummary convert_foreign_runs(const ForeignConversion& c) {
  if (c.files.empty()) throw InputError("convert: no input files");
  if (c.implementation.empty()) throw InputError("--implementation must not be empty");
  if (c.steps < 1) throw InputError("--steps must be >= 1, got " + std::to_string(c.steps));
  if (c.steps_per_iteration < 1) {
    throw InputError("--steps-per-iteration must be >= 1, got " +
                     std::to_string(c.steps_per_iteration));
  }
  if (c.steps / c.steps_per_iteration > 100000000) {
    throw InputError("--steps / --steps-per-iteration: more than 100000000 iterations");
  }
  if (c.time_limit < 0) {
    throw InputError("--time-limit must be >= 0, got " + std::to_string(c.time_limit));
  }
  if (c.out_dir.empty()) throw InputError("--out must not be empty");
  check_replaceable(c.out_dir);

  Study s;
  s.name = c.study;
  s.description = "Runs of " + c.implementation + " (" + std::to_string(c.files.size()) +
                  (c.format == ForeignFormat::monitor ? " monitor.csv" : " CleanRL CSV") +
                  " files, codelevel convert), compared as the cell " + c.algo + "/" + c.env;
  s.reduced = c.steps < kPaperSteps;
  s.paper_table = c.paper_table;
  s.agents = static_cast<int>(c.files.size());
  s.steps = c.steps;
  s.envs = {c.env};
  s.algos = {c.algo};
  const std::string definition = study_to_toml(s);
  // The name, cell and counts as a study file must have them (an InputError names --study).
  parse_study(definition, "--study '" + c.study + "'");

  const std::string version = "foreign:" + c.implementation;
  const std::string cell = c.algo + "/" + c.env;
  const std::string run_env = c.run_env.empty() ? c.env : c.run_env;
  std::string runs = csv_record({"run_id", "algo", "env", "seed", "config_hash", "numerics_version",
                                 "status", "iterations_done", "final5", "max", "last100"});
  std::string members = csv_record({"study", "cell", "replicate", "run_id"});
  std::string iterations =
      csv_record({"run_id", "iteration", "env_steps", "mean_return", "episodes"});
  std::string episodes =
      csv_record({"run_id", "idx", "iteration", "length", "return", "truncated"});
  ForeignSummary summary;
  for (std::size_t r = 0; r < c.files.size(); ++r) {
    const std::vector<ForeignEpisode> eps = read_foreign_episodes(c.format, c.files[r]);
    std::vector<std::int64_t> iteration_of;
    const std::vector<ForeignIteration> its =
        bin_foreign_episodes(eps, c.steps, c.steps_per_iteration, c.files[r], iteration_of);
    const std::string id = c.study + "-" + std::to_string(r);
    std::vector<double> returns, last;
    for (std::size_t k = 0; k < its.size(); ++k) {
      iterations += csv_record({id, std::to_string(k), std::to_string(its[k].env_steps),
                                exact_number(its[k].mean_return), std::to_string(its[k].episodes)});
      returns.push_back(its[k].mean_return);
    }
    for (std::size_t e = 0; e < eps.size(); ++e) {
      const bool truncated = c.time_limit > 0 && eps[e].length >= c.time_limit;
      episodes += csv_record({id, std::to_string(e), std::to_string(iteration_of[e]),
                              std::to_string(eps[e].length), exact_number(eps[e].ret),
                              truncated ? "1" : "0"});
      if (eps.size() - e <= 100) last.push_back(eps[e].ret);
    }
    auto score = [](double v) { return std::isnan(v) ? std::string() : exact_number(v); };
    runs += csv_record({id, c.implementation, run_env, std::to_string(r), "", version, "finished",
                        std::to_string(its.size()), score(stats::score_final5(returns)),
                        score(stats::score_max(returns)), score(stats::score_last100(last))});
    members += csv_record({c.study, cell, std::to_string(r), id});
    ++summary.runs;
    summary.episodes += static_cast<std::int64_t>(eps.size());
    summary.iterations = static_cast<int>(its.size());
  }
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
