// The learning curves of a report as data: per env, per table row with finished agents, the mean
// over agents of each iteration's mean return with its bootstrap CI, thinned to about
// `max_points` iterations (the last always kept). Computed once by build_report when the study
// declares the learning_curves figure; figures.cpp only draws them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

struct TableRow;

// One point of a curve.
struct CurvePoint {
  long long env_steps = 0;  // env steps at the iteration (the iteration index if not stored)
  double mean = 0.0;        // mean over agents with an episode at that iteration, score units
  double lo = 0.0;          // CI lower bound, score units
  double hi = 0.0;          // CI upper bound, score units
};

// The curve of one table row on one env.
struct LearningCurve {
  const CellSummary* summary = nullptr;  // the row's cell on this env
  std::string label;                     // the row label
  std::string algo;                      // algorithm id (its colour)
  std::vector<CurvePoint> points;        // in iteration order
};

// The curves of one env.
struct EnvCurves {
  std::string env;                    // env id
  std::vector<LearningCurve> curves;  // in row order; rows without a drawable cell left out
};

// The curves of every env of `envs` over `rows` (columns in env order), each point's CI from
// `params` with the cell's seed.
std::vector<EnvCurves> build_learning_curves(const std::vector<CellSummary>& summaries,
                                             const std::vector<TableRow>& rows,
                                             const std::vector<std::string>& envs,
                                             const stats::BootstrapParams& params, int max_points);

}  // namespace codelevel::report
