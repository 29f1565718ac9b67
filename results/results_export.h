// `codelevel export`: a store's results as compact, diffable text (format in
// reference/results/README.md), so results can be reviewed in a diff, shipped with the code and
// rebuilt into a store on any machine (results/results_import.h). Export writes the finished and
// failed runs of the named studies (no checkpoints, no pending runs; wall times apart in
// timing.csv).
#pragma once

#include <string>
#include <vector>

#include "results/output_directory.h"

namespace codelevel::results {

// What an export wrote.
struct ExportSummary {
  int studies = 0;     // study definitions written
  int runs = 0;        // runs written (finished and failed)
  int iterations = 0;  // iteration rows written
};

// Writes the finished and failed runs of `studies` in the store at `store_path` to `out_dir`,
// replacing an earlier results directory there in one step (results/output_directory.h). Throws
// InputError naming a missing store or study, or an `out_dir` that is anything but missing, empty
// or an earlier results directory, or that holds the store; FileWriteError if a file cannot be
// written (nothing is left of the new directory then).
ExportSummary export_results(const std::string& store_path, const std::vector<std::string>& studies,
                             const std::string& out_dir);

}  // namespace codelevel::results
