// The number of training iterations of an env-step budget: steps / steps_per_iteration (integer
// division), which must be at least one iteration and fit TrainConfig::iterations (an int).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algos/train_config.h"

namespace codelevel::harness {

// The largest number of iterations a run may have (TrainConfig::iterations is an int).
inline constexpr std::int64_t kMaxIterations = 2147483647;

// steps / steps_per_iteration; throws InputError naming `what` (e.g. "--steps") if the budget is
// below one iteration or above kMaxIterations iterations.
int iterations_for_steps(std::int64_t steps, int steps_per_iteration, const std::string& what);

// Throws InputError if `sets` ("key=value" overrides) sets 'iterations', which the step budget
// decides (it would be overwritten, or silently disagree with the stored budget).
void reject_iterations_override(const std::vector<std::string>& sets);

// The one budget conversion of `train` and `sweep`: the configuration of (algo, env, sets) with
// iterations = steps / steps_per_iteration (the preset's iterations without `steps`), validated;
// 'iterations' in `sets` is refused. InputErrors about the budget name `what`.
TrainConfig budgeted_config(const std::string& algo, const std::string& env,
                            const std::vector<std::string>& sets, std::optional<std::int64_t> steps,
                            const std::string& what);

}  // namespace codelevel::harness
