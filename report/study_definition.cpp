#include "report/study_definition.h"

namespace codelevel::report {

StudyDefinition parse_study_definition(const std::string& toml_text, const std::string& source) {
  return harness::parse_study(toml_text, source);
}

StudyDefinition load_study_definition(const std::string& name_or_path) {
  return harness::load_study(name_or_path);
}

}  // namespace codelevel::report
