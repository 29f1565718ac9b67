// TensorBoard's CSV export of one scalar (the UI's "download CSV", file name
// run-<run>-tag-<tag>.csv): `Wall time,Step,Value`. It is read as per-episode returns, as CleanRL
// logs charts/episodic_return: one row per finished episode, at its global_step (env steps summed
// over the run's vectorised envs). Episode lengths are not in it, so none counts as truncated and
// the standing-agents analysis has nothing to read; final5, max and last100 are computed as for a
// CleanRL CSV. A file named for another tag is refused by name (a running mean such as SB3's
// rollout/ep_rew_mean is not per-episode returns). TensorBoard's UI keeps 1,000 points of a scalar
// unless started with --samples_per_plugin scalars=0, so an export of exactly 1,000 rows is a
// sample of the episodes, not all of them: the conversion says so (`sampled`).
#pragma once

#include "results/csv_text.h"
#include "results/foreign_log.h"

namespace codelevel::results {

// The episodes of a TensorBoard CSV export; throws InputError naming the file (and line) on a
// missing column, a bad number, a step that goes back or a tag that is not an episodic return.
ForeignLog read_tensorboard_csv(const CsvTable& table);

// True when `log` has exactly as many episodes as TensorBoard's default scalar sample keeps.
bool tensorboard_sampled(const ForeignLog& log);

}  // namespace codelevel::results
