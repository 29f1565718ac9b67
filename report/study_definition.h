// A study definition (reference/studies/<name>.toml): which cells (algorithm x env x grid point)
// a study runs, how many agents per cell, the default per-agent score, the paper table it is
// compared with and the tolerance of `codelevel report --check`.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace codelevel::report {

// One grid axis of a study: a configuration key and the values it takes, in file order.
struct GridAxis {
  std::string key;                  // configuration key, e.g. "policy_lr"
  std::vector<std::string> values;  // values as text (TOML scalars; strings unquoted)
};

// The parts of a study definition the report uses.
struct StudyDefinition {
  std::string name;                 // study name (runs.study in the store)
  std::string description;          // one-line description
  bool reduced = false;             // true: a reduced protocol (fewer agents / steps)
  std::string paper_table;          // reference/paper/<x>.toml to compare with; "" = none
  std::string score = "final5";     // default per-agent score id
  int agents = 0;                   // agents per cell the study asks for
  long long steps = 0;              // env steps per agent
  std::vector<std::string> envs;    // env ids, in column order
  std::vector<std::string> algos;   // algorithm ids, in row order
  std::vector<std::string> sets;    // --set overrides applied to every cell
  std::optional<double> tolerance;  // [tolerance] relative; absent = no --check tolerance
  std::vector<GridAxis> grid;       // grid axes, in file order
  std::string source;               // where the definition was read from (file or store)
};

// Parses a study definition from TOML text; `source` names it in errors. Throws InputError for
// malformed TOML or a missing / wrongly typed key.
StudyDefinition parse_study_definition(const std::string& toml_text, const std::string& source);

// Loads a study by name (data_path("reference/studies/<name>.toml")) or by a path ending in
// ".toml". Throws InputError "unknown study" when no such file exists.
StudyDefinition load_study_definition(const std::string& name_or_path);

}  // namespace codelevel::report
