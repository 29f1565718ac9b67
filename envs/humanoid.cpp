// Humanoid (envs.md §A.3, §B.4). Observation (376): qpos[2:], qvel, cinert, cvel, qfrc_actuator,
// cfrc_ext. Reward: 1.25 * (COM_x after - COM_x before) / dt + 5 - 0.1 * |ctrl|^2 [- contact].
//   Humanoid-v2: legacy inertia; mj_rnePostConstraint after the frame_skip loop so cfrc_ext is
//     live (as on MuJoCo 1.50); contact cost min(0.5e-6 * |cfrc_ext|^2, 10); ctrl cost on the
//     clamped control (MuJoCo <= 2.2.0 clamped data.ctrl in place).
//   Humanoid-v4: exact inertia; mj_rnePostConstraint after the loop; no contact cost; ctrl cost
//     on the raw control (MuJoCo >= 2.2.1 leaves data.ctrl raw).
#include <mujoco/mujoco.h>

#include <algorithm>

#include "envs/humanoid.h"
#include "envs/mujoco_task.h"
#include "envs/task_factories.h"

namespace codelevel {
namespace {

class HumanoidTask : public MujocoTask {
 public:
  HumanoidTask(TaskInfo info, const MujocoTaskOptions& options, bool legacy)
      : MujocoTask(std::move(info), options), legacy_(legacy) {}

 protected:
  void before_step() override { com_x_before_ = com_x(); }

  void score_step(std::span<const double> action, StepResult& out) override {
    const mjModel* m = model_.get();
    double ctrl = 0.0;
    for (int i = 0; i < m->nu; ++i) {
      const double c = legacy_ ? std::clamp(action[i], m->actuator_ctrlrange[2 * i],
                                            m->actuator_ctrlrange[2 * i + 1])
                               : action[i];
      ctrl += c * c;
    }
    const HumanoidConstants& k = kHumanoidConstants;
    out.terms[0] = k.forward_reward_weight * (com_x() - com_x_before_) / info_.dt;  // forward
    out.terms[1] = k.healthy_reward;                                                // healthy
    out.terms[2] = -k.ctrl_cost_weight * ctrl;                                      // ctrl_cost
    if (legacy_) {
      double sq = 0.0;
      for (int i = 0; i < 6 * m->nbody; ++i) sq += data_->cfrc_ext[i] * data_->cfrc_ext[i];
      out.terms[3] = -std::min(k.contact_cost_weight * sq, k.contact_cost_max);  // contact_cost
    }
    const double z = data_->qpos[2];
    out.terminated = !(z > k.min_z && z < k.max_z);
  }

  void observe() override {
    const mjModel* m = model_.get();
    double* o = obs_.data();
    o = std::copy(data_->qpos + 2, data_->qpos + m->nq, o);
    o = std::copy(data_->qvel, data_->qvel + m->nv, o);
    o = std::copy(data_->cinert, data_->cinert + 10 * m->nbody, o);
    o = std::copy(data_->cvel, data_->cvel + 6 * m->nbody, o);
    o = std::copy(data_->qfrc_actuator, data_->qfrc_actuator + m->nv, o);
    std::copy(data_->cfrc_ext, data_->cfrc_ext + 6 * m->nbody, o);
  }

 private:
  // Mass-weighted mean of body COM x positions (kg-weighted, m).
  double com_x() const {
    const mjModel* m = model_.get();
    double num = 0.0, den = 0.0;
    for (int b = 0; b < m->nbody; ++b) {
      num += m->body_mass[b] * data_->xipos[3 * b];
      den += m->body_mass[b];
    }
    return num / den;
  }

  bool legacy_;
  double com_x_before_ = 0.0;
};

}  // namespace

std::unique_ptr<Task> make_humanoid(GymVersion version) {
  const bool v2 = version == GymVersion::kV2;
  TaskInfo info;
  info.id = v2 ? "Humanoid-v2" : "Humanoid-v4";
  info.flavor_note = v2 ? "2019 physics (MuJoCo 1.50 via mujoco-py): legacy capsule inertia, "
                          "live contact forces and contact cost, ctrl cost on clamped control"
                        : "Gymnasium v4 on MuJoCo >= 2.2.1: exact inertia, live cfrc_ext, "
                          "no contact cost, ctrl cost on raw control";
  const HumanoidConstants& k = kHumanoidConstants;
  info.obs_dim = k.obs_dim;
  info.reward_terms = {"forward", "healthy", "ctrl_cost"};
  if (v2) info.reward_terms.push_back("contact_cost");
  info.reset_noise_scale = k.reset_noise_scale;
  info.relative_step_cost = k.relative_step_cost;
  info.rollout_factor_ppo = k.rollout_factor_ppo;
  info.rollout_factor_trpo = k.rollout_factor_trpo;
  info.bench_iterations = k.bench_iterations;
  MujocoTaskOptions opt;
  opt.model_name = k.model_name;
  opt.inertia = v2 ? InertiaFlavor::kLegacy : InertiaFlavor::kExact;
  opt.frame_skip = k.frame_skip;
  opt.post_constraint = true;
  return std::make_unique<HumanoidTask>(std::move(info), opt, v2);
}

}  // namespace codelevel
