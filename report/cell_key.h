// The identity of one study cell: algorithm, env and grid point. In the store a cell is the
// string '<algo>/<env>' followed by '/<key>=<value>' per grid axis; values are compared
// numerically when both sides are numbers, so "8e-05" and "8.0e-5" name the same cell.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/study_definition.h"

namespace codelevel::report {

// One cell of a study.
struct CellKey {
  std::string algo;                                       // algorithm id
  std::string env;                                        // env id
  std::vector<std::pair<std::string, std::string>> grid;  // (key, value) per grid axis, in order
};

// Parses a store cell string; throws InputError if it has no '<algo>/<env>' part or a grid part
// without '='.
CellKey parse_cell(const std::string& cell);

// The canonical cell string '<algo>/<env>[/<key>=<value>...]'.
std::string cell_string(const CellKey& key);

// The grid part alone, "key=value, key=value" ("" for no grid axes).
std::string grid_label(const CellKey& key);

// True if two grid values are the same (numerically equal numbers, or identical text).
bool grid_value_equal(const std::string& a, const std::string& b);

// True if two cells are the same cell (same algo, env and grid values, keys in the same order).
bool same_cell(const CellKey& a, const CellKey& b);

// Every cell a study defines: algos x envs x points (grid odometer, first axis outermost, or the
// design's runs in standard order; harness/study_points.h).
std::vector<CellKey> expected_cells(const StudyDefinition& study);

}  // namespace codelevel::report
