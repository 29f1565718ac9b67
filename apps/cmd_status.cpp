// `codelevel status`: per-cell progress of the studies in a result store.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/error.h"
#include "results/run_digest.h"
#include "results/run_status.h"
#include "results/store.h"
#include "results/store_status.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

// A study's runs summed over its cells, and how many of its cells are complete.
struct StudyTotal {
  results::CellStatus runs;  // planned ... absent: sums over the cells (cell and study unset)
  int cells = 0;             // cells of the study
  int complete_cells = 0;    // cells whose every planned run finished or failed
};

// "8/12 cells complete, 788/960 agents finished[, 3 failed]": the study against its plan.
std::string progress_text(const StudyTotal& t) {
  std::string s = std::to_string(t.complete_cells) + "/" + std::to_string(t.cells) +
                  " cells complete, " + std::to_string(t.runs.finished) + "/" +
                  std::to_string(t.runs.planned) + " agents finished";
  if (t.runs.failed > 0) s += ", " + std::to_string(t.runs.failed) + " failed";
  return s;
}

// Sums a study's cells.
StudyTotal study_total(const std::vector<results::CellStatus>& cells) {
  StudyTotal t;
  for (const auto& c : cells) {
    t.runs.planned += c.planned;
    t.runs.finished += c.finished;
    t.runs.failed += c.failed;
    t.runs.running += c.running;
    t.runs.pending += c.pending;
    t.runs.absent += c.absent;
    ++t.cells;
    if (c.finished + c.failed == c.planned) ++t.complete_cells;
  }
  return t;
}

}  // namespace

int run_status(const Args& args) {
  po::options_description desc(
      "codelevel status: progress per cell of the studies in a result store (read-only)");
  std::string store, study;
  bool runs = false, digest = false, summary = false;
  desc.add_options()("help,h", "show this help")("store", po::value(&store)->required(),
                                                 "result store (SQLite file)")(
      "study", po::value(&study), "only this study (default: all)")(
      "summary", po::bool_switch(&summary), "one line per study instead of one per cell")(
      "runs", po::bool_switch(&runs), "also list every run: cell, replicate, seed, status")(
      "digest", po::bool_switch(&digest),
      "print a content digest per run (metrics bit for bit; no timings) instead");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  results::Store s = results::Store::open_existing(store, false);
  if (digest) {
    for (const auto& d : results::store_digests(s, study)) {
      std::printf("%s %s %s#%d %s %s\n", d.study.c_str(), d.run_id.c_str(), d.cell.c_str(),
                  d.replicate, d.status.c_str(), d.digest.c_str());
    }
    return 0;
  }
  const auto cells = results::cell_status(s, study);
  if (cells.empty()) {
    if (!study.empty()) throw InputError("store '" + store + "' has no study '" + study + "'");
    std::printf("store %s: no studies\n", store.c_str());
    return 0;
  }
  // One table per study, its cell column as wide as its own longest cell (an attribution study's
  // design points have names of 200 characters; they no longer widen every other study's table).
  std::map<std::string, std::vector<results::CellStatus>> by_study;
  std::vector<std::string> order;
  for (const auto& c : cells) {
    if (!by_study.count(c.study)) order.push_back(c.study);
    by_study[c.study].push_back(c);
  }
  if (summary) {
    int width = 5;
    for (const auto& name : order) width = std::max<int>(width, static_cast<int>(name.size()));
    std::printf("store %s\n  %-*s %7s %8s %6s %7s %7s %6s   progress\n", store.c_str(), width,
                "study", "planned", "finished", "failed", "running", "pending", "absent");
    for (const auto& name : order) {
      const StudyTotal t = study_total(by_study[name]);
      std::printf("  %-*s %7d %8d %6d %7d %7d %6d   %s\n", width, name.c_str(), t.runs.planned,
                  t.runs.finished, t.runs.failed, t.runs.running, t.runs.pending, t.runs.absent,
                  progress_text(t).c_str());
    }
  }
  for (const auto& name : summary ? std::vector<std::string>() : order) {
    const auto& study_cells = by_study[name];
    int width = 5;
    for (const auto& c : study_cells) width = std::max<int>(width, static_cast<int>(c.cell.size()));
    std::printf("study %s (store %s)\n  %-*s %7s %8s %6s %7s %7s %6s\n", name.c_str(),
                store.c_str(), width, "cell", "planned", "finished", "failed", "running", "pending",
                "absent");
    for (const auto& c : study_cells) {
      std::printf("  %-*s %7d %8d %6d %7d %7d %6d\n", width, c.cell.c_str(), c.planned, c.finished,
                  c.failed, c.running, c.pending, c.absent);
    }
    const StudyTotal t = study_total(study_cells);
    std::printf("  %-*s %7d %8d %6d %7d %7d %6d   %s\n", width, "total", t.runs.planned,
                t.runs.finished, t.runs.failed, t.runs.running, t.runs.pending, t.runs.absent,
                progress_text(t).c_str());
  }
  for (const auto& name : order) {
    const int stale = results::superseded_runs(s, name);
    if (stale > 0) {
      std::printf("  (%d run(s) of an earlier definition of '%s' are kept but not counted)\n",
                  stale, name.c_str());
    }
  }
  std::printf(
      "(running = in flight or killed; a sweep resumes it from its last checkpoint;\n"
      " absent = planned by the study (its agents per cell) but not in this store: not swept yet\n"
      " (sweep --only-agents, --only-envs), in another shard's store, or not exported)\n");
  if (runs) {
    for (const auto& r : results::run_rows(s, study)) {
      std::printf("%s %s#%d seed %llu %s %d it %.1f s %s %s%s\n", r.study.c_str(), r.cell.c_str(),
                  r.replicate, r.seed, r.status.c_str(), r.iterations_done, r.seconds,
                  r.run_id.c_str(), r.host.c_str(),
                  r.failure_reason.empty() ? "" : (" : " + r.failure_reason).c_str());
    }
  } else {
    for (const auto& r : results::run_rows(s, study)) {
      if (results::is_status(r.status, results::RunStatus::kFailed)) {
        std::printf("failed %s#%d (seed %llu): %s\n", r.cell.c_str(), r.replicate, r.seed,
                    r.failure_reason.c_str());
      }
    }
  }
  return 0;
}

}  // namespace codelevel::cli
