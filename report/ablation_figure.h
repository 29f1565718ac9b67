// Paper Figure 1 (the ablation histograms) for one algorithm on one env, as a gnuplot script: as
// the paper lays it out, one row of panels, one per declared toggle, each a histogram of the
// best-learning-rate agents' scores with the optimization on and off in two colours (on blue, off
// orange). Panels are titled by the switch's name (harness/switch_catalog.h), each key gives n
// per colour, and the x axis is the score in episode return (ticks like 0, 2k, 4k).
#pragma once

#include <string>

#include "report/ablation_panels.h"
#include "report/figures.h"

namespace codelevel::report {

// A figure and the gnuplot script (file name in the output directory) that renders it.
struct AblationFigure {
  Figure figure;       // id, title, caption, SVG path (not rendered yet)
  std::string script;  // .gp file name
};

// The printed title of toggle `key`: its catalog name with a capital ("Value clipping"), or the
// key itself if it is no switch.
std::string toggle_title(const std::string& key);

// How the key names level `value` of toggle `key`: "on" or "off" for the catalog's levels (values
// that are numbers compare as numbers), else the value itself.
std::string toggle_level(const std::string& key, const std::string& value);

// Writes the data file (20 bins of score per toggle and level) and gnuplot script of `a` into
// `dir`; `score_name` names the score ("max").
AblationFigure write_ablation_figure(const AblationPanels& a, const std::string& score_name,
                                     const std::string& dir);

}  // namespace codelevel::report
