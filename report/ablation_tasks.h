// The cells of a study's declared ablation figure (paper Figure 1) as the registered claims read
// them (report/ablation_claims.h): per algorithm and task, every cell's toggle values, lr index and
// agent scores.
#pragma once

#include <vector>

#include "report/ablation_claims.h"
#include "report/cell_summary.h"
#include "report/report_declaration.h"

namespace codelevel::report {

// The figure's toggles with their two grid values (on first), in declared order.
std::vector<AblationToggle> ablation_toggles(const Study& study, const FigureDeclaration& figure);

// One task per algorithm and env of `study` (named by the env, or "<algo>/<env>" when the study
// has several algorithms), with every summarised cell of it and the number its grid defines.
std::vector<AblationTask> ablation_tasks(const std::vector<CellSummary>& summaries,
                                         const Study& study, const FigureDeclaration& figure);

}  // namespace codelevel::report
