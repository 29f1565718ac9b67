// The task interface the algorithms use: a Gym-style MuJoCo locomotion task without any MuJoCo
// types. Each instance owns its physics state and its own seeded reset-noise stream.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "common/rng.h"
#include "envs/bare_physics.h"

namespace codelevel {

// Static facts about a task.
struct TaskInfo {
  std::string id;                         // env id, e.g. "Hopper-v2"
  std::string flavor_note;                // one line: what physics flavor this id reproduces
  int obs_dim = 0;                        // observation size
  int act_dim = 0;                        // action size (= model nu)
  std::vector<double> action_low;         // per-component lower action bound (act_dim)
  std::vector<double> action_high;        // per-component upper action bound (act_dim)
  std::vector<std::string> reward_terms;  // names of the reward terms, in StepResult::terms order
  int max_episode_steps = 1000;           // time limit (env steps); reaching it is truncation
  double dt = 0.0;                        // env step duration (s) = timestep * frame_skip
  double reset_noise_scale = 0.0;         // default reset noise half-width s (qpos and qvel)
  // Training cost of one env step relative to Hopper's, updates included (sweep scheduling and
  // progress; dimensionless).
  double relative_step_cost = 1.0;
  // Measured rollout cost of a training env step relative to the calibrated physics cost, per
  // policy step method (harness/step_cost.h; dimensionless).
  double rollout_factor_ppo = 1.0;
  double rollout_factor_trpo = 1.0;
  int bench_iterations = 10;  // default training iterations of `codelevel bench physics-limit`
};

// Maximum number of separately reported reward terms of any task.
inline constexpr int kMaxRewardTerms = 4;

// Outcome of one env step.
struct StepResult {
  double reward = 0.0;                          // total reward (sum of terms, signed)
  std::array<double, kMaxRewardTerms> terms{};  // signed reward terms (costs are negative)
  bool terminated = false;                      // unhealthy state reached (MDP end)
  bool truncated = false;                       // time limit reached without termination
};

// A MuJoCo locomotion task behaving like its Gym counterpart.
class Task {
 public:
  virtual ~Task() = default;

  // Static facts (dims, bounds, reward term names).
  virtual const TaskInfo& info() const = 0;

  // Reseeds the task's own reset-noise stream.
  virtual void seed(std::uint64_t seed) = 0;

  // Overrides the reset-noise half-width s (default: the task's Gym value).
  virtual void set_reset_noise(double scale) = 0;

  // Starts a new episode (mj_resetData, uniform noise on qpos then qvel, mj_forward).
  virtual void reset() = 0;

  // Applies a raw action (act_dim values, not clipped) for frame_skip physics steps.
  virtual StepResult step(std::span<const double> action) = 0;

  // The current observation (obs_dim values), valid until the next reset() or step().
  virtual std::span<const double> observation() const = 0;

  // Env steps taken in the current episode.
  virtual int episode_steps() const = 0;

  // The reset-noise stream (exposed for checkpoints).
  virtual Rng& rng() = 0;

  // A bare simulator of this task's model with a state of its own (the task is not touched).
  virtual std::unique_ptr<BarePhysics> bare_physics() const = 0;
};

// Creates the task with the given env id; throws InputError naming an unknown id.
std::unique_ptr<Task> make_task(const std::string& id);

// All known env ids, in display order.
std::vector<std::string> task_ids();

// The static facts of the task with the given env id (built once per id); throws InputError
// naming an unknown id.
const TaskInfo& task_info(const std::string& id);

}  // namespace codelevel
