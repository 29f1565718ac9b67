// Hopper and Walker2d share one structure: planar root (rootx, rootz, rooty), observation
// [qpos[1:], clip(qvel, -v, v)], reward forward + healthy - w |a|^2, with a height/angle health
// check. Each task's coefficients are one PlanarWalkerConstants (envs/hopper.h,
// envs/walker2d.h).
#pragma once

#include "envs/mujoco_task.h"
#include "envs/task_factories.h"

namespace codelevel {

// Every constant of a planar walker task, by name (Gym's values; strict health inequalities).
struct PlanarWalkerConstants {
  const char* name;            // env id without the version, e.g. "Hopper"
  const char* model_name;      // MJCF model (envs/models/<name>.xml)
  int obs_dim;                 // observation size: nq - 1 + nv
  int frame_skip;              // physics steps per env step
  double reset_noise_scale;    // reset noise half-width on qpos and qvel
  double healthy_reward;       // reward per env step, paid on the falling step too
  double ctrl_cost_weight;     // ctrl_cost = -ctrl_cost_weight * |a|^2 on the raw action
  double obs_velocity_clip;    // |qvel| in the observation clipped to this (m/s, rad/s)
  double min_z;                // torso height qpos[1] must exceed this (m)
  double max_z;                // and stay below this (m; +inf for Hopper)
  double max_abs_angle;        // |qpos[2]| (rad) must stay below this
  bool check_state_bound;      // every |qpos[2:]|, |qvel| must stay below state_bound (and finite)
  double state_bound;          // that bound (m, rad, m/s, rad/s)
  double relative_step_cost;   // TaskInfo::relative_step_cost
  double rollout_factor_ppo;   // TaskInfo::rollout_factor_ppo
  double rollout_factor_trpo;  // TaskInfo::rollout_factor_trpo
  int bench_iterations;        // TaskInfo::bench_iterations
};

// A Hopper- or Walker2d-style task.
class PlanarWalkerTask : public MujocoTask {
 public:
  PlanarWalkerTask(TaskInfo info, const MujocoTaskOptions& options,
                   const PlanarWalkerConstants& constants);

 protected:
  void before_step() override;
  void score_step(std::span<const double> action, StepResult& out) override;
  void observe() override;

 private:
  bool healthy() const;
  PlanarWalkerConstants c_;
  double x_before_ = 0.0;  // qpos[0] before the step (m)
};

// The planar walker task of `constants` in the physics generation `version`.
std::unique_ptr<Task> make_planar_walker(const PlanarWalkerConstants& constants,
                                         GymVersion version);

}  // namespace codelevel
