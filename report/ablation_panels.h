// Paper Figure 1 as data: for one algorithm on one env, the best value of the learning-rate axis
// for each combination of the other grid axes, and the scores of those best cells' agents split
// by each declared toggle (one panel per toggle, on and off).
#pragma once

#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "report/report_declaration.h"

namespace codelevel::report {

// One panel: a toggle's two values and the best cells' agents' scores under each.
struct AblationPanel {
  std::string toggle;                       // the grid key
  std::vector<std::string> values;          // its two values, in grid order
  std::vector<std::vector<double>> scores;  // per value: every agent score of the best cells
};

// Figure 1 of one algorithm on one env.
struct AblationPanels {
  std::size_t figure = 0;                // index of its declaration in ReportDeclaration::figures
  std::string algo;                      // algorithm id
  std::string env;                       // env id
  std::string lr_axis;                   // the grid key maximised over
  std::vector<const CellSummary*> best;  // per combination of the other axes, its best cell
  std::vector<AblationPanel> panels;     // one per declared toggle, in declared order
  std::size_t agents = 0;                // agents of the best cells
  double lo = 0.0;                       // lowest score of those agents
  double hi = 0.0;                       // highest score of those agents
};

// The panels of `figure` (kind ablation) for `algo` on `env`: among the cells with a CI, the one
// with the highest mean per combination of the grid axes other than figure.lr_axis; empty
// `best` if no cell has a CI.
AblationPanels build_ablation_panels(const std::vector<CellSummary>& summaries,
                                     const Study& study, const FigureDeclaration& figure,
                                     const std::string& algo, const std::string& env);

}  // namespace codelevel::report
