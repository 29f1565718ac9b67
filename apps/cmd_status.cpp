// `codelevel status`: per-cell progress of the studies in a result store.
#include <boost/program_options.hpp>
#include <cstdio>
#include <iostream>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "common/error.h"
#include "results/run_digest.h"
#include "results/store.h"
#include "results/store_status.h"

namespace po = boost::program_options;

namespace codelevel::cli {

int run_status(const Args& args) {
  po::options_description desc(
      "codelevel status: progress per cell of the studies in a result store (read-only)");
  std::string store, study;
  bool runs = false, digest = false;
  desc.add_options()("help,h", "show this help")("store", po::value(&store)->required(),
                                                 "result store (SQLite file)")(
      "study", po::value(&study), "only this study (default: all)")(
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
  std::string current;
  int width = 4;
  for (const auto& c : cells) width = std::max<int>(width, static_cast<int>(c.cell.size()));
  results::CellStatus total;
  int done_cells = 0, cells_in_study = 0;
  auto footer = [&] {
    std::printf("  %-*s %7d %8d %6d %7d %7d %6d   %d/%d cells complete\n", width, "total",
                total.planned, total.finished, total.failed, total.running, total.pending,
                total.absent, done_cells, cells_in_study);
    const int stale = results::superseded_runs(s, current);
    if (stale > 0) {
      std::printf("  (%d run(s) of an earlier definition of '%s' are kept but not counted)\n",
                  stale, current.c_str());
    }
  };
  for (const auto& c : cells) {
    if (c.study != current) {
      if (!current.empty()) footer();
      current = c.study;
      total = {};
      done_cells = cells_in_study = 0;
      std::printf("study %s (store %s)\n  %-*s %7s %8s %6s %7s %7s %6s\n", c.study.c_str(),
                  store.c_str(), width, "cell", "planned", "finished", "failed", "running",
                  "pending", "absent");
    }
    std::printf("  %-*s %7d %8d %6d %7d %7d %6d\n", width, c.cell.c_str(), c.planned, c.finished,
                c.failed, c.running, c.pending, c.absent);
    total.planned += c.planned;
    total.finished += c.finished;
    total.failed += c.failed;
    total.running += c.running;
    total.pending += c.pending;
    total.absent += c.absent;
    ++cells_in_study;
    if (c.finished + c.failed == c.planned) ++done_cells;
  }
  footer();
  std::printf(
      "(running = in flight or killed; a sweep resumes it from its last checkpoint; "
      "absent = planned but in another shard's store)\n");
  if (runs) {
    for (const auto& r : results::run_rows(s, study)) {
      std::printf("%s %s#%d seed %llu %s %d it %.1f s %s %s%s\n", r.study.c_str(), r.cell.c_str(),
                  r.replicate, r.seed, r.status.c_str(), r.iterations_done, r.seconds,
                  r.run_id.c_str(), r.host.c_str(),
                  r.failure_reason.empty() ? "" : (" : " + r.failure_reason).c_str());
    }
  } else {
    for (const auto& r : results::run_rows(s, study)) {
      if (r.status == "failed") {
        std::printf("failed %s#%d (seed %llu): %s\n", r.cell.c_str(), r.replicate, r.seed,
                    r.failure_reason.c_str());
      }
    }
  }
  return 0;
}

}  // namespace codelevel::cli
