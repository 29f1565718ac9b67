#include "report/foreign_standing.h"

#include <cmath>

#include "report/cell_summary.h"
#include "results/cell.h"
#include "results/run_identity.h"

namespace codelevel::report {

std::vector<ForeignStanding> foreign_standings(const StudyResults& results,
                                               const StudyResults& reference, stats::Score score) {
  std::vector<ForeignStanding> out;
  for (const CellResults& cell : results.cells) {
    if (cell.finished.empty() || cell.finished.size() >= 2) continue;
    const CellResults* ref = reference.find(cell.key.algo, cell.key.env);
    if (ref == nullptr || !cell.key.grid.empty()) continue;
    std::vector<double> ours;
    for (const AgentRun& r : ref->finished) {
      const double v = agent_score(r, score);
      if (std::isfinite(v)) ours.push_back(v);
    }
    if (ours.empty()) continue;
    for (const AgentRun& run : cell.finished) {
      if (!results::is_foreign_version(run.numerics_version)) continue;
      ForeignStanding s;
      s.cell = results::cell_string(cell.key);
      s.run_id = run.run_id;
      s.score = agent_score(run, score);
      if (!std::isfinite(s.score)) continue;
      s.reference_agents = static_cast<int>(ours.size());
      for (const double v : ours) {
        s.below += v < s.score;
        s.equal += v == s.score;
      }
      s.percentile = 100.0 * (s.below + 0.5 * s.equal) / s.reference_agents;
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace codelevel::report
