#include "harness/step_budget.h"

#include "common/error.h"

namespace codelevel::harness {

int iterations_for_steps(std::int64_t steps, int steps_per_iteration, const std::string& what) {
  if (steps_per_iteration < 1) {
    throw InputError("'steps_per_iteration' must be >= 1, got " +
                     std::to_string(steps_per_iteration));
  }
  if (steps < steps_per_iteration) {
    throw InputError(what + " " + std::to_string(steps) + " is less than one iteration (" +
                     std::to_string(steps_per_iteration) + " steps)");
  }
  const std::int64_t iterations = steps / steps_per_iteration;
  if (iterations > kMaxIterations) {
    throw InputError(what + " " + std::to_string(steps) + " is " + std::to_string(iterations) +
                     " iterations of " + std::to_string(steps_per_iteration) +
                     " steps, more than the maximum " + std::to_string(kMaxIterations));
  }
  return static_cast<int>(iterations);
}

void reject_iterations_override(const std::vector<std::string>& sets) {
  for (const auto& kv : sets) {
    if (kv.substr(0, kv.find('=')) == "iterations") {
      throw InputError("--set " + kv +
                       ": 'iterations' cannot be set: it is steps / steps_per_iteration (use "
                       "--steps)");
    }
  }
}

TrainConfig budgeted_config(const std::string& algo, const std::string& env,
                            const std::vector<std::string>& sets, std::optional<std::int64_t> steps,
                            const std::string& what) {
  reject_iterations_override(sets);
  TrainConfig config = resolve_config(algo, env, sets);
  if (steps) {
    config.iterations = iterations_for_steps(*steps, config.steps_per_iteration, what);
    config.validate();
  }
  return config;
}

}  // namespace codelevel::harness
