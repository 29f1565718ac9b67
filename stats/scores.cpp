#include "stats/scores.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace codelevel::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kFinalWindow = 5;
constexpr std::size_t kLastEpisodes = 100;

bool keep(double value, Sentinel sentinel) {
  return sentinel == Sentinel::include || value != kNoEpisodeSentinel;
}

}  // namespace

std::string_view score_name(Score score) {
  switch (score) {
    case Score::final5:
      return "final5";
    case Score::max:
      return "max";
    case Score::last100:
      return "last100";
  }
  return "unknown";
}

Score parse_score(std::string_view name) {
  for (Score s : {Score::final5, Score::max, Score::last100}) {
    if (score_name(s) == name) return s;
  }
  throw InputError("unknown score '" + std::string(name) + "' (expected final5, max or last100)");
}

double score_final5(std::span<const double> iteration_mean_returns, Sentinel sentinel) {
  const std::size_t n = iteration_mean_returns.size();
  const std::size_t first = n > kFinalWindow ? n - kFinalWindow : 0;
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = first; i < n; ++i) {
    if (!keep(iteration_mean_returns[i], sentinel)) continue;
    sum += iteration_mean_returns[i];
    ++count;
  }
  return count == 0 ? kNaN : sum / static_cast<double>(count);
}

double score_max(std::span<const double> iteration_mean_returns, Sentinel sentinel) {
  double best = -std::numeric_limits<double>::infinity();
  bool any = false;
  for (double v : iteration_mean_returns) {
    if (!keep(v, sentinel)) continue;
    best = std::max(best, v);
    any = true;
  }
  return any ? best : kNaN;
}

double score_last100(std::span<const double> episode_returns) {
  const std::size_t n = episode_returns.size();
  if (n == 0) return kNaN;
  const std::size_t first = n > kLastEpisodes ? n - kLastEpisodes : 0;
  double sum = 0.0;
  for (std::size_t i = first; i < n; ++i) sum += episode_returns[i];
  return sum / static_cast<double>(n - first);
}

double compute_score(Score score, const AgentCurve& curve, Sentinel sentinel) {
  switch (score) {
    case Score::final5:
      return score_final5(curve.iteration_mean_returns, sentinel);
    case Score::max:
      return score_max(curve.iteration_mean_returns, sentinel);
    case Score::last100:
      return score_last100(curve.episode_returns);
  }
  return kNaN;
}

}  // namespace codelevel::stats
