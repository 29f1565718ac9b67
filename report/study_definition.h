// A study definition as the report sees it: the harness's parsed study (harness/study.h), so a
// study file has exactly one parser. Cells are algorithm x env x grid point.
#pragma once

#include <string>

#include "harness/study.h"

namespace codelevel::report {

// One grid axis of a study: a configuration key and its values as text, in file order.
using GridAxis = harness::StudyGridAxis;

// A parsed study definition (name, agents, steps, envs, algos, sets, tolerance, grid, source).
using StudyDefinition = harness::Study;

// Parses a study definition from TOML text; `source` names it in errors (harness::parse_study).
StudyDefinition parse_study_definition(const std::string& toml_text, const std::string& source);

// Loads a study by name or by a path ending in ".toml" (harness::load_study).
StudyDefinition load_study_definition(const std::string& name_or_path);

}  // namespace codelevel::report
