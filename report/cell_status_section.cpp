#include "report/cell_status_section.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "report/section_vocabulary.h"
#include "report/vocabulary.h"

namespace codelevel::report {

namespace {

// A section holding `list`, or nothing if the list is empty.
void add_list_section(SectionHeading heading, doc::List list, std::vector<doc::Block>& out) {
  if (list.items.empty()) return;
  doc::Section s{.title = section_heading_text(heading), .id = list.id + "-section"};
  s.blocks.push_back(std::move(list));
  out.push_back(std::move(s));
}

// True if the cell has no runs in the store at all (none pending, failed or finished).
bool never_run(const CellSummary& s) {
  return !s.excluded && !s.mean && s.cell->finished.empty() && s.cell->store_cell.empty() &&
         s.cell->failed == 0 && s.cell->unfinished == 0;
}

}  // namespace

std::vector<doc::Block> cell_status_sections(const StudyReport& r) {
  std::vector<doc::Block> out;
  doc::List missing{.id = "missing"}, excluded{.id = "excluded"};
  // A task (algorithm, env) of a grid whose every cell has no runs gets one line, not one per
  // cell (an untrained task of the ablation has 64).
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> task_cells;  // never, all
  for (const CellSummary& s : r.summaries) {
    auto& [never, all] = task_cells[{s.cell->key.algo, s.cell->key.env}];
    never += never_run(s);
    ++all;
  }
  const auto untrained_task = [&](const CellSummary& s) {
    const auto& [never, all] = task_cells.at({s.cell->key.algo, s.cell->key.env});
    return all > 1 && never == all;
  };
  // Cells never run outside such a task, grouped by env and grid point: the algorithms of a
  // group share one line (the push study's untrained level reads "Hopper-v2/push=false, no runs
  // in the store: ppo, ppo-m, ..." instead of a line per algorithm).
  std::map<std::string, std::vector<std::string>> never_algos;  // env and grid -> algorithms
  const auto env_point = [](const results::Cell& c) {           // the cell's name without "<algo>/"
    return cell_string(c).substr(c.algo.size() + 1);
  };
  for (const CellSummary& s : r.summaries) {
    if (never_run(s) && !untrained_task(s))
      never_algos[env_point(s.cell->key)].push_back(s.cell->key.algo);
  }
  std::map<std::pair<std::string, std::string>, bool> task_listed;
  std::map<std::string, bool> point_listed;
  for (const CellSummary& s : r.summaries) {
    const std::string cell = cell_string(s.cell->key);
    const std::string point = env_point(s.cell->key);
    if (never_run(s) && !untrained_task(s) && never_algos.at(point).size() > 1) {
      bool& listed = point_listed[point];
      if (!listed) missing.items.push_back({never_run_cells_text(point, never_algos.at(point))});
      listed = true;
    } else if (untrained_task(s)) {
      bool& listed = task_listed[{s.cell->key.algo, s.cell->key.env}];
      if (!listed) {
        missing.items.push_back(
            {untrained_task_text(s.cell->key.algo, s.cell->key.env,
                                 task_cells.at({s.cell->key.algo, s.cell->key.env}).second)});
      }
      listed = true;
    } else if (s.excluded) {
      excluded.items.push_back({excluded_cell_text(cell, cell_exclusion_text(*s.excluded))});
    } else if (!s.mean) {
      missing.items.push_back(
          {cell + ": " +
           (s.cell->finished.empty() ? missing_reason_text(!s.cell->store_cell.empty(),
                                                           s.cell->failed, s.cell->unfinished)
                                     : no_defined_score_text())});
    }
  }
  add_list_section(SectionHeading::missing, std::move(missing), out);
  add_list_section(SectionHeading::excluded, std::move(excluded), out);
  doc::List failed{.id = "failed"};
  for (const CellSummary& s : r.summaries) {
    if (s.cell->failed == 0) continue;
    std::string reasons;
    for (const std::string& x : s.cell->failure_reasons) {
      reasons += (reasons.empty() ? "" : "; ") + failure_reason_text(x);
    }
    failed.items.push_back({failed_runs_text(cell_string(s.cell->key), s.cell->failed, reasons)});
  }
  add_list_section(SectionHeading::failed, std::move(failed), out);
  return out;
}

}  // namespace codelevel::report
