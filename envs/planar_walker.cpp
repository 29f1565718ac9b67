#include "envs/planar_walker.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace codelevel {

PlanarWalkerTask::PlanarWalkerTask(TaskInfo info, const MujocoTaskOptions& options,
                                   PlanarHealth health)
    : MujocoTask(std::move(info), options), health_(health) {}

void PlanarWalkerTask::before_step() { x_before_ = data_->qpos[0]; }

bool PlanarWalkerTask::healthy() const {
  const mjModel* m = model_.get();
  const double z = data_->qpos[1];
  const double angle = data_->qpos[2];
  if (health_.check_state_bound) {
    for (int i = 2; i < m->nq; ++i) {
      if (!(std::abs(data_->qpos[i]) < 100.0)) return false;  // NaN fails too
    }
    for (int i = 0; i < m->nv; ++i) {
      if (!(std::abs(data_->qvel[i]) < 100.0)) return false;
    }
  }
  return z > health_.min_z && z < health_.max_z && angle > -health_.max_abs_angle &&
         angle < health_.max_abs_angle;
}

void PlanarWalkerTask::score_step(std::span<const double> action, StepResult& out) {
  double ctrl = 0.0;
  for (double a : action) ctrl += a * a;
  out.terms[0] = (data_->qpos[0] - x_before_) / info_.dt;  // forward
  out.terms[1] = 1.0;                                      // healthy (paid on the fall too)
  out.terms[2] = -1e-3 * ctrl;                             // ctrl_cost on the raw action
  out.terminated = !healthy();
}

void PlanarWalkerTask::observe() {
  const mjModel* m = model_.get();
  double* o = obs_.data();
  for (int i = 1; i < m->nq; ++i) *o++ = data_->qpos[i];
  for (int i = 0; i < m->nv; ++i) *o++ = std::clamp(data_->qvel[i], -10.0, 10.0);
}

namespace {

TaskInfo planar_info(const char* name, GymVersion version, int obs_dim) {
  TaskInfo info;
  const bool v2 = version == GymVersion::kV2;
  info.id = std::string(name) + (v2 ? "-v2" : "-v4");
  info.flavor_note = v2 ? "2019 physics (MuJoCo 1.50 via mujoco-py): legacy capsule inertia"
                        : "Gymnasium v4 on MuJoCo >= 2.2.1: exact capsule inertia";
  info.obs_dim = obs_dim;
  info.reward_terms = {"forward", "healthy", "ctrl_cost"};
  info.reset_noise_scale = 5e-3;
  return info;
}

}  // namespace

std::unique_ptr<Task> make_hopper(GymVersion version) {
  MujocoTaskOptions opt;
  opt.model_name = "hopper";
  opt.inertia = version == GymVersion::kV2 ? InertiaFlavor::kLegacy : InertiaFlavor::kExact;
  opt.frame_skip = 4;
  PlanarHealth health{0.7, INFINITY, 0.2, true};
  return std::make_unique<PlanarWalkerTask>(planar_info("Hopper", version, 11), opt, health);
}

std::unique_ptr<Task> make_walker2d(GymVersion version) {
  MujocoTaskOptions opt;
  opt.model_name = "walker2d";
  opt.inertia = version == GymVersion::kV2 ? InertiaFlavor::kLegacy : InertiaFlavor::kExact;
  opt.frame_skip = 4;
  PlanarHealth health{0.8, 2.0, 1.0, false};
  return std::make_unique<PlanarWalkerTask>(planar_info("Walker2d", version, 17), opt, health);
}

}  // namespace codelevel
