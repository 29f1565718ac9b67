// Constructors of the concrete tasks (internal to envs/; users call make_task).
#pragma once

#include <memory>

#include "envs/task.h"

namespace codelevel {

// Gym physics generation a task id reproduces.
enum class GymVersion {
  kV2,  // 2019 physics the paper ran: MuJoCo 1.50 via mujoco-py (legacy inertia, live cfrc_ext)
  kV4,  // Gymnasium v4 on MuJoCo >= 2.2.1 (exact inertia)
};

// Hopper (envs.md §A.1, §B.2).
std::unique_ptr<Task> make_hopper(GymVersion version);
// Walker2d (envs.md §A.2, §B.3).
std::unique_ptr<Task> make_walker2d(GymVersion version);
// Humanoid (envs.md §A.3, §B.4).
std::unique_ptr<Task> make_humanoid(GymVersion version);

}  // namespace codelevel
