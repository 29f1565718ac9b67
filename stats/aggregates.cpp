#include "stats/aggregates.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"

namespace codelevel::stats {

double trimmed_mean(std::span<const double> values, double proportion_to_cut) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (!(proportion_to_cut >= 0.0 && proportion_to_cut < 0.5)) {
    throw InputError("trimmed mean: proportion to cut must be in [0, 0.5), got " +
                     std::to_string(proportion_to_cut));
  }
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const auto cut = static_cast<std::size_t>(proportion_to_cut * static_cast<double>(n));
  double sum = 0.0;
  for (std::size_t i = cut; i < n - cut; ++i) sum += sorted[i];
  return sum / static_cast<double>(n - 2 * cut);
}

double iqm(std::span<const double> values) { return trimmed_mean(values, 0.25); }

double iqm_pooled(const Strata& task_scores) {
  std::vector<double> pooled;
  for (const auto& task : task_scores) pooled.insert(pooled.end(), task.begin(), task.end());
  return iqm(pooled);
}

StatCi iqm_ci(const Strata& task_scores, const BootstrapParams& params) {
  return stratified_bootstrap_ci(task_scores, iqm_pooled, params);
}

double probability_of_improvement(std::span<const double> x, std::span<const double> y) {
  if (x.empty() || y.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> ys(y.begin(), y.end());
  std::sort(ys.begin(), ys.end());
  double wins = 0.0;
  for (double xi : x) {
    const auto lower = std::lower_bound(ys.begin(), ys.end(), xi);
    const auto upper = std::upper_bound(lower, ys.end(), xi);
    wins += static_cast<double>(lower - ys.begin()) + 0.5 * static_cast<double>(upper - lower);
  }
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

namespace {

void check_task_counts(const Strata& x_tasks, const Strata& y_tasks) {
  if (x_tasks.empty()) throw InputError("probability of improvement: no tasks given");
  if (x_tasks.size() != y_tasks.size()) {
    throw InputError("probability of improvement: X has " + std::to_string(x_tasks.size()) +
                     " tasks but Y has " + std::to_string(y_tasks.size()));
  }
}

}  // namespace

double probability_of_improvement(const Strata& x_tasks, const Strata& y_tasks) {
  check_task_counts(x_tasks, y_tasks);
  double sum = 0.0;
  for (std::size_t t = 0; t < x_tasks.size(); ++t) {
    sum += probability_of_improvement(x_tasks[t], y_tasks[t]);
  }
  return sum / static_cast<double>(x_tasks.size());
}

StatCi probability_of_improvement_ci(const Strata& x_tasks, const Strata& y_tasks,
                                     const BootstrapParams& params) {
  check_task_counts(x_tasks, y_tasks);
  const std::size_t tasks = x_tasks.size();
  Strata strata = x_tasks;
  strata.insert(strata.end(), y_tasks.begin(), y_tasks.end());
  const auto statistic = [tasks](const Strata& s) {
    double sum = 0.0;
    for (std::size_t t = 0; t < tasks; ++t) {
      sum += probability_of_improvement(s[t], s[tasks + t]);
    }
    return sum / static_cast<double>(tasks);
  };
  return stratified_bootstrap_ci(strata, statistic, params);
}

std::vector<double> normalize_scores(std::span<const double> scores, double zero, double one) {
  if (one == zero) {
    throw InputError("normalize scores: the two reference scores are equal (" +
                     std::to_string(zero) + ")");
  }
  std::vector<double> out;
  out.reserve(scores.size());
  for (double s : scores) out.push_back((s - zero) / (one - zero));
  return out;
}

}  // namespace codelevel::stats
