#include "harness/run_plan.h"

#include "common/data_path.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "harness/step_budget.h"
#include "results/cell.h"

namespace codelevel::harness {

std::vector<PlannedRun> plan_study(const Study& study) {
  std::vector<PlannedRun> plan;
  for (const results::Cell& key : results::study_cells(study)) {
    const std::string cell = results::cell_string(key);
    std::vector<std::string> sets = study.sets;
    for (const auto& [k, value] : key.grid) sets.push_back(k + "=" + value);
    TrainConfig config;
    try {
      config = budgeted_config(key.algo, key.env, sets, study.steps, "steps");
    } catch (const InputError& e) {
      throw InputError("study " + study.name + ", cell " + cell + ": " + e.what());
    }
    const std::string toml = to_toml(config);
    const std::string hash = config_hash(config);
    for (int r = 0; r < study.agents; ++r) {
      PlannedRun run;
      run.study = study.name;
      run.key = key;
      run.cell = cell;
      run.replicate = r;
      run.seed = agent_seed(hash, r);
      run.algo = config.algo;
      run.env = config.env;
      run.config = config;
      run.config_toml = toml;
      run.config_hash = hash;
      run.run_id = make_run_id(hash, run.seed, numerics_version());
      run.index = static_cast<int>(plan.size());
      plan.push_back(std::move(run));
    }
  }
  return plan;
}

std::vector<results::RunIdentity> run_identities(const std::vector<PlannedRun>& plan) {
  return std::vector<results::RunIdentity>(plan.begin(), plan.end());
}

void check_config_value(const std::string& assignment) {
  TrainConfig probe;
  apply_override(probe, assignment);
}

}  // namespace codelevel::harness
