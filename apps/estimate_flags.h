// The --estimate flags shared by `sweep` and `slurm`: --estimate, --calibration, --recalibrate.
#pragma once

#include <boost/program_options.hpp>
#include <string>

#include "harness/cost_estimate.h"

namespace codelevel::cli {

// The estimate's command-line flags.
struct EstimateFlags {
  bool estimate = false;             // --estimate: print the predicted cost, train nothing
  std::string calibration = "auto";  // --calibration auto | measured
  bool recalibrate = false;          // --recalibrate: measure again, ignoring the cache
  int calibration_iterations = 2;    // --calibration-iterations per (step, task)

  // Adds the flags to desc.
  void add_to(boost::program_options::options_description& desc);
  // The options of harness::estimate_cost (this host); throws InputError on a bad value.
  harness::EstimateOptions options(bool retry_failed) const;
};

}  // namespace codelevel::cli
