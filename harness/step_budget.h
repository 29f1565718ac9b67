// The number of training iterations of an env-step budget: steps / steps_per_iteration (integer
// division), which must be at least one iteration and fit TrainConfig::iterations (an int).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace codelevel::harness {

// The largest number of iterations a run may have (TrainConfig::iterations is an int).
inline constexpr std::int64_t kMaxIterations = 2147483647;

// steps / steps_per_iteration; throws InputError naming `what` (e.g. "--steps") if the budget is
// below one iteration or above kMaxIterations iterations.
int iterations_for_steps(std::int64_t steps, int steps_per_iteration, const std::string& what);

// Throws InputError if `sets` ("key=value" overrides) sets 'iterations', which the step budget
// decides (it would be overwritten, or silently disagree with the stored budget).
void reject_iterations_override(const std::vector<std::string>& sets);

}  // namespace codelevel::harness
