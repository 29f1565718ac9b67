// One agent's training loop shared by PPO and TRPO ([M] Trainer.train_step, algorithms.md §4.1):
// reset, roll out T steps, GAE, (diagnostics: heldout batch), value step, policy step.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "algos/gaussian_policy.h"
#include "algos/observation_normalizer.h"
#include "algos/optimizer.h"
#include "algos/ppo_loss.h"
#include "algos/reward_scaling.h"
#include "algos/train_config.h"
#include "algos/trust_region.h"
#include "algos/value_function.h"
#include "algos/value_loss.h"
#include "envs/task.h"

namespace codelevel {

// Thrown when a run diverges (NaN/Inf in losses, parameters, actions or observations).
class DivergenceError : public std::runtime_error {
 public:
  explicit DivergenceError(const std::string& what) : std::runtime_error(what) {}
};

// A completed training episode.
struct EpisodeRecord {
  int iteration = 0;       // iteration it finished in (0-based)
  int length = 0;          // env steps
  double ret = 0.0;        // true (unscaled, undiscounted) return
  bool truncated = false;  // ended by the time limit rather than termination
};

// Trust-region diagnostics of one iteration (algorithms.md §7).
struct IterationDiagnostics {
  TrustRegionStats train;    // on the training batch
  TrustRegionStats heldout;  // on a fresh heldout batch of the same policy
};

// Everything logged per iteration.
struct IterationMetrics {
  int iteration = 0;             // 0-based iteration index
  std::int64_t env_steps = 0;    // training env steps so far (heldout batches not counted)
  double mean_return = -1.0;     // mean true return of episodes finished this iteration (-1: none)
  int episodes = 0;              // episodes counted in mean_return
  double policy_loss = 0.0;      // PPO: mean minibatch loss of the last epoch; TRPO: -surrogate
  double value_loss = 0.0;       // mean minibatch value loss of the last value epoch
  double entropy = 0.0;          // entropy of the sampling distribution after the update (nats)
  double mean_std = 0.0;         // mean action std after the update
  double policy_lr = 0.0;        // policy learning rate used (PPO)
  double value_lr = 0.0;         // value learning rate used
  double kl_bound = 0.0;         // TRPO delta used (0 for PPO)
  int trpo_accepted_step = -1;   // TRPO line-search step index accepted (-1: none or PPO)
  double seconds_rollout = 0.0;  // wall time of the rollout (s)
  double seconds_gae = 0.0;      // wall time of value prediction + GAE (s)
  double seconds_value = 0.0;    // wall time of the value step (s)
  double seconds_policy = 0.0;   // wall time of the policy step (s)
  bool has_diagnostics = false;  // diagnostics computed this iteration
  IterationDiagnostics diagnostics;
};

// Trains one agent; all randomness comes from streams derived from `seed`.
class Trainer {
 public:
  // Builds task, networks, normalizers and optimizers for a validated config.
  Trainer(const TrainConfig& config, std::uint64_t seed);

  // Runs one iteration and returns its metrics; throws DivergenceError on NaN/Inf.
  IterationMetrics run_iteration();

  // Serializes the complete training state at an iteration boundary: both networks, both
  // optimizer states, normalizer statistics, every RNG stream, counters and episodes. Restoring it
  // continues bit-identically to an uninterrupted run.
  std::string checkpoint() const;
  // Restores a checkpoint() of a trainer with the same configuration; throws InputError if the
  // checkpoint is malformed or belongs to another configuration.
  void restore(const std::string& bytes);

  // Iterations completed.
  int iteration() const { return iteration_; }
  // Whether all configured iterations have run.
  bool finished() const { return iteration_ >= config_.iterations; }
  // Episodes completed so far (training batches only).
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  // The configuration.
  const TrainConfig& config() const { return config_; }
  // The policy (for tests and evaluation).
  const GaussianPolicy& policy() const { return policy_; }
  // The value function.
  const ValueFunction& value_function() const { return value_; }
  // The observation normaliser (its running statistics).
  const ObservationNormalizer& observation_normalizer() const { return obs_norm_; }

 private:
  // A batch of T transitions (columns are time steps).
  struct Batch {
    Matrix obs;         // normalized observations (obs_dim x T)
    Matrix actions;     // raw sampled actions (act_dim x T)
    Vector log_probs;   // sampling-time log-probs (T)
    Vector rewards;     // scaled and clipped rewards (T)
    Vector not_done;    // 1 unless the step ended an episode (T)
    Vector values;      // V_old(s_t) (T)
    Vector advantages;  // raw GAE advantages (T)
    Vector targets;     // value targets V_old + A (T)
  };

  void collect(Batch& batch, std::vector<EpisodeRecord>* finished);
  void reset_env();
  void value_step(double lr, IterationMetrics& m);
  void ppo_policy_step(double lr, IterationMetrics& m);
  void trpo_policy_step(double kl_bound, IterationMetrics& m);
  double learning_rate_factor() const;
  void check_finite(const char* what, const Vector& v) const;

  TrainConfig config_;
  std::unique_ptr<Task> task_;
  GaussianPolicy policy_;
  ValueFunction value_;
  ObservationNormalizer obs_norm_;
  RewardScaler reward_scaler_;
  Optimizer policy_opt_, value_opt_;
  PpoLoss ppo_loss_;
  ValueLoss value_loss_;
  Rng sampling_rng_, shuffle_rng_, fisher_rng_;
  Batch batch_, heldout_;
  Vector obs_;                  // current normalized observation (obs_dim)
  StatVector raw_obs_;          // scratch raw observation in double (obs_dim)
  Vector action_;               // scratch sampled action (act_dim)
  Eigen::VectorXd env_action_;  // action_ in double, as Task::step takes it (act_dim)
  Vector grad_policy_, grad_value_;
  std::vector<int> order_;  // minibatch permutation (T)
  std::vector<EpisodeRecord> episodes_;
  int iteration_ = 0;
  std::int64_t env_steps_ = 0;
  double episode_return_ = 0.0;
  int episode_length_ = 0;
};

}  // namespace codelevel
