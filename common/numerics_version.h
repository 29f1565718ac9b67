// The numerics version: the identity of "what decides the numbers" that every stored run carries
// instead of the git commit (cmake/numerics_version.cmake lists what is hashed). A version proven
// bit-identical to an older one on stored runs (`codelevel numerics verify`) is recorded in
// reference/numerics-equivalences.toml and then stores its runs under the older version, so the
// stored results stay valid.
#pragma once

#include <string>
#include <vector>

namespace codelevel {

// The numerics version this build computes, e.g. "3fa9c21b07de+float32".
const char* raw_numerics_version();

// The build parameters hashed into it, human-readable (precision, compiler, flags, target, Eigen,
// MuJoCo).
const char* numerics_build_details();

// One recorded equivalence: runs of `version` reproduce runs of `same_as` bit for bit.
struct NumericsEquivalence {
  std::string version;  // the newer numerics version
  std::string same_as;  // the older version it is equivalent to
  std::string proof;    // what was checked (command, runs, iterations, date)
};

// Reads an equivalence file (TOML, [[equivalent]] tables); a missing file has none. Throws
// InputError naming the file and line on malformed content or a cycle.
std::vector<NumericsEquivalence> load_numerics_equivalences(const std::string& path);

// Follows `version` through `equivalences` to the oldest equivalent version.
std::string canonical_numerics_version(const std::string& version,
                                       const std::vector<NumericsEquivalence>& equivalences);

// The path of the equivalence file: data_path("reference/numerics-equivalences.toml").
std::string numerics_equivalences_path();

// The numerics version stored with runs: the canonical form of raw_numerics_version() under the
// equivalence file (read once).
const std::string& numerics_version();

}  // namespace codelevel
