// The points of a study within each (algorithm, env): the grid's odometer (first axis outermost)
// or, for a study with a [design], the design's runs in standard order. A point is the (key, value)
// of every grid axis or design factor in file order; the cell name appends "/key=value" for each.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "results/study.h"

namespace codelevel::results {

// One point: (key, value as --set text) per grid axis or design factor, in file order.
using StudyPoint = std::vector<std::pair<std::string, std::string>>;

// Every point of `study` in plan order (a single empty point for a study without grid or design).
std::vector<StudyPoint> study_points(const Study& study);

}  // namespace codelevel::results
