// The synthetic study used by the report tests: the four ablation algorithms on two tasks, four
// agents per cell, whose final5 scores sit at the paper's Table 2 means plus fixed offsets.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "report/study_report.h"
#include "results/study_results.h"
#include "synthetic_store.h"

namespace codelevel::report::testing {

// Study TOML of the synthetic study (name "synth", paper_table "table2", tolerance 0.15; its
// report declares the claims ACLI > AAI and TRPO+ > TRPO, AAI/ACLI, rliable and three figures).
inline std::string synth_study_toml() {
  return R"(name = "synth"
description = "Synthetic Table 2 check"
reduced = true
paper_table = "table2"
score = "final5"
agents = 4
steps = 20480
envs = ["Walker2d-v2", "Hopper-v2"]
algos = ["ppo", "ppo-m", "trpo", "trpo-plus"]
set = ["diagnostics_every=2"]
[tolerance]
relative = 0.15
[report]
claims = ["acli-gt-aai", "trpo-plus-gt-trpo"]
aggregates = ["aai", "acli", "rliable"]
[[report.figure]]
kind = "learning_curves"
[[report.figure]]
kind = "performance_profile"
[[report.figure]]
kind = "trust_region"
)";
}

// `toml` (a synth_study_toml()) whose report also declares the "scores" aggregate.
inline std::string with_scores_aggregate(std::string toml) {
  const std::string from = "aggregates = [\"aai\", \"acli\", \"rliable\"]";
  toml.replace(toml.find(from), from.size(),
               "aggregates = [\"aai\", \"acli\", \"rliable\", \"scores\"]");
  return toml;
}

// Paper Table 2 mean of (algo, env) for the two synthetic tasks.
inline double paper_mean(const std::string& algo, const std::string& env) {
  const bool w = env == "Walker2d-v2";
  if (algo == "ppo") return w ? 3292 : 2513;
  if (algo == "ppo-m") return w ? 2735 : 2142;
  if (algo == "trpo") return w ? 2791 : 2043;
  return w ? 3050 : 2466;
}

// The synthetic study at the paper's budget (999,424 env steps), so --check may compare it.
inline std::string synth_paper_budget_toml() {
  std::string t = synth_study_toml();
  t.replace(t.find("steps = 20480"), 13, "steps = 999424");
  return t;
}

// Fills `store` with the synthetic study: per agent r, 10 iterations with mean return
// target + offset_r + 3 (i - 7), so final5 = target + offset_r; offsets -60, -20, 20, 60.
// `target(algo, env)` gives the cell's target (default: the paper's mean); `skip(algo, env)`
// leaves a cell out; `study_toml` is the definition stored as run; agent r has seed
// seed_base + r (and, unless seed_base is 1000, a run id of its own: another set of runs).
inline void fill_synth(
    SyntheticStore& store,
    const std::function<double(const std::string&, const std::string&)>& target = paper_mean,
    const std::function<bool(const std::string&, const std::string&)>& skip = nullptr,
    const std::string& study_toml = synth_study_toml(), long long seed_base = 1000) {
  store.add_study("synth", study_toml);
  const double offsets[4] = {-60, -20, 20, 60};
  for (const char* algo : {"ppo", "ppo-m", "trpo", "trpo-plus"}) {
    for (const char* env : {"Walker2d-v2", "Hopper-v2"}) {
      if (skip && skip(algo, env)) continue;
      for (int r = 0; r < 4; ++r) {
        SyntheticRun run;
        run.study = "synth";
        run.cell = std::string(algo) + "/" + env;
        run.algo = algo;
        run.env = env;
        run.replicate = r;
        run.seed = seed_base + r;
        if (seed_base != 1000) {
          run.run_id = synthetic_run_id(run.study, run.cell, r) + "-" + std::to_string(seed_base);
        }
        for (int i = 0; i < 10; ++i) {
          run.mean_returns.push_back(target(algo, env) + offsets[r] + 3.0 * (i - 7));
        }
        for (int e = 0; e < 20; ++e) run.episodes.push_back(target(algo, env) + e);
        run.diagnostics = true;
        const bool trpo = std::string(algo).rfind("trpo", 0) == 0;
        run.config_toml = trpo ? "step = \"trpo\"\nmax_kl = 0.07\nclip_eps = 0.2\n"
                               : "step = \"ppo\"\nclip_eps = 0.2\nmax_kl = 0.01\n";
        store.add_run(run);
      }
    }
  }
}

// Adds one finished agent of study "synth" to cell <algo>/<env> with these per-iteration mean
// returns (final5 = the mean of the last 5).
inline void add_agent(SyntheticStore& store, const std::string& algo, const std::string& env,
                      int replicate, const std::vector<double>& mean_returns) {
  SyntheticRun run;
  run.study = "synth";
  run.cell = algo + "/" + env;
  run.algo = algo;
  run.env = env;
  run.replicate = replicate;
  run.mean_returns = mean_returns;
  for (int e = 0; e < 20; ++e) run.episodes.push_back(1000.0 + e);
  store.add_run(run);
}

// A report of a synthetic store and the results it reads (which must outlive it).
struct BuiltReport {
  StudyResults results;
  StudyReport report;
};

// Writes `toml` and a store filled by `fill` into a fresh directory named after `tag`, then loads
// the study's results and builds its report with the default options.
inline std::unique_ptr<BuiltReport> build_synthetic_report(
    const std::string& tag, const std::string& toml,
    const std::function<void(SyntheticStore&)>& fill) {
  const std::string dir = temp_dir(tag);
  write_text(dir + "/synth.toml", toml);
  {
    SyntheticStore st(dir + "/results.db");
    fill(st);
  }
  auto b = std::make_unique<BuiltReport>();
  b->results = load_study_results(dir + "/results.db", dir + "/synth.toml");
  b->report = build_report(b->results, ReportOptions{});
  return b;
}

}  // namespace codelevel::report::testing
