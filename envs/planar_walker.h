// Hopper and Walker2d share one structure: planar root (rootx, rootz, rooty), observation
// [qpos[1:], clip(qvel, -10, 10)], reward forward + healthy - 1e-3 |a|^2, with a height/angle
// health check.
#pragma once

#include "envs/mujoco_task.h"
#include "envs/task_factories.h"

namespace codelevel {

// Health thresholds of a planar walker (strict inequalities, as Gym).
struct PlanarHealth {
  double min_z;            // torso height qpos[1] must exceed this (m)
  double max_z;            // and stay below this (m; +inf for Hopper)
  double max_abs_angle;    // |qpos[2]| (rad) must stay below this
  bool check_state_bound;  // Hopper: every |qpos[2:]|, |qvel| < 100 and finite
};

// A Hopper- or Walker2d-style task.
class PlanarWalkerTask : public MujocoTask {
 public:
  PlanarWalkerTask(TaskInfo info, const MujocoTaskOptions& options, PlanarHealth health);

 protected:
  void before_step() override;
  void score_step(std::span<const double> action, StepResult& out) override;
  void observe() override;

 private:
  bool healthy() const;
  PlanarHealth health_;
  double x_before_ = 0.0;  // qpos[0] before the step (m)
};

}  // namespace codelevel
