// A W&B panel's CSV export ("Export panel data" of a line plot): an x column, then per run
// `<run> - <key>` and, where the panel shows a range, `<run> - <key>__MIN` and `<run> -
// <key>__MAX`. Each run column is one agent. The key must be an episodic return (CleanRL's
// charts/episodic_return): its rows are read as episodes ending at the x value. The x column must
// count env steps: `global_step` (CleanRL's); W&B's own `Step` counts log calls, not env steps (a
// panel on W&B's default x-axis), and is refused unless the run logged with step=global_step
// (`step_is_env_step`). A row whose __MIN or __MAX differs from its value is the mean of a bucket
// of several episodes (the panel sampled its points), so not one episode's return: refused, naming
// the row; export the run's full history (the W&B API's run.scan_history) as a CleanRL CSV instead.
#pragma once

#include <vector>

#include "results/csv_text.h"
#include "results/foreign_log.h"

namespace codelevel::results {

// The runs of a W&B panel export, in column order; throws InputError naming the file, the column
// or the line on anything above.
std::vector<ForeignLog> read_wandb_export(const CsvTable& table, bool step_is_env_step);

}  // namespace codelevel::results
