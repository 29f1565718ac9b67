// One numerics version per cell: the runs that a study's cell lists (study_runs) were all computed
// by code of one numerics version, or of versions recorded as equivalent in
// reference/numerics-equivalences.toml (common/numerics_version.h). Reports pool every finished
// run a cell lists (results/study_results.cpp), so a cell listing the runs of two versions would
// report twice its agents, half of them from other code. Import and merge refuse to make one, and
// a study whose cells list foreign runs (another implementation's) beside ours.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "results/sqlite.h"

namespace codelevel::results {

// One row of study_runs with the numerics version of its run.
struct CellMember {
  std::string study, cell;
  std::int64_t replicate = 0;
  std::string run_id, numerics_version;
  std::string source;  // where the row comes from, for messages ("study_runs.csv:12", a store)
};

// The study_runs rows of `studies` in `db`, each with its run's numerics version ("" if the run
// is not in the store); `source` names the store in messages.
std::vector<CellMember> stored_cell_members(const Db& db, const std::set<std::string>& studies,
                                            const std::string& source);

// Throws InputError, one line starting with `what` and naming the study, the cell and both
// versions, if the rows of one (study, cell) have numerics versions that are neither equal nor
// equivalent; naming both runs if one study would list foreign runs beside ours (its tables would
// report the foreign runs as ours); or naming both sources if two different runs are the same
// replicate of one cell, or one run is listed as two cells or replicates of one study.
void check_cell_members(const std::vector<CellMember>& members, const std::string& what);

}  // namespace codelevel::results
