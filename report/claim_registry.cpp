#include "report/claim_registry.h"

namespace codelevel::report {

const std::vector<ClaimSpec>& claim_registry() {
  static const std::vector<ClaimSpec> claims = {
      // Table 2: the code-level optimizations help more than the choice of step (AAI, ACLI).
      {"acli-gt-aai",
       "ACLI > AAI",
       ClaimComputation::acli_above_aai,
       "",
       "",
       {"ppo", "ppo-m", "trpo", "trpo-plus"},
       {"aai", "acli"}},
      // Table 3: PPO without clipping does at least as well as PPO-M.
      {"ppo-noclip-ge-ppo-m",
       "PPO-NoClip >= PPO-M",
       ClaimComputation::ci_above,
       "ppo-noclip",
       "ppo-m",
       {"ppo-noclip", "ppo-m"},
       {}},
      // Table 2: TRPO with PPO's code-level optimizations beats TRPO.
      {"trpo-plus-gt-trpo",
       "TRPO+ > TRPO",
       ClaimComputation::ci_above,
       "trpo-plus",
       "trpo",
       {"trpo-plus", "trpo"},
       {}},
  };
  return claims;
}

const ClaimSpec* find_claim(const std::string& id) {
  for (const ClaimSpec& c : claim_registry()) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

}  // namespace codelevel::report
