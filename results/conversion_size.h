// How large a conversion of another implementation's logs may be (`codelevel convert`): its
// iteration rows are built in memory and written whole, and `import` must be able to read them
// back within its memory bounds (results/csv_text.h), so an absurd --steps /
// --steps-per-iteration (100000000 iterations of 1 step: gigabytes) is refused before anything is
// read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace codelevel::results {

// The most iteration rows one conversion writes, all its agents together: twice the shipped
// reproduction campaign's (reference/results/tables, 494k rows), some 50 MB of text.
constexpr std::int64_t kMaxConvertedIterationRows = 1000000;

// Throws InputError naming --steps and --steps-per-iteration unless `agents` runs of
// ceil(budget / steps_per_iteration) iterations each stay within kMaxConvertedIterationRows (and
// steps_per_iteration >= 1, budget >= 1).
void check_conversion_size(std::int64_t budget, std::int64_t steps_per_iteration,
                           std::size_t agents);

}  // namespace codelevel::results
