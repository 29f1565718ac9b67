// The "Figures" section: whether gnuplot drew them, how to redraw one by hand from the .dat and
// .gp kept beside it, then each figure with its title and caption
// (report/figures.h).
#pragma once

#include <vector>

#include "report/document.h"
#include "report/figures.h"

namespace codelevel::report {

// The section, or nothing if no figures were written.
std::vector<doc::Block> figures_section(const FigureSet* figures);

}  // namespace codelevel::report
