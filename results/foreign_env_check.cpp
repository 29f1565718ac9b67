#include "results/foreign_env_check.h"

#include <regex>

#include "common/error.h"

namespace codelevel::results {

std::string env_family(const std::string& env_id) {
  static const std::regex kVersion(R"((.*)-v\d+)");
  std::smatch m;
  return std::regex_match(env_id, m, kVersion) ? m[1].str() : env_id;
}

void check_foreign_env(const std::string& file_env, const std::string& run_env,
                       const std::string& env, const std::string& source,
                       const std::string& override_option) {
  if (file_env.empty()) return;
  if (!run_env.empty()) {
    if (file_env == run_env) return;
    throw InputError(source + ": its header's env_id is '" + file_env + "', not --run-env '" +
                     run_env + "' (" + override_option + " converts it anyway)");
  }
  if (env_family(file_env) == env_family(env)) return;
  throw InputError(source + ": its header's env_id is '" + file_env +
                   "', another task than --env '" + env + "' (" + override_option +
                   " converts it anyway)");
}

}  // namespace codelevel::results
