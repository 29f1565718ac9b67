// Per-agent scores: one number summarising an agent's training run. Every score shown anywhere is
// labelled with the Score it is (final5, max or last100), because the paper does not say which one
// its Tables 2-3 use (spec algorithms.md §5).
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace codelevel::stats {

// Value of an iteration's mean return when no episode finished during that iteration (released
// code, `mean_reward`). A genuine mean return of exactly -1.0 is indistinguishable from it; that
// is vanishingly rare on the MuJoCo tasks and is accepted.
inline constexpr double kNoEpisodeSentinel = -1.0;

// Which per-agent score to compute.
enum class Score {
  final5,   // mean of the last 5 iterations' mean episode return (released code's stored result)
  max,      // max over iterations of the mean episode return (paper-era analysis notebooks)
  last100,  // mean return of the last 100 completed episodes
};

// The score's id ("final5", "max", "last100").
std::string_view score_name(Score score);

// Parses a score id as printed by score_name; throws codelevel::InputError naming an unknown id.
Score parse_score(std::string_view name);

// How the -1 sentinel (no episode finished) is treated by final5 and max.
enum class Sentinel {
  skip,     // default: sentinel iterations are ignored (they carry no return)
  include,  // as the released code: -1 is averaged / maximised like any other value
};

// final5 from per-iteration mean returns (in episode-return units, oldest first). The window is
// always the last 5 iterations (fewer if the run is shorter); with Sentinel::skip the sentinel
// iterations inside that window are dropped and the rest averaged. Returns NaN if nothing is left
// (empty run, or all 5 iterations sentinel).
double score_final5(std::span<const double> iteration_mean_returns,
                    Sentinel sentinel = Sentinel::skip);

// max from per-iteration mean returns (oldest first); with Sentinel::skip sentinel iterations are
// ignored. Returns NaN if no iteration is left.
double score_max(std::span<const double> iteration_mean_returns,
                 Sentinel sentinel = Sentinel::skip);

// last100 from the returns of completed episodes in completion order (oldest first): the mean of
// the last min(100, count) of them. Returns NaN if there are none.
double score_last100(std::span<const double> episode_returns);

// An agent's training record, the input to compute_score.
struct AgentCurve {
  std::span<const double> iteration_mean_returns;  // per iteration, mean return; -1 = none finished
  std::span<const double> episode_returns;         // every completed episode's return, in order
};

// Computes `score` from the part of `curve` it uses (final5/max: iterations; last100: episodes).
double compute_score(Score score, const AgentCurve& curve, Sentinel sentinel = Sentinel::skip);

}  // namespace codelevel::stats
