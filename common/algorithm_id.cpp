#include "common/algorithm_id.h"

#include "common/error.h"
#include "common/printable.h"

namespace codelevel {

std::string_view algorithm_id_string(AlgorithmId algo) {
  switch (algo) {
    case AlgorithmId::kPpo:
      return "ppo";
    case AlgorithmId::kPpoM:
      return "ppo-m";
    case AlgorithmId::kPpoNoClip:
      return "ppo-noclip";
    case AlgorithmId::kTrpo:
      return "trpo";
    case AlgorithmId::kTrpoPlus:
      return "trpo-plus";
  }
  return "";
}

std::string_view algorithm_display_name(AlgorithmId algo) {
  switch (algo) {
    case AlgorithmId::kPpo:
      return "PPO";
    case AlgorithmId::kPpoM:
      return "PPO-M";
    case AlgorithmId::kPpoNoClip:
      return "PPO-NoClip";
    case AlgorithmId::kTrpo:
      return "TRPO";
    case AlgorithmId::kTrpoPlus:
      return "TRPO+";
  }
  return "";
}

std::optional<AlgorithmId> find_algorithm_id(std::string_view id) {
  for (AlgorithmId a : kAllAlgorithms) {
    if (algorithm_id_string(a) == id) return a;
  }
  return std::nullopt;
}

AlgorithmId parse_algorithm_id(std::string_view id) {
  if (const auto a = find_algorithm_id(id)) return *a;
  std::string known;
  for (AlgorithmId a : kAllAlgorithms) {
    known += (known.empty() ? "" : ", ") + std::string(algorithm_id_string(a));
  }
  throw InputError("unknown algorithm '" + printable(id) + "' (known: " + known + ")");
}

std::string algorithm_id_text(AlgorithmId algo) { return std::string(algorithm_id_string(algo)); }

}  // namespace codelevel
