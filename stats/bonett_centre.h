// The centre Bonett's sd intervals take fourth moments about (stats/sd_ci.h, stats/sd_ratio_ci.h):
// the trimmed mean with trim proportion 1 / (2 sqrt(n - 4)), floor(n * trim) values cut from each
// end of the sorted sample (R's mean(y, trim)); the median when that proportion is 0.5 or more or
// undefined (n <= 5).
#pragma once

#include <vector>

namespace codelevel::stats {

// Bonett's trimmed centre of `values` (taken by value: sorted in place), in their units.
double bonett_centre(std::vector<double> values);

}  // namespace codelevel::stats
