#include "apps/estimate_flags.h"

#include "common/error.h"
#include "results/store.h"

namespace po = boost::program_options;

namespace codelevel::cli {

void EstimateFlags::add_to(po::options_description& desc) {
  desc.add_options()("estimate", po::bool_switch(&estimate),
                     "print the runs left after reuse of the store, their predicted core-hours "
                     "per task and in total and the wall time; train and write nothing")(
      "calibration", po::value(&calibration),
      "--estimate's step costs: auto (finished runs of this host in the store where there are "
      "any, else measured) or measured (a short measured calibration, cached)")(
      "recalibrate", po::bool_switch(&recalibrate),
      "--estimate: measure the calibration again instead of reading the cache")(
      "calibration-iterations", po::value(&calibration_iterations),
      "--estimate: iterations per algorithm family and task of a measured calibration "
      "(default 2)");
}

harness::EstimateOptions EstimateFlags::options(bool retry_failed) const {
  if (calibration != "auto" && calibration != "measured") {
    throw InputError("--calibration must be auto or measured, not '" + calibration + "'");
  }
  if (calibration_iterations < 1 || calibration_iterations > 100) {
    throw InputError("--calibration-iterations must be in [1, 100], got " +
                     std::to_string(calibration_iterations));
  }
  harness::EstimateOptions o;
  o.retry_failed = retry_failed;
  o.measured_only = calibration == "measured";
  o.recalibrate = recalibrate;
  o.calibration_iterations = calibration_iterations;
  o.host = results::host_name();
  return o;
}

}  // namespace codelevel::cli
