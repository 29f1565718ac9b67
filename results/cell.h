// The identity of one study cell: algorithm, env and grid point (or design point), as a struct.
// The plan creates the cells of a study with study_cells(), the store records each as its name
// '<algo>/<env>' followed by '/<key>=<value>' per grid axis (cell_string), and the report receives
// the same structs: a stored cell is found by its name, never parsed back.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "results/study.h"

namespace codelevel::results {

// One cell of a study.
struct Cell {
  std::string algo;                                       // algorithm id (preset name)
  std::string env;                                        // env id
  std::vector<std::pair<std::string, std::string>> grid;  // (key, value as --set text) per axis

  // True if both name the same cell (same algo, env and grid values, keys in the same order).
  bool operator==(const Cell&) const = default;
};

// The cell's name in the store, '<algo>/<env>[/<key>=<value>...]'.
std::string cell_string(const Cell& cell);

// The grid part alone, "key=value, key=value" ("" for no grid axes).
std::string grid_label(const Cell& cell);

// Every cell a study defines, in plan order: algos x envs x points (grid odometer, first axis
// outermost, or the design's runs in standard order; results/study_points.h).
std::vector<Cell> study_cells(const Study& study);

}  // namespace codelevel::results
