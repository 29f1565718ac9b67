// `codelevel version`: the commit of this build and the numerics version its runs are stored under.
#include <cstdio>

#include "apps/commands.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/numerics_version.h"

namespace codelevel::cli {

int run_version(const Args& args) {
  for (const std::string& a : args) {
    if (a == "--help" || a == "-h") {
      std::printf(
          "codelevel version: prints the git commit of this build (line 'commit') and the\n"
          "numerics version that identifies its runs in a store (line 'numerics'; a hash of\n"
          "algos/, envs/, common/rng.h, reference/presets/ and the build parameters, see\n"
          "cmake/numerics_version.cmake), then the build parameters (line 'built').\n");
      return 0;
    }
    throw InputError("version takes no arguments, got '" + a + "'");
  }
  std::printf("commit %s\n", code_version());
  const std::string raw = raw_numerics_version();
  if (numerics_version() == raw) {
    std::printf("numerics %s\n", raw.c_str());
  } else {
    std::printf("numerics %s (this build computes %s, proven bit-identical in %s)\n",
                numerics_version().c_str(), raw.c_str(), numerics_equivalences_path().c_str());
  }
  std::printf("built %s\n", numerics_build_details());
  return 0;
}

}  // namespace codelevel::cli
