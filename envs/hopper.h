// Hopper (envs.md §A.1, §B.2): every coefficient of the task, by name.
#pragma once

#include <cmath>

#include "envs/planar_walker.h"

namespace codelevel {

// Hopper-v2 / Hopper-v4 (Gym hopper.py / hopper_v4.py).
inline constexpr PlanarWalkerConstants kHopperConstants{
    .name = "Hopper",
    .model_name = "hopper",
    .obs_dim = 11,
    .frame_skip = 4,
    .reset_noise_scale = 5e-3,
    .healthy_reward = 1.0,
    .ctrl_cost_weight = 1e-3,
    .obs_velocity_clip = 10.0,
    .min_z = 0.7,
    .max_z = INFINITY,
    .max_abs_angle = 0.2,
    .check_state_bound = true,
    .state_bound = 100.0,
    .relative_step_cost = 1.0,    // ~8,500 env steps/s on one core, updates included
    .rollout_factor_ppo = 0.98,   // one seed-0 agent at 999,424 steps, 2026-12-16
    .rollout_factor_trpo = 0.92,  // likewise
    .bench_iterations = 10,
};

}  // namespace codelevel
