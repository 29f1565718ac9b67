#include "report/results_section.h"

#include <string>

#include "report/row_head.h"
#include "report/section_vocabulary.h"
#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

namespace {

// The numerics versions as "a, b", or "-" for none.
std::string versions_text(const std::vector<std::string>& versions) {
  std::string s;
  for (const std::string& x : versions) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "-" : s;
}

// A table cell showing study cell `s`'s summary.
doc::Cell summary_cell(const CellSummary& s) {
  doc::Cell c{cell_summary_text(s)};
  c.data_cell = cell_string(s.cell->key);
  if (!s.mean) c.css_class = "missing";
  return c;
}

}  // namespace

std::string report_title(const StudyReport& r) {
  return report_title_text(r.results->study.name, r.reduced);
}

std::vector<doc::Block> front_matter(const StudyReport& r) {
  const Study& d = r.results->study;
  std::vector<doc::Block> out;
  if (!d.description.empty()) out.push_back(doc::Paragraph{as_sentence(d.description)});
  if (r.reduced) {
    out.push_back(doc::Paragraph{doc::strong(reduced_protocol_text()), "reduced", "reduced"});
  }
  doc::List labels{.id = "labels"};
  labels.items.push_back({numbers_label_text(number_label(r))});
  labels.items.push_back(
      {study_label_text(d.agents, d.steps, r.results->definition_from_store, d.source)});
  labels.items.push_back({store_label_text(
      r.options.store_label, versions_text(r.numerics_versions), r.options.generator_version)});
  labels.items.push_back({compute_label_text(compute_text(r.compute))});
  if (r.paper) {
    labels.items.push_back({paper_label_text(r.paper->source, r.paper->agents,
                                             r.paper->bootstrap_resamples, r.paper->confidence)});
  }
  out.push_back(std::move(labels));
  return out;
}

std::vector<doc::Block> results_section(const StudyReport& r) {
  const Study& d = r.results->study;
  doc::Table t{.id = "results"};
  const std::vector<std::string> keys = row_grid_keys(r);
  t.columns = row_head_columns(r, keys);
  // The empty cells under the grid keys' columns in a row that is not a grid point.
  const std::vector<doc::Cell> no_grid(keys.size(), doc::Cell{""});
  for (const std::string& env : d.envs) {
    t.columns.push_back(env);
    if (r.paper) {
      t.columns.push_back(paper_column_text());
      t.columns.push_back(vs_paper_column_text());
    }
  }
  for (const TableRow& row : r.rows) {
    std::vector<doc::Cell> cells;
    for (std::string& text : row_head_texts(row, keys)) cells.push_back({std::move(text)});
    for (int idx : row.columns) {
      if (idx < 0) {
        cells.push_back({"-"});
        if (r.paper) cells.insert(cells.end(), {{"-"}, {"-"}});
        continue;
      }
      cells.push_back(summary_cell(r.summaries[idx]));
      if (!r.paper) continue;
      const auto& paper = r.paper_cells[idx];
      cells.push_back({paper ? paper_cell_text(*paper) : "-"});
      const auto& cmp = r.comparisons[idx];
      doc::Cell vs{cmp ? comparison_text(*cmp) : "-"};
      if (cmp) vs.css_class = verdict_id(cmp->verdict);
      cells.push_back(std::move(vs));
    }
    t.rows.push_back(std::move(cells));
  }
  for (const std::string& metric : r.metric_names) {
    std::vector<doc::Cell> cells{{metric_display_name(metric)}};
    cells.insert(cells.end(), no_grid.begin(), no_grid.end());
    for (const std::string& env : d.envs) {
      const MetricRow* m = r.metric(metric, env);
      cells.push_back({m && m->ours ? fmt_mean_ci(m->ours->value, m->ours->lo, m->ours->hi)
                                    : missing_metric_text()});
      if (!r.paper) continue;
      cells.push_back(
          {m ? paper_metric_text(m->paper_printed, m->paper_misprinted, m->paper_recomputed)
             : "-"});
      doc::Cell vs{m ? metric_comparison_text(*m) : "-"};
      if (m && m->verdict != Verdict::not_resolved) vs.css_class = verdict_id(m->verdict);
      cells.push_back(std::move(vs));
    }
    t.rows.push_back(std::move(cells));
  }
  if (r.paper && !r.paper->baselines_ppo.empty()) {
    std::vector<doc::Cell> cells{{baselines_row_text()}};
    cells.insert(cells.end(), no_grid.begin(), no_grid.end());
    for (const std::string& env : d.envs) {
      auto it = r.paper->baselines_ppo.find(env);
      cells.insert(
          cells.end(),
          {{"-"}, {it != r.paper->baselines_ppo.end() ? fmt_int(it->second) : "-"}, {"-"}});
    }
    t.rows.push_back(std::move(cells));
  }
  doc::Section s{.title = section_heading_text(SectionHeading::results), .id = "results-section"};
  s.blocks.push_back(std::move(t));
  s.blocks.push_back(doc::Paragraph{summary_line(r), "summary"});
  doc::append_lead_and_list(s.blocks, metrics_lines(r), "metrics-rules", "metrics-summary");
  return {std::move(s)};
}

}  // namespace codelevel::report
