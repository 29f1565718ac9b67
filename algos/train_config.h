// The fully resolved configuration of one training run, and its TOML/--set resolution:
// reference/presets/base.toml, then reference/presets/<algo>.toml ([all] then [env.<Family>]),
// then command-line overrides. Unknown keys and wrongly typed values are InputErrors naming them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algos/code_level_optimizations.h"
#include "algos/config_options.h"

namespace codelevel {

// Every knob of a run. Units in brackets.
struct TrainConfig {
  std::string algo = "ppo";               // preset name: ppo, ppo-m, ppo-noclip, trpo, trpo-plus
  std::string env = "Hopper-v2";          // env id (codelevel env list)
  PolicyStep step = PolicyStep::kPpo;     // policy step method: "ppo" or "trpo"
  int iterations = 488;                   // training iterations
  int steps_per_iteration = 2048;         // env steps per iteration (T)
  double gamma = 0.99;                    // discount
  double lambda = 0.95;                   // GAE lambda
  std::vector<int> hidden_sizes{64, 64};  // hidden layer widths of both networks
  CodeLevelOptimizations opt;             // the nine code-level optimizations

  // PPO step.
  int ppo_epochs = 10;         // policy epochs per iteration
  int num_minibatches = 32;    // minibatches per epoch (policy and value)
  double clip_eps = 0.2;       // PPO ratio clip epsilon (1e32 = no clipping)
  double entropy_coeff = 0.0;  // entropy bonus coefficient (negative allowed)
  OptimizerKind policy_optimizer = OptimizerKind::kAdam;  // "adam" or "sgd"
  double policy_lr = 3e-4;                                // policy learning rate
  double adam_eps = 1e-5;                                 // Adam epsilon (both networks)

  // Value network.
  double value_lr = 1.5e-4;  // value learning rate (Adam)
  int value_epochs = 10;     // value epochs per iteration

  // TRPO step.
  double max_kl = 0.01;                            // KL bound delta (mean KL(old||new))
  double max_kl_final = 0.01;                      // final delta of the linear schedule
  KlSchedule kl_schedule = KlSchedule::kConstant;  // "constant" (released code) or "linear"
  double fisher_fraction = 0.1;                    // share of states in the Fisher-vector product
  int cg_iterations = 10;                          // conjugate-gradient iterations
  double cg_damping = 0.1;                         // damping added to the Fisher-vector product
  int max_backtracks = 10;                         // line-search halvings

  // Paper-era ([P]) behaviour switches.
  bool reward_return_reset = true;  // reset the running return at env resets ([M]); false = [P]
  bool welford_first_sample_quirk = true;  // n = 1 variance = mean^2, as the released RunningStat
  // Push each episode's terminal observation into the observation normaliser's statistics before
  // the reset observation, as the released Env.step filters every returned state ([M]); false
  // skips it (codelevel before this switch).
  bool push_terminal_observation = true;
  // The paper-era Gaussian ([P] models.py): log-likelihood, entropy and KL read exp(log_std) as
  // the variance while actions are still sampled with it as the std (algorithms.md §9); false is
  // [M]'s correct math. Added after the campaign started: a late key (train_config.cpp).
  bool sigma_as_variance = false;
  // The paper-era value-clipping loss ([P] value_loss_gae): the larger signed residual, squared,
  // instead of the larger squared residual ([M]); acts only with value_clipping on. A late key.
  bool value_clip_signed_max = false;

  // Diagnostics: trust-region stats on the train batch and a heldout batch every k iterations
  // (0 = off). The heldout batch is extra env steps not counted in the budget.
  int diagnostics_every = 10;

  // Checks cross-field constraints; throws InputError naming the field.
  void validate() const;
};

// Resolves the preset for (algo, env) and applies `overrides` ("key=value" strings).
TrainConfig resolve_config(const std::string& algo, const std::string& env,
                           const std::vector<std::string>& overrides);

// Applies one "key=value" override; throws InputError on an unknown key or a bad value.
void apply_override(TrainConfig& config, const std::string& key_value);

// Reads a fully resolved configuration back from its canonical TOML (to_toml's output, e.g.
// runs.config_toml); every key must be present, except that a missing late key is its default.
// Throws InputError naming `source` and the line.
TrainConfig parse_config_toml(const std::string& text, const std::string& source);

// The configuration as TOML text, every key in a fixed order (the canonical form), except that a
// late key (sigma_as_variance, value_clip_signed_max) appears only when it differs from its
// default.
std::string to_toml(const TrainConfig& config);

// The late keys that to_toml omits because they hold their defaults, one "key = value" line each.
std::string late_keys_at_default(const TrainConfig& config);

// Hex digest (16 digits) of the canonical TOML; identifies a configuration.
std::string config_hash(const TrainConfig& config);

// Names of the algorithm presets in reference/presets/.
std::vector<std::string> preset_names();

}  // namespace codelevel
