#include "report/ablation_panels.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "report/stored_results.h"

namespace codelevel::report {

AblationPanels build_ablation_panels(const std::vector<CellSummary>& summaries, const Study& study,
                                     const FigureDeclaration& figure, const std::string& algo,
                                     const std::string& env) {
  AblationPanels a{0, algo, env, figure.lr_axis, {}, {}, 0, INFINITY, -INFINITY};
  std::map<std::string, const CellSummary*> best;  // combination -> best cell
  for (const CellSummary& s : summaries) {
    const Cell& k = s.cell->key;
    if (k.algo != algo || k.env != env || k.grid.size() != study.grid.size() || !s.ci) continue;
    std::string group;
    for (const auto& [key, value] : k.grid) {
      if (key != figure.lr_axis) group += key + "=" + value + "/";
    }
    auto it = best.find(group);
    if (it == best.end() || s.ci->mean > it->second->ci->mean) best[group] = &s;
  }
  for (const auto& [group, s] : best) {
    a.best.push_back(s);
    for (double v : s->scores) {
      a.lo = std::min(a.lo, v);
      a.hi = std::max(a.hi, v);
    }
    a.agents += s->scores.size();
  }
  for (const std::string& toggle : figure.toggles) {
    const auto axis = std::find_if(study.grid.begin(), study.grid.end(),
                                   [&](const StudyGridAxis& g) { return g.key == toggle; });
    if (axis == study.grid.end()) continue;
    AblationPanel p{toggle, axis->values, std::vector<std::vector<double>>(axis->values.size())};
    for (const CellSummary* s : a.best) {
      for (const auto& [key, value] : s->cell->key.grid) {
        if (key != toggle) continue;
        for (std::size_t v = 0; v < p.values.size(); ++v) {
          if ((value == p.values[v])) {
            p.scores[v].insert(p.scores[v].end(), s->scores.begin(), s->scores.end());
          }
        }
      }
    }
    a.panels.push_back(std::move(p));
  }
  return a;
}

}  // namespace codelevel::report
