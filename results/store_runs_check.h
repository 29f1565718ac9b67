// A store handed over by a stranger (a `codelevel merge` source) is input, as a results directory
// is to `import` (results/results_import.h). Before anything is copied, its studies, runs and
// memberships are checked as import checks a directory's files: every study definition parses;
// every text is plain; a foreign run has no config hash and no id of our form; our run's id is
// <config hash>-<seed>-<numerics version>, its configuration hashes to that hash and sets its
// algorithm and task, its seed is its replicate's, and its cell is the cell of its study that its
// configuration is (a membership of a run the store does not hold,
// as a shard's store lists its study's every run, by the seed in its id); every value has its
// column's type (a REAL stored as text only as an exact number), and a run holds iterations 0 ..
// iterations_done - 1 once each.
#pragma once

#include <string>

#include "results/config_cell.h"
#include "results/sqlite.h"
#include "results/study_design.h"

namespace codelevel::results {

// Throws InputError, one line starting with "store '<path>'" and naming the study, run or table
// row, unless the store `db` (at `path`) passes the checks above. `check` validates the design
// factors of its study definitions as parse_study does; `reader`, if given, reads each of our
// configurations as the configuration layer does (results/config_cell.h).
void check_store_runs(const Db& db, const std::string& path, const ConfigValueCheck& check = {},
                      const ConfigReader& reader = {});

}  // namespace codelevel::results
