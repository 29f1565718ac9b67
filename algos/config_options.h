// The typed string options of TrainConfig: each enum and the names that config files and --set
// accept for it (the canonical TOML prints the same names, so the config hash is the names').
// A name is parsed once, when the configuration is read; nothing compares option strings later.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "common/error.h"

namespace codelevel {

// Policy step method (config key `step`).
enum class PolicyStep { kPpo, kTrpo };

// TRPO KL-bound schedule (config key `kl_schedule`): constant (released code) or linear from
// max_kl to max_kl_final.
enum class KlSchedule { kConstant, kLinear };

// Optimizer of the policy network (config key `policy_optimizer`; the value network uses Adam).
enum class OptimizerKind { kAdam, kSgd };

// Which reward normalisation is applied ([M] norm_rewards; config key `reward_scaling`).
enum class RewardScalingMode { kReturns, kRewards, kNone };

// Initialisation of every Linear layer of an Mlp (config key `initialization`).
enum class InitScheme {
  kOrthogonal,  // semi-orthogonal (SVD of a standard-normal matrix) times a per-layer gain
  kXavier,      // xavier_uniform_ with gain 1 (per-layer gains ignored), biases 0
  kNormal,  // [M] `normal_(0.01)`: every weight AND bias ~ N(mean 0.01, std 1) (unused upstream)
};

// Nonlinearity applied after every hidden Linear layer (config key `activation`).
enum class Activation { kTanh, kRelu };

// The names of an option's values that a configuration accepts, in documentation order.
template <typename E>
struct OptionNames;

template <>
struct OptionNames<PolicyStep> {
  static constexpr std::array<std::pair<PolicyStep, std::string_view>, 2> values{
      {{PolicyStep::kPpo, "ppo"}, {PolicyStep::kTrpo, "trpo"}}};
};

template <>
struct OptionNames<KlSchedule> {
  static constexpr std::array<std::pair<KlSchedule, std::string_view>, 2> values{
      {{KlSchedule::kConstant, "constant"}, {KlSchedule::kLinear, "linear"}}};
};

template <>
struct OptionNames<OptimizerKind> {
  static constexpr std::array<std::pair<OptimizerKind, std::string_view>, 2> values{
      {{OptimizerKind::kAdam, "adam"}, {OptimizerKind::kSgd, "sgd"}}};
};

template <>
struct OptionNames<RewardScalingMode> {
  static constexpr std::array<std::pair<RewardScalingMode, std::string_view>, 3> values{
      {{RewardScalingMode::kReturns, "returns"},
       {RewardScalingMode::kRewards, "rewards"},
       {RewardScalingMode::kNone, "none"}}};
};

// kNormal is not a configuration value (the released code never uses it).
template <>
struct OptionNames<InitScheme> {
  static constexpr std::array<std::pair<InitScheme, std::string_view>, 2> values{
      {{InitScheme::kOrthogonal, "orthogonal"}, {InitScheme::kXavier, "xavier"}}};
};

template <>
struct OptionNames<Activation> {
  static constexpr std::array<std::pair<Activation, std::string_view>, 2> values{
      {{Activation::kTanh, "tanh"}, {Activation::kRelu, "relu"}}};
};

// Whether E is a typed option (has OptionNames).
template <typename E>
concept ConfigOption = requires {
  OptionNames<E>::values;
};

// The configuration name of `value` ("" if it has none, e.g. InitScheme::kNormal).
template <ConfigOption E>
constexpr std::string_view option_name(E value) {
  for (const auto& [v, name] : OptionNames<E>::values) {
    if (v == value) return name;
  }
  return "";
}

// The accepted names of E as text: "\"ppo\" or \"trpo\"", "\"a\", \"b\" or \"c\"".
template <ConfigOption E>
std::string option_choices() {
  const auto& values = OptionNames<E>::values;
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) s += i + 1 == values.size() ? " or " : ", ";
    s += "\"" + std::string(values[i].second) + "\"";
  }
  return s;
}

// Parses `name` into `out`; returns false if it is not one of E's names.
template <ConfigOption E>
bool try_parse_option(std::string_view name, E& out) {
  for (const auto& [v, n] : OptionNames<E>::values) {
    if (n == name) {
      out = v;
      return true;
    }
  }
  return false;
}

// Parses the value `name` of config key `key`; throws InputError naming both otherwise.
template <ConfigOption E>
E parse_option(std::string_view key, std::string_view name) {
  E out{};
  if (!try_parse_option(name, out)) {
    throw InputError("config key '" + std::string(key) + "' must be " + option_choices<E>() +
                     ", got '" + std::string(name) + "'");
  }
  return out;
}

}  // namespace codelevel
