// `codelevel export` and `codelevel import`: a store's results as compact, diffable text (format
// in reference/results/README.md), so results can be reviewed in a diff, shipped with the code
// and rebuilt into a store on any machine. Export writes the finished and failed runs of the named
// studies (no checkpoints, no pending runs; wall times apart in timing.csv); import loads such a
// directory into a store in one transaction, never touching runs that are already there and
// identical, and refusing conflicting duplicates as `merge` does.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "results/study_design.h"

namespace codelevel::results {

// What an export wrote.
struct ExportSummary {
  int studies = 0;     // study definitions written
  int runs = 0;        // runs written (finished and failed)
  int iterations = 0;  // iteration rows written
};

// Writes the finished and failed runs of `studies` in the store at `store_path` to `out_dir`
// (replacing its previous content atomically). Throws InputError naming a missing store or study.
ExportSummary export_results(const std::string& store_path, const std::vector<std::string>& studies,
                             const std::string& out_dir);

// Writes a results directory whole: `fill` writes into out_dir.partial, which then replaces
// out_dir (an earlier out_dir is kept until the swap); throws InputError if it cannot be created.
void replace_directory(const std::string& out_dir,
                       const std::function<void(const std::filesystem::path& partial)>& fill);

// What an import did.
struct ImportSummary {
  int studies_added = 0;   // study definitions new to the store
  int runs_added = 0;      // runs new to the store
  int runs_identical = 0;  // runs already there with the same results (left untouched)
  int runs_replaced = 0;   // pending/running store runs replaced by a finished/failed copy
};

// Loads an exported directory into the store at `store_path` (created if missing). Everything is
// validated before anything is written; a malformed file, a run whose finished copy in the store
// differs, or a study whose stored definition differs is an InputError and the store is left as
// it was (a store created by this import is removed). `check` validates the design factors of the
// study definitions as parse_study does (results/study_design.h).
ImportSummary import_results(const std::string& dir, const std::string& store_path,
                             const ConfigValueCheck& check = {});

}  // namespace codelevel::results
