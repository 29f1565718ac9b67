#include "results/conversion_size.h"

#include "common/error.h"

namespace codelevel::results {

void check_conversion_size(std::int64_t budget, std::int64_t steps_per_iteration,
                           std::size_t agents) {
  if (steps_per_iteration < 1) {
    throw InputError("--steps-per-iteration must be >= 1, got " +
                     std::to_string(steps_per_iteration));
  }
  if (budget < 1) throw InputError("--steps must be >= 1, got " + std::to_string(budget));
  const std::int64_t iterations = budget / steps_per_iteration + (budget % steps_per_iteration > 0);
  const std::int64_t runs = static_cast<std::int64_t>(agents > 0 ? agents : 1);
  if (iterations > kMaxConvertedIterationRows / runs) {
    throw InputError("--steps " + std::to_string(budget) + " / --steps-per-iteration " +
                     std::to_string(steps_per_iteration) + " is " + std::to_string(iterations) +
                     " iterations per agent" +
                     (runs > 1 ? " for up to " + std::to_string(runs) + " agents" : "") +
                     ", more than the " + std::to_string(kMaxConvertedIterationRows) +
                     " iteration rows a conversion may write; give a larger "
                     "--steps-per-iteration (ours: 2048)");
  }
}

}  // namespace codelevel::results
