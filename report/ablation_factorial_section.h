// The "Figure 1, factorial view (exploratory, not registered)" section of a report
// (report/ablation_factorial.h): its intro, then per task a line on the pooled sd, a table of
// main and simple effects and the interactions whose interval excludes 0.
#pragma once

#include <string>
#include <vector>

#include "report/ablation_factorial.h"
#include "report/document.h"

namespace codelevel::report {

// One task's table rows: per toggle its name, main effect and, per toggle, its two simple effects
// within that toggle ("-" on the diagonal).
std::vector<std::vector<std::string>> ablation_factorial_rows(const AblationFactorial& f);

// One task's interactions whose interval excludes 0, one line each, in (a, b) order.
std::vector<std::string> ablation_factorial_interaction_lines(const AblationFactorial& f);

// The section, or nothing if no task has a factorial view.
std::vector<doc::Block> ablation_factorial_section(const std::vector<AblationFactorial>& tasks);

}  // namespace codelevel::report
