#include "harness/override_effect.h"

#include <algorithm>
#include <map>

#include "algos/train_config.h"
#include "common/algorithm_id.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "results/run_records.h"

namespace codelevel::harness {
namespace {

// "key=value" or an InputError naming the option.
void check_key_value(const std::string& kv, const std::string& option) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size()) {
    throw InputError(option + " '" + kv + "': expected key=value");
  }
}

// A --where on the run's identity ("algo=ppo", "env=Hopper-v2"), which no override can set, as
// (key, value); absent for a configuration key.
std::optional<std::pair<std::string, std::string>> where_identity(const std::string& kv) {
  const auto eq = kv.find('=');
  const std::string key = kv.substr(0, eq);
  if (key != "algo" && key != "env") return std::nullopt;
  return std::make_pair(key, kv.substr(eq + 1));
}

}  // namespace

OverridePlan plan_override_effect(const OverrideOptions& o) {
  if (o.overrides.empty()) throw InputError("--set: at least one key=value override is needed");
  for (const auto& kv : o.overrides) {
    check_key_value(kv, "--set");
    if (kv.substr(0, kv.find('=')) == "iterations") {
      throw InputError("--set " + kv +
                       ": 'iterations' cannot be overridden: a run's iterations are its steps / "
                       "steps_per_iteration (--iterations K chooses how many are compared)");
    }
  }
  for (const auto& kv : o.where) check_key_value(kv, "--where");
  if (o.iterations && *o.iterations < 1) {
    throw InputError("--iterations must be at least 1, got " + std::to_string(*o.iterations));
  }
  if (o.runs_per_pair < 1) {
    throw InputError("--runs must be at least 1, got " + std::to_string(o.runs_per_pair));
  }
  if (o.jobs < 1) throw InputError("--jobs must be at least 1, got " + std::to_string(o.jobs));
  // Unknown keys and bad values fail here, before the store is read.
  {
    TrainConfig probe = resolve_config(algorithm_id_text(AlgorithmId::kPpo), "Hopper-v2", {});
    for (const auto& kv : o.overrides) apply_override(probe, kv);
    for (const auto& kv : o.where) {
      if (!where_identity(kv)) apply_override(probe, kv);
    }
  }
  const results::Store store = results::Store::open_existing(o.store_path, false);
  const results::ReadSnapshot snapshot(store);
  const std::string where = "store '" + o.store_path + "'";
  // Runs of another numerics version differ for that reason alone: only this build's bits count.
  const std::string raw = raw_numerics_version(), mine = numerics_version();
  OverridePlan plan;
  std::vector<VerifyTarget> candidates;
  std::vector<std::string> versions = {mine};
  if (raw != mine) versions.push_back(raw);
  for (const std::string& version : versions) {
    if (!candidates.empty()) break;
    for (const results::StoredRunRecord& s : results::runs_with_iterations(store, version)) {
      const TrainConfig stored =
          parse_config_toml(s.config_toml, "runs.config_toml of " + s.run_id);
      const std::string text = to_toml(stored);
      bool matches = true;
      for (const auto& kv : o.where) {
        if (const auto id = where_identity(kv)) {
          matches = matches && (id->first == "algo" ? s.algo : s.env) == id->second;
          continue;
        }
        TrainConfig c = stored;
        apply_override(c, kv);
        matches = matches && to_toml(c) == text;
      }
      if (!matches) continue;
      TrainConfig changed = stored;
      for (const auto& kv : o.overrides) apply_override(changed, kv);
      const std::string changed_text = to_toml(changed);
      if (changed_text == text) continue;  // the run already has the overridden values
      VerifyTarget t;
      static_cast<results::StoredRunRecord&>(t) = s;
      t.config_toml = changed_text;
      candidates.push_back(std::move(t));
      plan.version = version;
    }
  }
  plan.matching = static_cast<int>(candidates.size());
  if (candidates.empty()) {
    std::string filter;
    for (const auto& kv : o.where) filter += (filter.empty() ? " with " : ", ") + kv;
    const std::string version = "'" + mine + "'" + (raw != mine ? " (raw '" + raw + "')" : "");
    throw InputError(where + " has no run of this build's numerics version " + version + filter +
                     " that the overrides change");
  }
  // N per (algo, env), in the store's order (algo, env, replicate, cell, run id).
  std::map<std::pair<std::string, std::string>, int> taken;
  int fewest = 0;
  for (const VerifyTarget& t : candidates) {
    if (o.iterations && t.iterations_done < *o.iterations) continue;
    int& n = taken[{t.algo, t.env}];
    if (n >= o.runs_per_pair) continue;
    ++n;
    fewest = plan.runs.empty() ? t.iterations_done : std::min(fewest, t.iterations_done);
    plan.runs.push_back(t);
  }
  if (plan.runs.empty()) {
    throw InputError("--iterations " + std::to_string(*o.iterations) + ": none of the " +
                     std::to_string(plan.matching) + " matching run(s) in " + where + " has " +
                     std::to_string(*o.iterations) + " iterations stored");
  }
  plan.iterations = o.iterations ? *o.iterations : fewest;
  for (auto& t : plan.runs) {
    t.stored = results::read_stored_rows(store, t.run_id, plan.iterations);
  }
  return plan;
}

}  // namespace codelevel::harness
