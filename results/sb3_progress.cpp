#include "results/sb3_progress.h"

#include "common/error.h"
#include "results/csv_text.h"
#include "results/foreign_fields.h"
#include "results/monitor_header.h"

namespace codelevel::results {

ProgressLast100 read_sb3_progress_last100(const std::string& path, std::int64_t budget) {
  const CsvTable t = parse_csv(without_utf8_bom(read_maybe_gzip(path)), path);
  if (t.header.empty()) throw InputError(path + ": no header line");
  const int step = required_foreign_column(t, {"time/total_timesteps"});
  const int mean = required_foreign_column(t, {"rollout/ep_rew_mean"});
  ProgressLast100 out;
  out.source = path;
  bool found = false;
  std::int64_t previous = 0;
  for (std::size_t i = 0; i < t.records.size(); ++i) {
    const std::int64_t s = count_foreign_field(t, i, step, "time/total_timesteps");
    if (s < previous) {
      throw InputError(foreign_at(t, i) + ": time/total_timesteps " + t.records[i][step] +
                       " is below the " + std::to_string(previous) + " of an earlier row");
    }
    previous = s;
    if (s > budget) {
      ++out.later_rows;
      continue;
    }
    // Before the first episode ends SB3 logs no ep_rew_mean.
    if (empty_foreign_field(t.records[i][mean])) continue;
    out.last100 = finite_foreign_field(t, i, mean, "rollout/ep_rew_mean");
    out.step = s;
    found = true;
  }
  if (!found) {
    throw InputError(path + ": no row with rollout/ep_rew_mean at or before env step " +
                     std::to_string(budget));
  }
  return out;
}

void check_sb3_progress_score(const std::string& score) {
  if (score == "last100") return;
  throw InputError("--score " + score +
                   ": an SB3 progress.csv holds rollout/ep_rew_mean, the mean return of the last "
                   "100 episodes at each log, not the episodes of each iteration that " +
                   score + " needs; it gives last100 only");
}

}  // namespace codelevel::results
