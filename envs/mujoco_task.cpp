#include "envs/mujoco_task.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "common/error.h"

namespace codelevel {
namespace {

// BarePhysics on a private mjData of a shared compiled model.
class MujocoBarePhysics : public BarePhysics {
 public:
  MujocoBarePhysics(std::shared_ptr<const mjModel> model, int frame_skip)
      : model_(std::move(model)), data_(mj_makeData(model_.get())), frame_skip_(frame_skip) {
    reset();
  }
  ~MujocoBarePhysics() override { mj_deleteData(data_); }
  MujocoBarePhysics(const MujocoBarePhysics&) = delete;
  MujocoBarePhysics& operator=(const MujocoBarePhysics&) = delete;

  void step(std::span<const double> control) override {
    const mjModel* m = model_.get();
    for (int i = 0; i < m->nu; ++i) data_->ctrl[i] = control[i];
    for (int k = 0; k < frame_skip_; ++k) mj_step(m, data_);
  }
  void reset() override {
    mj_resetData(model_.get(), data_);
    mj_forward(model_.get(), data_);
  }
  int frame_skip() const override { return frame_skip_; }
  double probe() const override { return data_->qpos[0]; }

 private:
  std::shared_ptr<const mjModel> model_;
  mjData* data_ = nullptr;
  int frame_skip_ = 1;
};

}  // namespace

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

std::unique_ptr<BarePhysics> MujocoTask::bare_physics() const {
  return std::make_unique<MujocoBarePhysics>(model_, options_.frame_skip);
}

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
