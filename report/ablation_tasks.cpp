#include "report/ablation_tasks.h"

#include <algorithm>

namespace codelevel::report {

std::vector<AblationToggle> ablation_toggles(const Study& study, const FigureDeclaration& figure) {
  std::vector<AblationToggle> toggles;
  for (const std::string& key : figure.toggles) {
    const auto axis = std::find_if(study.grid.begin(), study.grid.end(),
                                   [&](const StudyGridAxis& g) { return g.key == key; });
    if (axis != study.grid.end() && axis->values.size() == 2) {
      toggles.push_back({key, axis->values[0], axis->values[1]});
    }
  }
  return toggles;
}

std::vector<AblationTask> ablation_tasks(const std::vector<CellSummary>& summaries,
                                         const Study& study, const FigureDeclaration& figure) {
  std::size_t expected = 1;
  std::vector<std::string> lrs;
  for (const StudyGridAxis& g : study.grid) {
    expected *= g.values.size();
    if (g.key == figure.lr_axis) lrs = g.values;
  }
  std::vector<AblationTask> tasks;
  for (const std::string& algo : study.algos) {
    for (const std::string& env : study.envs) {
      AblationTask t{study.algos.size() > 1 ? algo + "/" + env : env, {}, expected};
      for (const CellSummary& s : summaries) {
        const Cell& k = s.cell->key;
        if (k.algo != algo || k.env != env || k.grid.size() != study.grid.size()) continue;
        AblationCell c;
        for (const auto& [key, value] : k.grid) {
          if (key == figure.lr_axis) {
            c.lr_index =
                static_cast<std::size_t>(std::find(lrs.begin(), lrs.end(), value) - lrs.begin());
          } else {
            c.toggles[key] = value;
          }
        }
        if (!s.excluded) c.scores = s.scores;
        t.cells.push_back(std::move(c));
      }
      tasks.push_back(std::move(t));
    }
  }
  return tasks;
}

}  // namespace codelevel::report
