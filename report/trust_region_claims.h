// The paper's trust-region claims (section 5 and Figure 2, Humanoid-v2; appendix plots for the
// other tasks) checked on the stored diagnostics (every diagnostics_every iterations, on the
// train batch and on a heldout batch from the same policy). Computed for a study that declares a
// trust_region figure, on every task whose cells have diagnostics.
//
// Per agent and batch (one place for the definitions):
//   ratio share  the share of its measurements whose max ratio pi_new / pi_sample exceeds 1 + eps,
//                eps = clip_eps of the task's PPO cells (PPO's own ratio "trust region");
//   KL share     the share whose mean KL(old || new) is <= delta: a TRPO-step cell's own max_kl,
//                for a PPO-step cell the max_kl of the task's TRPO cell;
//   KL by third  its mean KL over the measurements in the first, middle and last third of its
//                iterations (iteration t of T falls in third floor(3 t / T)).
// Per cell: the mean over agents of each. The two shares get Wilson's score interval with the
// agents as trials (stats/share_mean_ci.h; a bootstrap gave [1, 1] when every agent sat at 1
// and covered a share of 0.999 in 0.618 of data sets). The KL thirds and their differences get a
// percentile/BCa bootstrap CI over agents (the report's method, seed cell_seed(report seed,
// "trust-region/<cell>/<batch>/<statistic>")).
//
// The claims, on the train batch (the paper's Figure 2):
//   - no ratio trust region: PPO, PPO-M and TRPO exceed 1 + eps in most measurements (each
//     cell's ratio share CI above 1/2; below 1/2 reverses it);
//   - TRPO keeps its KL trust region: every TRPO measurement has mean KL <= delta;
//   - PPO and PPO-M keep the mean KL within TRPO's delta in most measurements (KL share CI above
//     1/2);
//   - PPO-M's mean KL trends up: last third minus first third, CI above 0;
//   - PPO's mean KL peaks mid-training: middle minus first and middle minus last third, both
//     CIs above 0 (either below 0 reverses it).
// and, where the heldout batch has measurements too, that it gives every one of these the same
// verdict (the paper: "little qualitative difference"; a verdict that flips between holds and
// reversed reverses it, any other change leaves it not resolved).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "report/stored_results.h"
#include "report/verdict.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

// One agent's trust-region statistics on one batch.
struct TrustRegionAgent {
  int points = 0;                   // diagnostic measurements
  double ratio_share = 0.0;         // share of measurements with max ratio > ratio_bound, in [0, 1]
  double kl_share = 0.0;            // share with mean KL <= kl_bound, in [0, 1] (NaN: no bound)
  int above_ratio = 0;              // measurements with max ratio > ratio_bound
  int within_kl = 0;                // measurements with mean KL <= kl_bound
  double max_mean_kl = 0.0;         // the largest mean KL of any measurement
  double kl_thirds[3] = {0, 0, 0};  // mean KL in the first, middle, last third (NaN: none there)
};

// The statistics of one agent's measurements `points` of a run with `iterations` iterations.
TrustRegionAgent trust_region_agent(std::span<const DiagnosticPoint> points, int iterations,
                                    double ratio_bound, double kl_bound);

// A mean over agents with its CI (absent below kMinAgentsForCi agents).
struct AgentMean {
  double value = 0.0;               // mean over agents (NaN: no agent)
  std::optional<stats::MeanCi> ci;  // CI over agents: Wilson for shares, else bootstrap
  int agents = 0;                   // agents behind the mean
};

// One cell on one batch.
struct TrustRegionCell {
  std::size_t summary = 0;   // index into StudyReport::summaries
  std::string batch;         // "train" or "heldout"
  int agents = 0;            // agents with measurements on this batch
  int points = 0;            // measurements of all of them
  int above_ratio = 0;       // of which max ratio > ratio_bound
  int within_kl = 0;         // of which mean KL <= kl_bound
  double max_mean_kl = 0.0;  // the largest mean KL of any measurement
  double ratio_bound = 0.0;  // 1 + eps
  double kl_bound = 0.0;     // delta: the cell's own (TRPO step) or the task's TRPO cell's
                             // (NaN: neither)
  AgentMean ratio_share, kl_share;
  AgentMean kl_third[3];            // mean KL, first / middle / last third
  AgentMean kl_last_minus_first;    // per agent: last third - first third
  AgentMean kl_middle_minus_first;  // per agent: middle third - first third
  AgentMean kl_middle_minus_last;   // per agent: middle third - last third
};

// Which of the paper's claims (the header's list).
enum class TrustRegionClaimKind {
  no_ratio_region,    // PPO, PPO-M and TRPO exceed 1 + eps in most measurements
  trpo_kl_region,     // TRPO's mean KL stays within its delta in every measurement
  kl_within_trpo,     // PPO and PPO-M keep the mean KL within TRPO's delta in most measurements
  ppo_m_kl_trend,     // PPO-M's mean KL: last third above the first
  ppo_kl_peak,        // PPO's mean KL: middle third above the first and the last
  heldout_agreement,  // the heldout batch gives every claim the same verdict
};

// What a claim says, as its verdicts are matched across batches: its kind, the algorithms it
// names (share claims: those with measurements, in the header's order) and its bound.
struct TrustRegionClaimId {
  TrustRegionClaimKind kind = TrustRegionClaimKind::no_ratio_region;
  std::vector<std::string> algos;  // algorithm ids named
  double bound = 0.0;              // no_ratio_region: 1 + eps; trpo_kl_region: TRPO's own delta;
                                   // kl_within_trpo: the task's TRPO delta; 0 otherwise
  bool operator==(const TrustRegionClaimId&) const = default;
};

// One cell's share in a "most measurements" claim.
struct TrustRegionShare {
  std::string algo;  // algorithm id
  AgentMean share;   // mean over agents of the share of its measurements, in [0, 1]
  int agents = 0;    // agents with measurements
  int count = 0;     // measurements above the ratio bound (or within the KL bound)
  int points = 0;    // measurements
};

// A claim whose heldout verdict differs from its train verdict.
struct TrustRegionFlip {
  TrustRegionClaimId claim;  // the claim
  Resolution train = Resolution::not_resolved;
  Resolution heldout = Resolution::not_resolved;
};

// One claim on one task, with the numbers behind its verdict.
struct TrustRegionClaim {
  std::string env;  // task
  TrustRegionClaimId id;
  Resolution status = Resolution::not_resolved;
  std::vector<TrustRegionShare> shares;  // no_ratio_region, kl_within_trpo: per named cell
  int within = 0;                        // trpo_kl_region: measurements with mean KL <= bound
  int points = 0;                        // trpo_kl_region: measurements
  int agents = 0;                        // trpo_kl_region: agents with measurements
  double max_mean_kl = 0.0;              // trpo_kl_region: the largest mean KL [nats]
  AgentMean kl_third[3];                 // trends: mean KL, first / middle / last third [nats]
  // ppo_m_kl_trend: last minus first third; ppo_kl_peak: middle minus first third [nats].
  AgentMean contrast;
  AgentMean second_contrast;           // ppo_kl_peak: middle minus last third [nats]
  int compared = 0;                    // heldout_agreement: claims on both batches
  std::vector<TrustRegionFlip> flips;  // heldout_agreement: those whose verdict differs
};

// The section: every cell with measurements, and the claims.
struct TrustRegionSummary {
  std::vector<TrustRegionCell> cells;  // by env, then cell, train before heldout
  std::vector<TrustRegionClaim> claims;
};

// The claim "the heldout batch gives the same verdicts" on `env`: each claim of `train` against
// the heldout claim of the same id (header comment; not resolved if none is compared).
TrustRegionClaim heldout_agreement(const std::string& env,
                                   const std::vector<TrustRegionClaim>& train,
                                   const std::vector<TrustRegionClaim>& heldout);

// The trust-region section of `summaries` (cells of one study); empty if no cell has
// measurements or no task has a PPO cell (no ratio bound).
TrustRegionSummary trust_region_summary(const std::vector<CellSummary>& summaries,
                                        const std::vector<std::string>& envs,
                                        const stats::BootstrapParams& params);

}  // namespace codelevel::report
