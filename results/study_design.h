// The [design] of a study (format in reference/studies/README.md): a two-level fractional-factorial
// design over configuration keys, used instead of a grid. Each design point (a run of the design,
// in standard order) is a cell '<algo>/<env>/<key>=<value>/...' with the factors in file order, so
// seeds and run sharing work as for any cell. The design is built from explicit `generators`, or
// from the built-in minimum-aberration table (stats/fractional_factorial.h) for the declared
// `runs` and/or `resolution`.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stats/fractional_factorial.h"

namespace codelevel::results {

// Checks one configuration assignment "key=value" (throws InputError on an unknown key or a bad
// value). The results layer holds no configuration types: the harness passes its check
// (harness::check_config_value); without one, factor keys and levels are not checked.
using ConfigValueCheck = std::function<void(const std::string& assignment)>;

// One factor: a configuration key and its two levels as --set text.
struct StudyDesignFactor {
  std::string key;   // configuration key (codelevel config show)
  std::string low;   // low level (-1 in the design matrix)
  std::string high;  // high level (+1 in the design matrix)
};

// A study's declared design and the design it builds.
struct StudyDesign {
  std::string kind = "fractional-factorial";  // the only kind
  std::optional<int> resolution;              // declared minimum resolution, if any
  std::vector<StudyDesignFactor> factors;     // in file order (letters A, B, ...)
  stats::FractionalFactorial design;          // the generated design
  bool from_table = false;                    // generators came from the built-in table
};

// Parses the [design] table of a study's TOML text; throws InputError "study <source>:<line>:
// ..." on an unknown key, a factor without exactly two levels or whose key or levels `check`
// refuses, a resolution the run count cannot reach, or bad generators.
StudyDesign parse_study_design(const std::string& toml_text, const std::string& source,
                               const ConfigValueCheck& check = {});

// The design as canonical TOML ([design] with kind, runs, resolution if declared, the generators
// actually used and every [[design.factor]]); parse_study_design reads it back to the same design.
std::string study_design_toml(const StudyDesign& design);

// Throws InputError if one of `sets` ("key=value") assigns a design factor's key.
void check_design_sets(const StudyDesign& design, const std::vector<std::string>& sets,
                       const std::string& source);

// The (key, value) of every factor in each run of the design, runs in standard order.
std::vector<std::vector<std::pair<std::string, std::string>>> design_points(
    const StudyDesign& design);

// The design as text for `sweep --print-plan`: size, generators, resolution, word-length pattern,
// factors with their levels, aliases up to two-factor interactions and the design matrix.
std::string design_plan_text(const StudyDesign& design);

}  // namespace codelevel::results
