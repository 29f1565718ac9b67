// `codelevel import`: loads a results directory written by `codelevel export` (format in
// reference/results/README.md) into a store in one transaction, never touching runs that are
// already there and identical, and refusing conflicting duplicates as `merge` does.
#pragma once

#include <string>

#include "results/config_cell.h"
#include "results/study_design.h"

namespace codelevel::results {

// What an import did.
struct ImportSummary {
  int studies_added = 0;   // study definitions new to the store
  int runs_added = 0;      // runs new to the store
  int runs_identical = 0;  // runs already there with the same results (left untouched)
  int runs_replaced = 0;   // pending/running store runs replaced by a finished/failed copy
};

// Loads an exported directory into the store at `store_path` (created if missing). The directory
// is a stranger's input: every name that becomes a path, every configuration (its hash, TOML,
// algo and env), every run's cell, replicate and seed, every value and every text is validated
// before anything is written, and a cell never pools runs of two numerics versions
// (reference/results/README.md, "Importing"). A malformed file, a run whose finished copy in the
// store differs in any table, or a study whose stored definition differs is an InputError naming
// the file and line, and the store is left as it was (a store created by this import is
// removed). `check` validates the design factors of the study definitions as parse_study does
// (results/study_design.h); `reader`, if given, reads each configuration as the configuration
// layer does: it must give the configuration's hash, and its values decide the cell exactly
// (results/config_cell.h).
ImportSummary import_results(const std::string& dir, const std::string& store_path,
                             const ConfigValueCheck& check = {}, const ConfigReader& reader = {});

}  // namespace codelevel::results
