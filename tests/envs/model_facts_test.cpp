// Compiled-model facts: dimensions, action bounds, total masses in both inertia flavors.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "envs/model_library.h"
#include "envs/mujoco_task.h"
#include "envs/task.h"

namespace codelevel {
namespace {

double total_mass(const mjModel* m) {
  double s = 0;
  for (int b = 0; b < m->nbody; ++b) s += m->body_mass[b];
  return s;
}

struct Facts {
  const char* id;
  int nq, nv, nu, obs_dim;
  double bound, mass;
};

class ModelFacts : public ::testing::TestWithParam<Facts> {};

TEST_P(ModelFacts, DimensionsBoundsAndMass) {
  const Facts f = GetParam();
  auto task = make_task(f.id);
  auto* mt = dynamic_cast<MujocoTask*>(task.get());
  ASSERT_NE(mt, nullptr);
  const mjModel* m = mt->model();
  EXPECT_EQ(m->nq, f.nq);
  EXPECT_EQ(m->nv, f.nv);
  EXPECT_EQ(m->nu, f.nu);
  EXPECT_EQ(task->info().obs_dim, f.obs_dim);
  EXPECT_EQ(task->info().act_dim, f.nu);
  task->reset();
  EXPECT_EQ(static_cast<int>(task->observation().size()), f.obs_dim);
  for (int i = 0; i < f.nu; ++i) {
    EXPECT_EQ(task->info().action_low[i], -f.bound);
    EXPECT_EQ(task->info().action_high[i], f.bound);
  }
  EXPECT_NEAR(total_mass(m), f.mass, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(AllTasks, ModelFacts,
                         ::testing::Values(Facts{"Hopper-v4", 6, 6, 3, 11, 1.0, 15.82001341},
                                           Facts{"Hopper-v2", 6, 6, 3, 11, 1.0, 15.2649987},
                                           Facts{"Walker2d-v4", 9, 9, 6, 17, 1.0, 23.67713663},
                                           Facts{"Walker2d-v2", 9, 9, 6, 17, 1.0, 22.6980069},
                                           Facts{"Humanoid-v4", 24, 23, 17, 376, 0.4, 42.11603049},
                                           Facts{"Humanoid-v2", 24, 23, 17, 376, 0.4, 39.6458171}),
                         [](const auto& info) {
                           std::string s = info.param.id;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

// Per-body legacy inertials against envs.md §A.0-L.
TEST(LegacyInertia, MatchesSpecTable) {
  auto hop = load_task_model("hopper", InertiaFlavor::kLegacy);
  EXPECT_NEAR(hop->body_mass[1], 3.5342917353, 1e-9);
  EXPECT_NEAR(hop->body_mass[4], 5.0893800988, 1e-9);
  EXPECT_NEAR(hop->body_inertia[3 * 4 + 0], 0.090463731256, 1e-11);
  EXPECT_NEAR(hop->body_inertia[3 * 4 + 2], 0.0091608841779, 1e-12);
  EXPECT_NEAR(hop->body_ipos[3 * 2 + 2], -0.225, 1e-12);
  auto hum = load_task_model("humanoid", InertiaFlavor::kLegacy);
  EXPECT_NEAR(hum->body_mass[1], 8.3220789390, 1e-9);
  EXPECT_NEAR(hum->body_ipos[3 * 1 + 0], -0.0024462061, 1e-10);
  EXPECT_NEAR(hum->body_inertia[3 * 1 + 0], 0.15914042960, 1e-10);
  EXPECT_NEAR(hum->body_mass[11], 1.1983431310, 1e-9);
  auto exact = load_task_model("humanoid", InertiaFlavor::kExact);
  EXPECT_NEAR(exact->body_mass[1], 8.9074623705, 1e-9);
}

// Legacy inertia must not change collision geometry.
TEST(LegacyInertia, GeomsUnchanged) {
  auto a = load_task_model("walker2d", InertiaFlavor::kLegacy);
  auto b = load_task_model("walker2d", InertiaFlavor::kExact);
  ASSERT_EQ(a->ngeom, b->ngeom);
  for (int i = 0; i < a->ngeom; ++i) {
    EXPECT_EQ(a->geom_type[i], b->geom_type[i]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a->geom_size[3 * i + k], b->geom_size[3 * i + k]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a->geom_friction[3 * i + k], b->geom_friction[3 * i + k]);
  }
}

}  // namespace
}  // namespace codelevel
