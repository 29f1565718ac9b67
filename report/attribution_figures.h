// The figures of the attribution section (report/attribution_section.h), drawn by gnuplot as SVG
// like the report's other figures: per (algorithm, env) a half-normal plot of all N - 1 contrasts
// and a Pareto chart of the main effects and two-factor interactions.
#pragma once

#include <string>
#include <vector>

#include "report/figures.h"

namespace codelevel::report {

// A figure and the gnuplot script (file name in the output directory) that renders it.
struct AttributionFigure {
  Figure figure;       // id, title, caption, SVG path (not rendered yet)
  std::string script;  // .gp file name
};

// The figure id of `kind` ("halfnormal" or "pareto") for one algorithm and env.
std::string attribution_figure_id(const std::string& kind, const std::string& algo,
                                  const std::string& env);

// Writes the data and scripts of the attribution figures of `report` into `dir` (none if the
// study has no design or no task has effects).
std::vector<AttributionFigure> attribution_figures(const StudyReport& report,
                                                   const std::string& dir);

}  // namespace codelevel::report
