// Progress of the studies in a store, per cell (`codelevel status`): the runs the study's plan
// holds (its definition as run: every cell x its agents per cell; a store made by import holds
// study_runs rows only for the runs it was given, so the plan is read from the definition, not
// counted from those rows), and how many of them are finished, failed, running, pending, or not
// in this store (not swept yet, another shard's, or not exported).
#pragma once

#include <string>
#include <vector>

#include "results/sqlite.h"
#include "results/store.h"

namespace codelevel::results {

// Counts for one cell of one study.
struct CellStatus {
  std::string study;
  std::string cell;
  int planned = 0;  // the study's agents per cell (or more, if study_runs lists more)
  int finished = 0;
  int failed = 0;
  int running = 0;  // running, or interrupted by kill -9 (resumes on the next sweep)
  int pending = 0;  // not started, or interrupted with a checkpoint
  int absent = 0;   // planned but not in this store (not swept yet, or in another shard's)
};

// One stored run, for listings.
struct RunStatusRow {
  std::string study, cell, run_id, status, failure_reason, host;
  int replicate = 0;
  unsigned long long seed = 0;
  int iterations_done = 0;
  double seconds = 0.0;
};

// Per-cell counts of `study` (every study if empty), in plan order; a cell of the plan with no
// row in study_runs is counted with every agent absent.
std::vector<CellStatus> cell_status(const Store& store, const std::string& study);

// Every run of `study`'s current plan that is in the store, in plan order.
std::vector<RunStatusRow> run_rows(const Store& store, const std::string& study);

// Number of runs of `study` in the store that belong to an older definition (not in its plan).
int superseded_runs(const Store& store, const std::string& study);

}  // namespace codelevel::results
