// Shared MuJoCo machinery of the locomotion tasks: the exact Gym reset and step sequence of
// envs.md §B.6 on the MuJoCo C API. Subclasses supply observation, reward and termination.
#pragma once

#include <memory>
#include <vector>

#include "envs/model_library.h"
#include "envs/task.h"

struct mjData_;
typedef struct mjData_ mjData;

namespace codelevel {

// Physics flavor switches of one task id.
struct MujocoTaskOptions {
  std::string model_name;  // envs/models/<model_name>.xml
  InertiaFlavor inertia = InertiaFlavor::kExact;
  int frame_skip = 4;            // mj_step calls per env step
  bool post_constraint = false;  // call mj_rnePostConstraint after the frame_skip loop
};

// A Task backed by one mjModel/mjData pair.
class MujocoTask : public Task {
 public:
  MujocoTask(TaskInfo info, const MujocoTaskOptions& options);
  ~MujocoTask() override;
  MujocoTask(const MujocoTask&) = delete;
  MujocoTask& operator=(const MujocoTask&) = delete;

  const TaskInfo& info() const override { return info_; }
  void seed(std::uint64_t seed) override { rng_.reseed(seed); }
  void set_reset_noise(double scale) override { noise_scale_ = scale; }
  void reset() override;
  StepResult step(std::span<const double> action) override;
  std::span<const double> observation() const override { return obs_; }
  int episode_steps() const override { return steps_; }
  Rng& rng() override { return rng_; }
  std::unique_ptr<BarePhysics> bare_physics() const override;

  // The compiled model (for tests and benchmarks).
  const mjModel* model() const { return model_.get(); }
  // The simulation state (for tests and benchmarks).
  const mjData* data() const { return data_; }

 protected:
  // Records what the reward needs from the state before the frame_skip loop.
  virtual void before_step() = 0;
  // Fills reward terms and `terminated` from the post-step state and the raw action.
  virtual void score_step(std::span<const double> action, StepResult& out) = 0;
  // Writes the observation of the current state into obs_.
  virtual void observe() = 0;

  TaskInfo info_;
  std::shared_ptr<const mjModel> model_;
  mjData* data_ = nullptr;
  std::vector<double> obs_;

 private:
  MujocoTaskOptions options_;
  Rng rng_;
  double noise_scale_;
  int steps_ = 0;
};

}  // namespace codelevel
