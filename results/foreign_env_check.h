// A foreign log against the cell it is converted as: a monitor file's header names the env it was
// recorded on, and a Walker2d-v3 file converted as Hopper-v2 must not pass without a word.
#pragma once

#include <string>

namespace codelevel::results {

// The task family of an env id: "Hopper" for "Hopper-v3" (the id without its "-v<n>" suffix).
std::string env_family(const std::string& env_id);

// Throws InputError naming `source` and both ids unless `file_env` ("" = the file names none, which
// passes) is `run_env` when that is given, else of the same family as `env` (a Hopper-v3 file may
// stand for our Hopper-v2 cell: that is what --run-env records); `override_option` is named as the
// way to convert it anyway.
void check_foreign_env(const std::string& file_env, const std::string& run_env,
                       const std::string& env, const std::string& source,
                       const std::string& override_option);

}  // namespace codelevel::results
