#include "results/tensorboard_csv.h"

#include <filesystem>

#include "common/error.h"
#include "results/foreign_fields.h"

namespace codelevel::results {
namespace {

// TensorBoard's default sample of a scalar's points (its --samples_per_plugin scalars=1000).
constexpr std::size_t kTensorboardSample = 1000;

// The tag a TensorBoard export's file name carries (run-<run>-tag-<tag>.csv, '/' written '_'), or
// "" when the name has none.
std::string tag_of(const std::string& path) {
  const std::string name = std::filesystem::path(path).stem().string();
  const auto at = name.rfind("-tag-");
  return at == std::string::npos ? "" : name.substr(at + 5);
}

}  // namespace

ForeignLog read_tensorboard_csv(const CsvTable& t) {
  const std::string tag = tag_of(t.source);
  if (!tag.empty() && !tag.ends_with("episodic_return")) {
    const bool running_mean = tag.find("ep_rew_mean") != std::string::npos;
    throw InputError(t.source + ": its tag '" + tag + "' is not per-episode returns" +
                     (running_mean ? " (ep_rew_mean is a mean over the last 100 episodes: "
                                     "--format sb3-progress reads it, for last100 only)"
                                   : " (export charts/episodic_return)"));
  }
  const int step = required_foreign_column(t, {"Step"});
  const int value = required_foreign_column(t, {"Value"});
  ForeignLog log;
  log.source = t.source;
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    if (empty_foreign_field(t.records[i][value])) continue;
    ForeignEpisode e;
    e.ret = finite_foreign_field(t, i, value, "Value");
    e.end_step = count_foreign_field(t, i, step, "Step");
    if (!log.episodes.empty() && e.end_step < log.episodes.back().end_step) {
      throw InputError(foreign_at(t, i) + ": Step " + t.records[i][step] + " is below the " +
                       std::to_string(log.episodes.back().end_step) + " of an earlier row");
    }
    log.episodes.push_back(e);
  }
  return log;
}

bool tensorboard_sampled(const ForeignLog& log) {
  return log.episodes.size() == kTensorboardSample;
}

}  // namespace codelevel::results
