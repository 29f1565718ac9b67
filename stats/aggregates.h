// rliable-style aggregates across tasks (Agarwal et al., NeurIPS 2021): the interquartile mean
// (IQM) of all runs of all tasks, and the probability of improvement of one algorithm over
// another, each with a stratified bootstrap CI (runs resampled within each task). Scores of
// different tasks are only comparable after normalisation; pass normalised scores (see
// normalize_scores) when aggregating across tasks.
#pragma once

#include <span>
#include <vector>

#include "stats/bootstrap.h"

namespace codelevel::stats {

// scipy.stats.trim_mean: sorts, cuts k = floor(proportion_to_cut * n) values from each end and
// averages the n - 2k left. proportion_to_cut in [0, 0.5); NaN for an empty span.
double trimmed_mean(std::span<const double> values, double proportion_to_cut);

// Interquartile mean, rliable's definition: trimmed_mean(values, 0.25) (so no fractional
// weighting: n = 5 averages the middle 3, n = 6 the middle 4, n < 4 is the plain mean).
double iqm(std::span<const double> values);

// IQM of the runs of all tasks pooled together (task_scores[t][r] = score of run r on task t).
double iqm_pooled(const Strata& task_scores);

// Pooled IQM with a stratified bootstrap CI: each replicate resamples the runs of every task
// with replacement independently (rliable's StratifiedBootstrap). Throws codelevel::InputError
// for no tasks, a task without runs, a non-finite score, or invalid params.
StatCi iqm_ci(const Strata& task_scores, const BootstrapParams& params = {});

// P(X > Y) on one task: the fraction of pairs (x_i, y_j) with x_i > y_j, ties counting 0.5
// (= Mann-Whitney U_x / (n_x n_y)). NaN if either side is empty.
double probability_of_improvement(std::span<const double> x, std::span<const double> y);

// P(X > Y) averaged over tasks (x_tasks[t], y_tasks[t] = runs of X, Y on task t). Throws
// codelevel::InputError if the task counts differ or there are no tasks.
double probability_of_improvement(const Strata& x_tasks, const Strata& y_tasks);

// Average P(X > Y) with a stratified bootstrap CI: each replicate resamples X's and Y's runs
// independently within every task (rliable's StratifiedIndependentBootstrap; strata in the
// order x_tasks[0..T-1], y_tasks[0..T-1]). Throws codelevel::InputError as above, or for an
// empty task or a non-finite score.
StatCi probability_of_improvement_ci(const Strata& x_tasks, const Strata& y_tasks,
                                     const BootstrapParams& params = {});

// (score - zero) / (one - zero) for each score: 0 at the `zero` reference score (e.g. a random
// policy), 1 at the `one` reference (e.g. a published result). Throws codelevel::InputError if
// one == zero.
std::vector<double> normalize_scores(std::span<const double> scores, double zero, double one);

}  // namespace codelevel::stats
