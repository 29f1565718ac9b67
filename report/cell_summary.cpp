#include "report/cell_summary.h"

#include <cmath>

namespace codelevel::report {

double agent_score(const AgentRun& run, stats::Score score) {
  return stats::compute_score(score, stats::AgentCurve{run.mean_returns, run.last_episode_returns});
}

std::vector<CellSummary> summarize_cells(const StudyResults& results, stats::Score score,
                                         const stats::BootstrapParams& params) {
  std::vector<CellSummary> out;
  for (const CellResults& cell : results.cells) {
    CellSummary s;
    s.cell = &cell;
    for (const AgentRun& run : cell.finished) {
      const double v = agent_score(run, score);
      if (std::isnan(v)) {
        ++s.no_score;
      } else {
        s.scores.push_back(v);
      }
    }
    if (!s.scores.empty()) s.ci = stats::bootstrap_mean_ci(s.scores, params);
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace codelevel::report
