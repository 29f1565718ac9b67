#include "results/wandb_export.h"

#include "common/error.h"
#include "results/foreign_fields.h"

namespace codelevel::results {
namespace {

// One run's columns of the export.
struct RunColumns {
  std::string run;  // the run's name
  std::string key;  // the metric
  int value = -1;   // `<run> - <key>`
  int min = -1;     // `<run> - <key>__MIN` (-1: absent)
  int max = -1;     // `<run> - <key>__MAX`
};

}  // namespace

std::vector<ForeignLog> read_wandb_export(const CsvTable& t, bool step_is_env_step) {
  if (t.header.empty()) throw InputError(t.source + ": no header line");
  const std::string& x = t.header[0];
  if (x != "global_step" && !(x == "Step" && step_is_env_step)) {
    throw InputError(t.source + ": its x column is '" + x + "'" +
                     (x == "Step" ? ": W&B's Step counts log calls, not env steps; plot the panel "
                                    "over global_step and export it again (or "
                                    "--wandb-step-is-env-step if the run logged step=global_step)"
                                  : ", not global_step"));
  }
  std::vector<RunColumns> runs;
  for (std::size_t c = 1; c < t.header.size(); ++c) {
    const std::string& name = t.header[c];
    const auto sep = name.rfind(" - ");
    if (sep == std::string::npos) {
      throw InputError(t.source + ": column '" + name + "' is not '<run> - <metric>'");
    }
    std::string key = name.substr(sep + 3);
    int* slot = nullptr;
    RunColumns* r = nullptr;
    const std::string run = name.substr(0, sep);
    for (const std::string suffix : {"__MIN", "__MAX"}) {
      if (key.ends_with(suffix)) key.resize(key.size() - suffix.size());
    }
    for (RunColumns& existing : runs) {
      if (existing.run == run && existing.key == key) r = &existing;
    }
    if (r == nullptr) {
      runs.push_back({run, key});
      r = &runs.back();
    }
    slot = name.ends_with("__MIN") ? &r->min : name.ends_with("__MAX") ? &r->max : &r->value;
    *slot = static_cast<int>(c);
  }
  std::vector<ForeignLog> logs;
  for (const RunColumns& r : runs) {
    const std::string column = r.run + " - " + r.key;
    if (!r.key.ends_with("episodic_return")) {
      throw InputError(t.source + ": column '" + column +
                       "' is not per-episode returns (export charts/episodic_return)");
    }
    if (r.value < 0) throw InputError(t.source + ": no column '" + column + "'");
    ForeignLog log;
    log.source = t.source + " [" + r.run + "]";
    for (std::size_t i = 0; i < t.records.size(); ++i) {
      if (empty_foreign_field(t.records[i][r.value])) continue;
      ForeignEpisode e;
      e.ret = finite_foreign_field(t, i, r.value, "return");
      e.end_step = count_foreign_field(t, i, 0, x.c_str());
      for (const int bound : {r.min, r.max}) {
        if (bound < 0 || empty_foreign_field(t.records[i][bound])) continue;
        if (finite_foreign_field(t, i, bound, "return bound") != e.ret) {
          throw InputError(foreign_at(t, i) + ": run '" + r.run + "' has " + t.header[bound] + " " +
                           t.records[i][bound] + " beside its value " + t.records[i][r.value] +
                           ": the panel averaged several episodes into this point, so it is not "
                           "one episode's return (export the run's full history instead)");
        }
      }
      if (!log.episodes.empty() && e.end_step < log.episodes.back().end_step) {
        throw InputError(foreign_at(t, i) + ": " + x + " " + t.records[i][0] + " is below the " +
                         std::to_string(log.episodes.back().end_step) + " of an earlier row");
      }
      log.episodes.push_back(e);
    }
    logs.push_back(std::move(log));
  }
  if (logs.empty()) throw InputError(t.source + ": no run column");
  return logs;
}

}  // namespace codelevel::results
