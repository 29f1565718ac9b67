// A study (reference/studies/<name>.toml, format in reference/studies/README.md): which algorithm
// presets and tasks, which grid axes, how many agents per cell, the env-step budget and the score.
// Loading validates every key and names file and line on error; command-line overrides are applied
// before the study is planned and stored.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "results/study_design.h"

namespace codelevel::results {

// One grid axis: a config key and its values as --set text (strings unquoted, numbers shortest).
struct StudyGridAxis {
  std::string key;
  std::vector<std::string> values;
};

// A parsed study definition.
struct Study {
  std::string name;                 // study name (runs.study in the store)
  std::string description;          // one-line description
  bool reduced = false;             // true for studies that shrink the paper's protocol
  std::string paper_table;          // reference/paper/<x>.toml to compare with ("" = none)
  std::string score = "final5";     // default per-agent score: final5 | max | last100
  int agents = 1;                   // agents per cell
  std::int64_t steps = 0;           // env-step budget per agent
  std::vector<std::string> envs;    // env ids
  std::vector<std::string> algos;   // preset names
  std::vector<std::string> sets;    // key=value overrides applied to every cell
  std::optional<double> tolerance;  // [tolerance] relative
  std::vector<StudyGridAxis> grid;  // grid axes in file order
  std::string source;               // file it was read from
  // [design] instead of a grid (results/study_design.h); absent for grid studies.
  std::optional<StudyDesign> design;
  // The [report] section as a TOML document whose root holds the `report` table (absent: the
  // study declares no report); the report library reads it (report/report_declaration.h).
  std::optional<std::string> report_toml;
};

// Command-line overrides of a study (unset fields leave the study's value).
struct StudyOverrides {
  std::optional<int> agents;                      // --agents N
  std::optional<std::int64_t> steps;              // --steps S
  std::optional<std::vector<std::string>> envs;   // --envs a,b
  std::optional<std::vector<std::string>> algos;  // --algos a,b
  std::vector<std::string> sets;                  // --set key=value (appended to the study's set)
};

// Parses study TOML text; `source` names it in errors ("<source>:<line>: ..."). `check` validates
// the design factors' configuration keys and levels (results/study_design.h).
Study parse_study(const std::string& toml_text, const std::string& source,
                  const ConfigValueCheck& check = {});

// Loads a study by name (reference/studies/<name>.toml) or by a path ending in ".toml".
Study load_study(const std::string& name_or_path, const ConfigValueCheck& check = {});

// Applies command-line overrides and re-validates; throws InputError naming the bad option.
void apply_overrides(Study& study, const StudyOverrides& overrides);

// The study as canonical TOML (stored in studies.definition; parse_study reads it back).
std::string study_to_toml(const Study& study);

// Whether two stored definitions (canonical TOML) define the same runs: equal but for their
// [report] sections, which say only what a report shows. Text that does not parse as a study is
// compared as text.
bool same_study_runs(const std::string& definition_a, const std::string& definition_b);

// Splits a comma-separated list ("a,b,c"); empty items are an InputError naming `option`.
std::vector<std::string> split_list(const std::string& text, const std::string& option);

}  // namespace codelevel::results
