#include "report/score_definitions_section.h"

#include <sstream>

#include <fmt/format.h>

#include "report/row_head.h"
#include "report/section_vocabulary.h"
#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::string score_definitions_intro(const StudyReport& r) {
  return score_definitions_intro_text(r.options.bootstrap.confidence, r.paper.has_value());
}

namespace {

// The definitions of the per-agent scores, one item each.
doc::List score_definitions_list() {
  doc::List list;
  for (const stats::Score score : score_definition_order()) {
    list.items.push_back({score_definition_line(score)});
  }
  return list;
}

}  // namespace

std::vector<std::string> score_definitions_columns(const StudyReport& r) {
  std::vector<stats::Score> scores;
  for (const ScoreDefinition& def : r.score_definitions) scores.push_back(def.score);
  return score_definitions_columns_text(row_head_columns(r, row_grid_keys(r)), scores,
                                        r.paper.has_value());
}

std::vector<std::vector<std::string>> score_definitions_rows(const StudyReport& r) {
  const Study& d = r.results->study;
  const std::vector<std::string> keys = row_grid_keys(r);
  std::vector<std::vector<std::string>> rows;
  for (const TableCell& t : r.table_cells()) {
    const CellSummary& main = r.summaries[t.summary];
    if (!main.mean && !main.excluded) continue;
    std::vector<std::string> cells = row_head_texts(*t.row, keys);
    cells.push_back(d.envs[t.env]);
    for (const ScoreDefinition& def : r.score_definitions) {
      std::string text = cell_summary_text(def.summaries[t.summary]);
      if (def.comparisons[t.summary])
        text += ", " + verdict_text(def.comparisons[t.summary]->verdict);
      cells.push_back(std::move(text));
    }
    if (r.paper) {
      cells.push_back(r.paper_cells[t.summary] ? paper_cell_text(*r.paper_cells[t.summary]) : "-");
    }
    rows.push_back(std::move(cells));
  }
  return rows;
}

std::string score_definitions_counts(const StudyReport& r) {
  if (!r.paper) return "";
  return score_definitions_counts_text(r.score_definitions);
}

std::vector<doc::Block> score_definitions_section(const StudyReport& r) {
  if (r.score_definitions.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::score_definitions),
                 .id = "score-definitions-section"};
  s.blocks.push_back(doc::Paragraph{score_definitions_intro(r)});
  s.blocks.push_back(score_definitions_list());
  s.blocks.push_back(doc::text_table("score-definitions", score_definitions_columns(r),
                                     score_definitions_rows(r)));
  if (const std::string counts = score_definitions_counts(r); !counts.empty()) {
    s.blocks.push_back(doc::Paragraph{counts});
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
