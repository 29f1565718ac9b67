// The "Configuration and numerics version of every cell" section: per cell its finished, failed
// and pending agents, seeds, configuration hashes, numerics versions, mean wall and CPU time,
// and each distinct configuration in full (collapsed).
#pragma once

#include <cstddef>
#include <vector>

#include "report/document.h"
#include "report/study_report.h"

namespace codelevel::report {

// Above this many distinct configurations the section names them by hash only.
inline constexpr std::size_t kMaxConfigurationsShown = 32;

// Above this many seeds a cell's seeds are given by their count, first and last.
inline constexpr std::size_t kMaxSeedsShown = 4;

// The section.
std::vector<doc::Block> provenance_section(const StudyReport& report);

}  // namespace codelevel::report
