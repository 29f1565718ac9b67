#include "report/cell_summary.h"

#include <cmath>

#include "common/rng.h"

namespace codelevel::report {

double agent_score(const AgentRun& run, stats::Score score) {
  const std::vector<double> last = results::last_episode_returns(run);
  return stats::compute_score(score, stats::AgentCurve{run.mean_returns, last});
}

std::uint64_t cell_seed(std::uint64_t report_seed, const std::string& name) {
  return derive_seed(report_seed, name);
}

std::vector<CellSummary> summarize_cells(const StudyResults& results, stats::Score score,
                                         const stats::BootstrapParams& params) {
  std::vector<CellSummary> out;
  for (const CellResults& cell : results.cells) {
    CellSummary s;
    s.cell = &cell;
    s.seed = cell_seed(params.seed, cell_string(cell.key));
    s.excluded = cell_exclusion(cell.finished);
    for (const AgentRun& run : cell.finished) {
      const double v = agent_score(run, score);
      if (std::isnan(v)) {
        ++s.no_score;
      } else {
        s.scores.push_back(v);
        s.score_runs.push_back(&run);
      }
    }
    if (s.excluded) {
      s.scores.clear();
      s.score_runs.clear();
      s.no_score = 0;
    } else if (!s.scores.empty()) {
      s.mean = stats::mean_of(s.scores);
      if (s.scores.size() >= kMinAgentsForCi) {
        stats::BootstrapParams p = params;
        p.seed = s.seed;
        s.ci = stats::bootstrap_mean_ci(s.scores, p);
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace codelevel::report
