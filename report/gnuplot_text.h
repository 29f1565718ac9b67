// Transitional: the figure kinds not yet ported to report/figure_spec.h read the writer's
// helpers through this header.
#pragma once

#include "report/figure_spec.h"
#include "report/gnuplot_writer.h"

namespace codelevel::report {

using plot::algo_color;
using plot::figure_file_stem;
using plot::kFigurePalette;

}  // namespace codelevel::report
