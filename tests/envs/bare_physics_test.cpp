// Task::bare_physics: the same physics as Task::step (bit for bit from a noise-free reset), on a
// state of its own, with the task's frame_skip.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "envs/mujoco_task.h"
#include "envs/task.h"

namespace codelevel {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(BarePhysics, StepsTheTaskPhysicsBitForBitOnItsOwnState) {
  for (const std::string& id : task_ids()) {
    auto task = make_task(id);
    const auto* mujoco = dynamic_cast<const MujocoTask*>(task.get());
    ASSERT_NE(mujoco, nullptr) << id;
    const mjModel* m = mujoco->model();
    const auto bare = task->bare_physics();
    EXPECT_EQ(bare->frame_skip(), static_cast<int>(std::lround(task->info().dt / m->opt.timestep)))
        << id;
    task->set_reset_noise(0.0);
    task->reset();
    const int act_dim = task->info().act_dim;
    for (int t = 0; t < 20; ++t) {
      std::vector<double> a(static_cast<std::size_t>(act_dim));
      for (int i = 0; i < act_dim; ++i) a[i] = 0.4 * std::sin(0.7 * t + i);
      task->step(a);  // termination does not stop the physics
      bare->step(a);
      ASSERT_TRUE(same_bits(bare->probe(), mujoco->data()->qpos[0])) << id << " step " << t;
    }
    // Its reset returns to the initial state and leaves the task alone.
    const double task_x = mujoco->data()->qpos[0];
    bare->reset();
    EXPECT_EQ(bare->probe(), m->qpos0[0]) << id;
    EXPECT_TRUE(same_bits(mujoco->data()->qpos[0], task_x)) << id;
  }
}

}  // namespace
}  // namespace codelevel
