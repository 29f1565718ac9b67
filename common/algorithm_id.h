// The five algorithms of the study as a type: their preset ids ("ppo-m", as reference/presets/
// and the stores spell them) and their printed names ("PPO-M", as the paper prints them). The
// canonical list is algos' preset_names(); tests/algos/algorithm_id_test.cpp checks they agree.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace codelevel {

// One algorithm preset (reference/presets/<id>.toml).
enum class AlgorithmId { kPpo, kPpoM, kPpoNoClip, kTrpo, kTrpoPlus };

// Every algorithm, in the presets' order (ppo, ppo-m, ppo-noclip, trpo, trpo-plus).
inline constexpr std::array<AlgorithmId, 5> kAllAlgorithms = {
    AlgorithmId::kPpo, AlgorithmId::kPpoM, AlgorithmId::kPpoNoClip, AlgorithmId::kTrpo,
    AlgorithmId::kTrpoPlus};

// The four algorithms of the paper's Table 1 and its AAI/ACLI cells, in its column order.
inline constexpr std::array<AlgorithmId, 4> kTableOneAlgorithms = {
    AlgorithmId::kPpo, AlgorithmId::kPpoM, AlgorithmId::kTrpo, AlgorithmId::kTrpoPlus};

// The preset id of `algo` ("ppo", "ppo-m", "ppo-noclip", "trpo", "trpo-plus").
std::string_view algorithm_id_string(AlgorithmId algo);

// The printed name of `algo` ("PPO", "PPO-M", "PPO-NoClip", "TRPO", "TRPO+").
std::string_view algorithm_display_name(AlgorithmId algo);

// The algorithm whose preset id is `id`; nullopt for any other text.
std::optional<AlgorithmId> find_algorithm_id(std::string_view id);

// The algorithm whose preset id is `id`; throws InputError "unknown algorithm '<id>' (known:
// ppo, ...)" for any other text.
AlgorithmId parse_algorithm_id(std::string_view id);

// The preset id of `algo` as a std::string (for map keys and stored columns).
std::string algorithm_id_text(AlgorithmId algo);

}  // namespace codelevel
