#include "report/learning_curves.h"

#include <algorithm>

#include "report/study_report.h"

namespace codelevel::report {

std::vector<EnvCurves> build_learning_curves(const std::vector<CellSummary>& summaries,
                                             const std::vector<TableRow>& rows,
                                             const std::vector<std::string>& envs,
                                             const stats::BootstrapParams& params, int max_points) {
  std::vector<EnvCurves> out;
  for (std::size_t env_col = 0; env_col < envs.size(); ++env_col) {
    EnvCurves e{envs[env_col], {}};
    for (const TableRow& row : rows) {
      const int idx = row.columns[env_col];
      if (idx < 0) continue;
      const CellSummary& s = summaries[idx];
      const CellResults& cell = *s.cell;
      if (cell.finished.empty() || s.excluded) continue;
      std::size_t n_iter = SIZE_MAX;
      for (const AgentRun& a : cell.finished) n_iter = std::min(n_iter, a.mean_returns.size());
      if (n_iter == 0 || n_iter == SIZE_MAX) continue;
      const std::size_t step = std::max<std::size_t>(1, n_iter / std::max(1, max_points));
      LearningCurve c{&s, row.label, row.algo, {}};
      for (std::size_t i = 0; i < n_iter; i += step) {
        if (i + step >= n_iter) i = n_iter - 1;
        std::vector<double> v;
        for (const AgentRun& a : cell.finished) {
          if (a.mean_returns[i] != stats::kNoEpisodeSentinel) v.push_back(a.mean_returns[i]);
        }
        if (v.empty()) continue;
        stats::BootstrapParams p = params;
        p.seed = s.seed;
        const stats::MeanCi ci = stats::bootstrap_mean_ci(v, p);
        const long long x = cell.finished[0].env_steps.size() > i ? cell.finished[0].env_steps[i]
                                                                  : static_cast<long long>(i);
        c.points.push_back(CurvePoint{x, ci.mean, ci.lo, ci.hi});
      }
      if (!c.points.empty()) e.curves.push_back(std::move(c));
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace codelevel::report
