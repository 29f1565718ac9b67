// The figures of the attribution section (report/attribution_section.h), drawn by gnuplot as SVG
// like the report's other figures, at a paper's text width: per (algorithm, env) a half-normal
// plot of all N - 1 contrasts, its largest effects numbered and named on the plot, and a Pareto
// chart of the largest main effects and two-factor interactions, one bar per effect named by its
// switches, the distinguishable ones with their signed value.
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

// The name of effect `e` on the plots: its first main effect or two-factor interaction by switch
// names (harness/switch_catalog.h; a factor that is no switch by its key) joined by " × ", e.g.
// "value clipping × reward scaling", with "(+N aliased)" when its column holds N more; a column
// holding only longer interactions as "3FI+ column" and its letters.
std::string effect_label(const StudyDesign& design, const stats::EffectEstimate& e);

// The figure id of `kind` ("halfnormal" or "pareto") for one algorithm and env.
std::string attribution_figure_id(const std::string& kind, const std::string& algo,
                                  const std::string& env);

// Writes the data and scripts of the attribution figures of `report` into `dir` (none if the
// study has no design or no task has effects).
std::vector<AttributionFigure> attribution_figures(const StudyReport& report,
                                                   const std::string& dir);

}  // namespace codelevel::report
