#include "report/score_definitions_section.h"

#include <sstream>

#include <fmt/format.h>

#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::string score_definitions_intro(const StudyReport& r) {
  return std::string(
             "The paper does not state its per-agent score. The table has the same agents under "
             "each definition, as mean [") +
         fmt::format("{:g}", r.options.bootstrap.confidence * 100.0) + "% CI] (n)" +
         (r.paper ? " and the verdict against the paper's CI" : "") + ":";
}

namespace {

// The definitions of the per-agent scores, one item each.
doc::List score_definitions_list() {
  return doc::List{.items = {{"final5: mean of the last 5 iterations' mean episode return"},
                             {"max: the best iteration's mean episode return"},
                             {"last100: mean return of the last 100 episodes"}}};
}

}  // namespace

std::vector<std::string> score_definitions_columns(const StudyReport& r) {
  const Study& d = r.results->study;
  std::vector<std::string> columns = {row_header_label(d), "Task"};
  for (const ScoreDefinition& def : r.score_definitions) {
    columns.emplace_back(stats::score_name(def.score));
  }
  if (r.paper) columns.emplace_back("paper");
  return columns;
}

std::vector<std::vector<std::string>> score_definitions_rows(const StudyReport& r) {
  const Study& d = r.results->study;
  std::vector<std::vector<std::string>> rows;
  for (const TableCell& t : r.table_cells()) {
    const CellSummary& main = r.summaries[t.summary];
    if (!main.mean && !main.excluded) continue;
    std::vector<std::string> cells = {t.row->label, d.envs[t.env]};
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
  std::ostringstream o;
  o << "CIs overlapping the paper's:";
  for (std::size_t i = 0; i < r.score_definitions.size(); ++i) {
    const ScoreDefinition& def = r.score_definitions[i];
    o << (i ? ";" : "") << " " << stats::score_name(def.score) << " " << def.consistent << "/"
      << def.compared;
  }
  o << ".";
  return o.str();
}

std::vector<doc::Block> score_definitions_section(const StudyReport& r) {
  if (r.score_definitions.empty()) return {};
  doc::Section s{.title = "Score definitions", .id = "score-definitions-section"};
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
