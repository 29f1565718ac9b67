// Compiles and caches the MJCF task models (envs/models/*.xml) in their two inertia flavors.
#pragma once

#include <memory>
#include <string>

struct mjModel_;
typedef struct mjModel_ mjModel;

namespace codelevel {

// Capsule inertia convention used when compiling a model.
enum class InertiaFlavor {
  kExact,   // MuJoCo >= 2.1.1: capsules integrated exactly (v4 physics)
  kLegacy,  // MuJoCo < 2.1.1 (2019, mujoco-py 1.50): each capsule as a cylinder of half-length h +
            // r/2
};

// Returns the compiled model for envs/models/<name>.xml (shared, read-only, cached per flavor);
// throws InputError if the file is missing or does not compile.
std::shared_ptr<const mjModel> load_task_model(const std::string& name, InertiaFlavor flavor);

// MJCF text of the model with explicit legacy <inertial> elements (inertiafromgeom="false").
// Each body's inertial comes from compiling a copy in which every capsule of radius r and
// half-length h is a cylinder of radius r and half-length h + r/2 (envs.md §A.0-L).
std::string legacy_inertia_mjcf(const std::string& exact_mjcf);

}  // namespace codelevel
