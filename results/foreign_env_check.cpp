#include "results/foreign_env_check.h"

#include "common/error.h"

namespace codelevel::results {

// Without std::regex: libstdc++'s matcher recurses once per character, so a long env_id from a
// stranger's header overflowed the stack (found by fuzz_foreign_runs).
std::string env_family(const std::string& env_id) {
  const std::size_t v = env_id.rfind("-v");
  if (v == std::string::npos || v + 2 == env_id.size()) return env_id;
  for (std::size_t i = v + 2; i < env_id.size(); ++i) {
    if (env_id[i] < '0' || env_id[i] > '9') return env_id;
  }
  return env_id.substr(0, v);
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
