// `codelevel merge`: combines stores (e.g. the per-shard stores of a Slurm array job) into one.
// Every source is validated read-only first: a source is input from a stranger, checked as import
// checks a results directory (results/store_runs_check.h). A run present in several stores must be
// identical (run_digest) once finished or failed; a finished/failed copy replaces a pending/running
// one. A conflicting duplicate (or conflicting study definition), or a cell that would list runs of
// two numerics versions that are not recorded as equivalent (results/cell_versions.h), aborts the
// merge with nothing written.
#pragma once

#include <string>
#include <vector>

#include "results/config_cell.h"
#include "results/study_design.h"

namespace codelevel::results {

// What a merge did.
struct MergeSummary {
  int sources = 0;
  int runs_copied = 0;     // runs new to the target
  int runs_identical = 0;  // duplicates with identical content (kept once)
  int runs_replaced = 0;   // unfinished target runs replaced by a finished/failed source copy
  int runs_skipped = 0;    // unfinished source runs the target already has
};

// Merges `sources` into `target` (created if missing); throws InputError on a bad source or a
// conflict, leaving the target as it was. `check` and `reader` check the sources' study
// definitions and configurations as import does (results/results_import.h).
MergeSummary merge_stores(const std::vector<std::string>& sources, const std::string& target,
                          const ConfigValueCheck& check = {}, const ConfigReader& reader = {});

}  // namespace codelevel::results
