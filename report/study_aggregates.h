// rliable aggregates of a study across its tasks (stats/rliable_aggregates.h, rliable's
// definitions with every task weighted equally whatever its number of agents): per algorithm,
// the IQM, the mean, the median of the task means and the optimality gap (gamma = 1) of the
// normalised scores with stratified bootstrap CIs (agents resampled within each task), the
// performance profile (the equal-task-weight fraction of agents whose normalised score exceeds
// each threshold) with a stratified bootstrap band, and the probability of improvement for the
// paper's pairs (TRPO+ vs TRPO, PPO vs PPO-M, PPO-NoClip vs PPO-M) where both cells exist.
// Only cells without grid axes enter; an algorithm enters only if every task has >= 2 agents
// and no excluded cell. Normalised score = (score - random(task)) / (one(task) - random(task)):
// `random` is the measured mean episode return of a uniform-random policy on the task, read from
// reference/random-policy-scores.toml (written by bench/random_policy); `one` is the paper's PPO
// mean on the task when the study has a paper table with it, otherwise the best algorithm mean
// of the study on that task. The CIs of the IQM, mean, median, optimality gap and probability of
// improvement use AggregateOptions::resamples (rliable's 50,000 by default), the profile bands
// AggregateOptions::profile_resamples (rliable's 2,000), not the cell CIs' resample count; their
// confidence, method and report seed are the report's. Cost on table2's agents (4 algorithms x
// 197 agents, 2 pairs): about 3 s of CPU at 50,000 resamples (0.25 s at 1,000), mostly the IQM's
// sorts and the pair counts of P(X > Y); we keep rliable's default.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "report/stored_results.h"
#include "stats/bootstrap.h"
#include "stats/paper_reference.h"
#include "stats/rliable_aggregates.h"

namespace codelevel::report {

// The random-policy scores' file, relative to the data root (common/data_path.h).
inline constexpr const char* kRandomPolicyScoresFile = "reference/random-policy-scores.toml";

// Settings of the aggregates that are not the cell CIs'.
struct AggregateOptions {
  int resamples = stats::kRliableResamples;  // replicates of the IQM/mean/median/gap/P(X>Y) CIs
  int profile_resamples = stats::kRliableProfileResamples;  // replicates of each profile band
  double gamma = 1.0;  // optimality-gap threshold, normalised-score units
  // The random-policy scores' TOML file; "" = data_path(kRandomPolicyScoresFile).
  std::string random_scores_file;
};

// Why aggregates are absent.
enum class AggregateReason {
  none,                   // present
  no_cell,                // the algorithm has no cell without grid axes on the task
  excluded,               // its cell is excluded (a diverged run)
  no_score,               // its cell has no agent with a score
  few_agents,             // its cell has fewer than 2 agents with a score
  no_random_score,        // the random-policy scores' file has no score for the task
  no_score_above_random,  // no score above the random policy's on the task to normalise by
};

// Why aggregates are absent, with the cell or task it comes from. report/vocabulary.h words it
// (aggregate_reason_text).
struct AggregateWhy {
  AggregateReason kind = AggregateReason::none;
  std::string algo;        // cell reasons: the algorithm id
  std::string env;         // the task
  std::size_t agents = 0;  // few_agents: its agents with a score
  std::string file;        // no_random_score: the random-policy scores' file read
  // Whether no reason is recorded (the aggregates are present).
  bool empty() const { return kind == AggregateReason::none; }
};

// Where a task's score that normalises to 1 comes from.
struct OneAnchorSource {
  bool paper = false;  // the paper's PPO mean on the task; else the best algorithm mean here
  std::string algo;    // not paper: the algorithm id of that best mean
};

// Where a task's score that normalises to 0 comes from: a uniform-random policy's measured mean
// episode return, as reference/random-policy-scores.toml stores it.
struct RandomAnchorSource {
  int episodes = 0;   // episodes it averages
  double seed = 0.0;  // root seed of the run that measured it
  std::string file;   // the file, as the report names it (relative to the data root by default)
};

// The aggregates of one algorithm over the study's tasks.
struct AlgoAggregate {
  std::string algo;                             // algorithm id
  std::optional<stats::StatCi> iqm;             // equal-task-weight IQM of normalised scores
  std::optional<stats::StatCi> mean;            // mean of the task means of normalised scores
  std::optional<stats::StatCi> median;          // median of the task means of normalised scores
  std::optional<stats::StatCi> optimality_gap;  // equal-task-weight mean of max(0, gamma - x)
  std::vector<double> profile;     // per threshold: equal-task-weight fraction of agents above it
  std::vector<double> profile_lo;  // per threshold: lower end of the bootstrap band
  std::vector<double> profile_hi;  // per threshold: upper end of the bootstrap band
  int agents = 0;                  // agents over all tasks
  std::vector<int> task_agents;    // per task (StudyAggregates::envs order): agents
  AggregateWhy reason;             // why the aggregates are absent (empty if present)
};

// Probability of improvement of x over y, averaged over tasks.
struct ImprovementPair {
  std::string x;                     // algorithm id of X
  std::string y;                     // algorithm id of Y
  std::optional<stats::StatCi> poi;  // P(X > Y) with its CI (absent: see reason)
  AggregateWhy reason;               // why it is absent (empty if present)
};

// Every aggregate of a study.
struct StudyAggregates {
  std::vector<std::string> envs;                  // tasks aggregated, study order
  std::vector<double> one;                        // per task: the score that normalises to 1
  std::vector<OneAnchorSource> one_source;        // per task: where `one` comes from
  std::vector<double> random;                     // per task: the score that normalises to 0
  std::vector<RandomAnchorSource> random_source;  // per task: where `random` comes from
  std::string random_file;                        // path of the random-policy scores read
  std::vector<double> thresholds;      // performance-profile thresholds (normalised score)
  std::vector<AlgoAggregate> algos;    // per algorithm of the study, study order
  std::vector<ImprovementPair> pairs;  // the paper's pairs present in the study
  int resamples = 0;                   // replicates of the IQM/mean/median/gap/P(X>Y) CIs
  int profile_resamples = 0;           // replicates of each profile band
  double gamma = 1.0;                  // optimality-gap threshold, normalised-score units
  AggregateWhy reason;                 // why there are no aggregates at all (else empty)
};

// The aggregates of `summaries` (of `study`); every bootstrap uses `params` (confidence, method)
// with the resample count of `options` and its own seed cell_seed(params.seed, "iqm/<algo>" |
// "mean/<algo>" | "median/<algo>" | "optimality-gap/<algo>" | "profile/<algo>" | "poi/<x>/<y>").
// Throws codelevel::InputError if the random-policy scores' file is missing or malformed, or
// `options` is invalid; a task the file has no score for leaves the aggregates absent (reason).
StudyAggregates build_aggregates(const std::vector<CellSummary>& summaries, const Study& study,
                                 const std::optional<stats::PaperTable>& paper,
                                 const stats::BootstrapParams& params,
                                 const AggregateOptions& options = {});

}  // namespace codelevel::report
