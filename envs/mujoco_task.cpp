#include "envs/mujoco_task.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "common/error.h"

namespace codelevel {

MujocoTask::MujocoTask(TaskInfo info, const MujocoTaskOptions& options)
    : info_(std::move(info)),
      model_(load_task_model(options.model_name, options.inertia)),
      data_(mj_makeData(model_.get())),
      obs_(static_cast<std::size_t>(info_.obs_dim), 0.0),
      options_(options),
      noise_scale_(info_.reset_noise_scale) {
  const mjModel* m = model_.get();
  info_.act_dim = m->nu;
  info_.dt = m->opt.timestep * options_.frame_skip;
  info_.action_low.resize(m->nu);
  info_.action_high.resize(m->nu);
  for (int i = 0; i < m->nu; ++i) {
    info_.action_low[i] = m->actuator_ctrlrange[2 * i];
    info_.action_high[i] = m->actuator_ctrlrange[2 * i + 1];
  }
}

MujocoTask::~MujocoTask() { mj_deleteData(data_); }

void MujocoTask::reset() {
  const mjModel* m = model_.get();
  mj_resetData(m, data_);
  const double s = noise_scale_;
  for (int i = 0; i < m->nq; ++i) data_->qpos[i] = m->qpos0[i] + rng_.uniform(-s, s);
  for (int i = 0; i < m->nv; ++i) data_->qvel[i] = rng_.uniform(-s, s);
  mj_forward(m, data_);
  steps_ = 0;
  observe();
}

StepResult MujocoTask::step(std::span<const double> action) {
  const mjModel* m = model_.get();
  if (static_cast<int>(action.size()) != m->nu) {
    throw InputError(info_.id + ": action has " + std::to_string(action.size()) +
                     " components, expected " + std::to_string(m->nu));
  }
  for (int i = 0; i < m->nu; ++i) {
    if (!std::isfinite(action[i])) {
      throw InputError(info_.id + ": non-finite action component " + std::to_string(i) +
                       " at env step " + std::to_string(steps_ + 1));
    }
  }
  before_step();
  for (int i = 0; i < m->nu; ++i) data_->ctrl[i] = action[i];  // raw; MuJoCo clamps internally
  for (int k = 0; k < options_.frame_skip; ++k) mj_step(m, data_);
  if (options_.post_constraint) mj_rnePostConstraint(m, data_);
  ++steps_;
  StepResult out;
  score_step(action, out);
  out.reward = 0.0;
  for (double t : out.terms) out.reward += t;
  out.truncated = !out.terminated && steps_ >= info_.max_episode_steps;
  observe();
  return out;
}

}  // namespace codelevel
