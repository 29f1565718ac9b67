#include "results/run_identity.h"

#include "common/rng.h"

namespace codelevel::results {

std::uint64_t agent_seed(const std::string& config_hash, int replicate) {
  return derive_seed(fnv1a64("codelevel-agent/" + config_hash),
                     "replicate#" + std::to_string(replicate));
}

std::string make_run_id(const std::string& config_hash, std::uint64_t seed,
                        const std::string& numerics_version) {
  return config_hash + "-" + std::to_string(seed) + "-" + numerics_version;
}

}  // namespace codelevel::results
