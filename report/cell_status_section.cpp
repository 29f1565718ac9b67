#include "report/cell_status_section.h"

#include <string>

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

}  // namespace

std::vector<doc::Block> cell_status_sections(const StudyReport& r) {
  std::vector<doc::Block> out;
  doc::List missing{.id = "missing"}, excluded{.id = "excluded"};
  for (const CellSummary& s : r.summaries) {
    const std::string cell = cell_string(s.cell->key);
    if (s.excluded) {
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
