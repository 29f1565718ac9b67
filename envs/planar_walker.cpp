#include "envs/planar_walker.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "envs/hopper.h"
#include "envs/walker2d.h"

namespace codelevel {

PlanarWalkerTask::PlanarWalkerTask(TaskInfo info, const MujocoTaskOptions& options,
                                   const PlanarWalkerConstants& constants)
    : MujocoTask(std::move(info), options), c_(constants) {}

void PlanarWalkerTask::before_step() { x_before_ = data_->qpos[0]; }

bool PlanarWalkerTask::healthy() const {
  const mjModel* m = model_.get();
  const double z = data_->qpos[1];
  const double angle = data_->qpos[2];
  if (c_.check_state_bound) {
    for (int i = 2; i < m->nq; ++i) {
      if (!(std::abs(data_->qpos[i]) < c_.state_bound)) return false;  // NaN fails too
    }
    for (int i = 0; i < m->nv; ++i) {
      if (!(std::abs(data_->qvel[i]) < c_.state_bound)) return false;
    }
  }
  return z > c_.min_z && z < c_.max_z && angle > -c_.max_abs_angle && angle < c_.max_abs_angle;
}

void PlanarWalkerTask::score_step(std::span<const double> action, StepResult& out) {
  double ctrl = 0.0;
  for (double a : action) ctrl += a * a;
  out.terms[0] = (data_->qpos[0] - x_before_) / info_.dt;  // forward
  out.terms[1] = c_.healthy_reward;                        // healthy (paid on the fall too)
  out.terms[2] = -c_.ctrl_cost_weight * ctrl;              // ctrl_cost on the raw action
  out.terminated = !healthy();
}

void PlanarWalkerTask::observe() {
  const mjModel* m = model_.get();
  double* o = obs_.data();
  for (int i = 1; i < m->nq; ++i) *o++ = data_->qpos[i];
  for (int i = 0; i < m->nv; ++i) {
    *o++ = std::clamp(data_->qvel[i], -c_.obs_velocity_clip, c_.obs_velocity_clip);
  }
}

std::unique_ptr<Task> make_planar_walker(const PlanarWalkerConstants& c, GymVersion version) {
  const bool v2 = version == GymVersion::kV2;
  TaskInfo info;
  info.id = std::string(c.name) + (v2 ? "-v2" : "-v4");
  info.flavor_note = v2 ? "2019 physics (MuJoCo 1.50 via mujoco-py): legacy capsule inertia"
                        : "Gymnasium v4 on MuJoCo >= 2.2.1: exact capsule inertia";
  info.obs_dim = c.obs_dim;
  info.reward_terms = {"forward", "healthy", "ctrl_cost"};
  info.reset_noise_scale = c.reset_noise_scale;
  info.relative_step_cost = c.relative_step_cost;
  info.rollout_factor_ppo = c.rollout_factor_ppo;
  info.rollout_factor_trpo = c.rollout_factor_trpo;
  info.bench_iterations = c.bench_iterations;
  MujocoTaskOptions opt;
  opt.model_name = c.model_name;
  opt.inertia = v2 ? InertiaFlavor::kLegacy : InertiaFlavor::kExact;
  opt.frame_skip = c.frame_skip;
  return std::make_unique<PlanarWalkerTask>(std::move(info), opt, c);
}

std::unique_ptr<Task> make_hopper(GymVersion version) {
  return make_planar_walker(kHopperConstants, version);
}

std::unique_ptr<Task> make_walker2d(GymVersion version) {
  return make_planar_walker(kWalker2dConstants, version);
}

}  // namespace codelevel
