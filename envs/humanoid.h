// Humanoid (envs.md §A.3, §B.4): every coefficient of the task, by name.
#pragma once

namespace codelevel {

// Every constant of Humanoid-v2 / Humanoid-v4 (Gym humanoid.py / humanoid_v4.py).
struct HumanoidConstants {
  const char* model_name;        // MJCF model (envs/models/<name>.xml)
  int obs_dim;                   // observation size (qpos[2:], qvel, cinert, cvel, qfrc, cfrc_ext)
  int frame_skip;                // physics steps per env step
  double reset_noise_scale;      // reset noise half-width on qpos and qvel
  double forward_reward_weight;  // forward = weight * (COM_x after - before) / dt
  double healthy_reward;         // reward per env step
  double ctrl_cost_weight;       // ctrl_cost = -weight * |ctrl|^2
  double contact_cost_weight;    // v2 only: contact_cost = -min(weight * |cfrc_ext|^2, max)
  double contact_cost_max;       // that cap
  double min_z;                  // torso height qpos[2] must exceed this (m)
  double max_z;                  // and stay below this (m)
  double relative_step_cost;     // TaskInfo::relative_step_cost
  double rollout_factor_ppo;     // TaskInfo::rollout_factor_ppo
  double rollout_factor_trpo;    // TaskInfo::rollout_factor_trpo
  int bench_iterations;          // TaskInfo::bench_iterations
};

// Humanoid's constants.
inline constexpr HumanoidConstants kHumanoidConstants{
    .model_name = "humanoid",
    .obs_dim = 376,
    .frame_skip = 5,
    .reset_noise_scale = 1e-2,
    .forward_reward_weight = 1.25,
    .healthy_reward = 5.0,
    .ctrl_cost_weight = 0.1,
    .contact_cost_weight = 0.5e-6,
    .contact_cost_max = 10.0,
    .min_z = 1.0,
    .max_z = 2.0,
    .relative_step_cost = 12.0,   // ~700 env steps/s on one core, updates included
    .rollout_factor_ppo = 1.40,   // one seed-0 agent at 999,424 steps, 2026-12-16
    .rollout_factor_trpo = 1.48,  // likewise
    .bench_iterations = 4,
};

}  // namespace codelevel
