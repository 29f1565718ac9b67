// Walker2d (envs.md §A.2, §B.3): every coefficient of the task, by name.
#pragma once

#include "envs/planar_walker.h"

namespace codelevel {

// Walker2d-v2 / Walker2d-v4 (Gym walker2d.py / walker2d_v4.py).
inline constexpr PlanarWalkerConstants kWalker2dConstants{
    .name = "Walker2d",
    .model_name = "walker2d",
    .obs_dim = 17,
    .frame_skip = 4,
    .reset_noise_scale = 5e-3,
    .healthy_reward = 1.0,
    .ctrl_cost_weight = 1e-3,
    .obs_velocity_clip = 10.0,
    .min_z = 0.8,
    .max_z = 2.0,
    .max_abs_angle = 1.0,
    .check_state_bound = false,
    .state_bound = 100.0,
    .relative_step_cost = 1.7,    // ~5,000 env steps/s on one core, updates included
    .rollout_factor_ppo = 1.17,   // one seed-0 agent at 999,424 steps, 2026-12-16
    .rollout_factor_trpo = 1.30,  // likewise
    .bench_iterations = 10,
};

}  // namespace codelevel
