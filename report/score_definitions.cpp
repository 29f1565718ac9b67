#include "report/score_definitions.h"

namespace codelevel::report {

const std::vector<stats::Score>& score_definition_order() {
  static const std::vector<stats::Score> order = {stats::Score::final5, stats::Score::max,
                                                  stats::Score::last100};
  return order;
}

std::vector<ScoreDefinition> score_definitions(
    const StudyResults& results, const std::vector<std::optional<stats::PaperCell>>& paper_cells,
    const stats::BootstrapParams& params) {
  std::vector<ScoreDefinition> out;
  for (stats::Score score : score_definition_order()) {
    ScoreDefinition d;
    d.score = score;
    d.summaries = summarize_cells(results, score, params);
    for (std::size_t i = 0; i < d.summaries.size(); ++i) {
      std::optional<PaperComparison> cmp;
      if (i < paper_cells.size() && paper_cells[i]) {
        cmp = compare_cell_with_paper(d.summaries[i], *paper_cells[i]);
      }
      if (cmp) {
        ++d.compared;
        if (cmp->verdict == Verdict::overlap) ++d.consistent;
      }
      d.comparisons.push_back(std::move(cmp));
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace codelevel::report
