#include "report/claim_registry.h"

#include "common/algorithm_id.h"

namespace codelevel::report {

namespace {

// The preset ids of `algos`, in order.
std::vector<std::string> ids(const std::vector<AlgorithmId>& algos) {
  std::vector<std::string> out;
  for (const AlgorithmId a : algos) out.push_back(algorithm_id_text(a));
  return out;
}

}  // namespace

const std::vector<ClaimSpec>& claim_registry() {
  static const std::vector<ClaimSpec> claims = {
      // Table 2: the code-level optimizations help more than the choice of step (AAI, ACLI).
      {"acli-gt-aai",
       "ACLI > AAI",
       ClaimComputation::acli_above_aai,
       "",
       "",
       ids({kTableOneAlgorithms.begin(), kTableOneAlgorithms.end()}),
       {"aai", "acli"}},
      // Table 3: PPO without clipping does at least as well as PPO-M.
      {"ppo-noclip-ge-ppo-m",
       "PPO-NoClip >= PPO-M",
       ClaimComputation::ci_above,
       algorithm_id_text(AlgorithmId::kPpoNoClip),
       algorithm_id_text(AlgorithmId::kPpoM),
       ids({AlgorithmId::kPpoNoClip, AlgorithmId::kPpoM}),
       {}},
      // Table 2: TRPO with PPO's code-level optimizations beats TRPO.
      {"trpo-plus-gt-trpo",
       "TRPO+ > TRPO",
       ClaimComputation::ci_above,
       algorithm_id_text(AlgorithmId::kTrpoPlus),
       algorithm_id_text(AlgorithmId::kTrpo),
       ids({AlgorithmId::kTrpoPlus, AlgorithmId::kTrpo}),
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
