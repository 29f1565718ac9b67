// A task's simulator without the task around it: per env step, the control written as given and
// frame_skip physics steps; no reward, termination, observation or reset noise. Benchmarks time
// it beside Task::step as the physics floor of an env step (bench/physics_limit, env_step_bench).
#pragma once

#include <span>

namespace codelevel {

// A private simulation state of one task's compiled model.
class BarePhysics {
 public:
  virtual ~BarePhysics() = default;

  // Writes `control` (act_dim values, unclipped) and advances one env step (frame_skip steps).
  virtual void step(std::span<const double> control) = 0;

  // Returns to the model's initial state (no noise) with derived quantities computed.
  virtual void reset() = 0;

  // Physics steps per env step.
  virtual int frame_skip() const = 0;

  // One coordinate of the state (qpos[0]), so a timed loop's result is observable.
  virtual double probe() const = 0;
};

}  // namespace codelevel
