// The arm of a grid contrast the tests of report/grid_contrast.h and report/contrast_family.h
// build in memory: replicates 0 .. n - 1 with a score per replicate.
#pragma once

#include <functional>
#include <string>

#include "report/grid_contrast.h"

namespace codelevel::report::testing {

// An arm of `cell` holding replicates [0, n) whose score is `score(replicate)`.
inline ContrastArm contrast_arm(const std::string& cell, int n,
                                const std::function<double(int)>& score) {
  ContrastArm a{cell, {}, {}};
  for (int r = 0; r < n; ++r) {
    a.scores.push_back(score(r));
    a.replicates.push_back(r);
  }
  return a;
}

}  // namespace codelevel::report::testing
