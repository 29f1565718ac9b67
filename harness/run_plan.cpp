#include "harness/run_plan.h"

#include "common/data_path.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "common/rng.h"
#include "harness/step_budget.h"
#include "harness/study_points.h"

namespace codelevel::harness {

std::uint64_t agent_seed(const std::string& config_hash, int replicate) {
  return derive_seed(fnv1a64("codelevel-agent/" + config_hash),
                     "replicate#" + std::to_string(replicate));
}

std::string make_run_id(const std::string& config_hash, std::uint64_t seed,
                        const std::string& numerics_version) {
  return config_hash + "-" + std::to_string(seed) + "-" + numerics_version;
}

std::vector<PlannedRun> plan_study(const Study& study) {
  const std::vector<StudyPoint> points = study_points(study);
  std::vector<PlannedRun> plan;
  for (const auto& algo : study.algos) {
    for (const auto& env : study.envs) {
      for (const auto& point : points) {
        std::string cell = algo + "/" + env;
        std::vector<std::string> sets = study.sets;
        for (const auto& [key, value] : point) {
          cell += "/" + key + "=" + value;
          sets.push_back(key + "=" + value);
        }
        TrainConfig config;
        try {
          config = budgeted_config(algo, env, sets, study.steps, "steps");
        } catch (const InputError& e) {
          throw InputError("study " + study.name + ", cell " + cell + ": " + e.what());
        }
        const std::string toml = to_toml(config);
        const std::string hash = config_hash(config);
        for (int r = 0; r < study.agents; ++r) {
          PlannedRun run;
          run.study = study.name;
          run.cell = cell;
          run.replicate = r;
          run.seed = agent_seed(hash, r);
          run.config = config;
          run.config_toml = toml;
          run.config_hash = hash;
          run.run_id = make_run_id(hash, run.seed, numerics_version());
          run.index = static_cast<int>(plan.size());
          plan.push_back(std::move(run));
        }
      }
    }
  }
  return plan;
}

}  // namespace codelevel::harness
