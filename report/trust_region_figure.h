// Paper Figure 2 and its appendix figures (trust-region diagnostics) for one env and batch, as
// data and as a gnuplot script: per algorithm, the median and interquartile band over its agents
// of the mean episode return per iteration and of the max ratio, mean KL and max KL per
// diagnostics iteration; three agents' own lines over them (those at the 25th, 50th and 75th
// percentile of score); max KL against mean KL for every agent; the PPO clip 1 + eps and the
// TRPO bound drawn and labelled. Axis ranges come from the data, so nothing is clipped.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/cell_summary.h"
#include "report/figures.h"

namespace codelevel::report {

// One iteration's spread over agents.
struct BandPoint {
  int iteration = 0;       // 0-based training iteration
  double median = 0.0;     // median over agents [the quantity's unit]
  double q1 = 0.0;         // 25th percentile (type 7) [the quantity's unit]
  double q3 = 0.0;         // 75th percentile (type 7) [the quantity's unit]
  std::size_t agents = 0;  // agents with a value at this iteration
};

// One algorithm's panels on one env and batch.
struct TrustRegionSeries {
  std::string algo;                     // algorithm id
  std::vector<const AgentRun*> agents;  // agents with a score and diagnostics on the batch
  std::vector<double> scores;           // their scores [mean episode return], same order
  std::vector<std::size_t> shown;       // indices into `agents` drawn as their own lines
  std::vector<BandPoint> reward;        // per iteration: mean episode return [return]
  std::vector<BandPoint> max_ratio;     // per diagnostics iteration: max pi_new/pi_old [1]
  std::vector<BandPoint> mean_kl;       // per diagnostics iteration: mean KL(old||new) [nats]
  std::vector<BandPoint> max_kl;        // per diagnostics iteration: max KL(old||new) [nats]
};

// Figure 2 of one env and batch.
struct TrustRegionPanels {
  std::string env;                        // env id
  std::string batch;                      // "train" or "heldout"
  std::vector<TrustRegionSeries> series;  // per cell without grid axes, in cell order
  std::optional<double> clip_eps;     // PPO's clip eps (a ppo-step cell's, below kNoClipEps) [1]
  std::optional<double> trpo_max_kl;  // the TRPO bound delta (a trpo-step cell's) [nats]
};

// A figure and the gnuplot script (file name in the output directory) that renders it.
struct TrustRegionFigure {
  Figure figure;       // id, title, caption, SVG path (not rendered yet)
  std::string script;  // .gp file name
};

// Per iteration present in any agent's series, the median and quartiles of the values the agents
// hold there; `per_agent` is each agent's (iteration, value) pairs. Iterations ascending.
std::vector<BandPoint> iteration_bands(
    const std::vector<std::vector<std::pair<int, double>>>& per_agent);

// The positions in `scores` of the agents at the 25th, 50th and 75th percentile of score: the
// agents sorted by score (ties by position), ranks round(p (n - 1)), repeated ranks once.
std::vector<std::size_t> quartile_agents(const std::vector<double>& scores);

// The panels of `env` on `batch` from the cells without grid axes that are not excluded; a cell
// whose agents have no diagnostics on the batch is left out (no series at all: empty `series`).
TrustRegionPanels build_trust_region_panels(const std::vector<CellSummary>& summaries,
                                            const std::string& env, const std::string& batch);

// Writes the data file and gnuplot script of `panels` into `dir`; `score_name` names the score
// the shown agents are chosen by ("final5").
TrustRegionFigure write_trust_region_figure(const TrustRegionPanels& panels,
                                            const std::string& score_name, const std::string& dir);

}  // namespace codelevel::report
