// The studies a result store registers (its studies table), read back for reports that look
// beyond their own study (report/explained_differences.h): each name, its definition as run and
// whether the store holds any run of it.
#pragma once

#include <string>
#include <vector>

namespace codelevel::results {

// One registered study.
struct RegisteredStudy {
  std::string name;        // studies.name
  std::string definition;  // studies.definition: the canonical TOML as run (study_to_toml)
  bool has_runs = false;   // the store holds a run of it, selected as load_study_results does
                           // (study_runs if it lists the study, else runs.study)
};

// The studies `store_path` registers, by name; opens it read-only. Throws InputError if it
// cannot be read as a codelevel store.
std::vector<RegisteredStudy> registered_studies(const std::string& store_path);

}  // namespace codelevel::results
