#include "report/table_render.h"

#include <sstream>

#include <fmt/format.h>

#include "report/csv_renderer.h"
#include "report/markdown_renderer.h"
#include "report/report_document.h"
#include "report/results_data_table.h"
#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

namespace {

// Writes the LaTeX rows of `r`'s metrics to `o` (nothing without metrics; a \midrule first): per
// metric its name, then " & " and `cell(m)` for each of the study's tasks (m null where the metric
// has no row there).
template <typename Cell>
void latex_metric_rows(std::ostream& o, const StudyReport& r, Cell cell) {
  if (r.metric_names.empty()) return;
  o << "\\midrule\n";
  for (const std::string& metric : r.metric_names) {
    o << metric_display_name(metric);
    for (const std::string& env : r.results->study.envs) {
      o << " & ";
      cell(r.metric(metric, env));
    }
    o << " \\\\\n";
  }
}

}  // namespace

std::string check_item_line(const CheckItem& item) {
  std::string s = item.statement.plain();
  for (const std::string& f : item.facts) s += "; " + f;
  return s;
}

std::vector<std::string> check_header_lines(const RegressionCheck& c) {
  std::vector<std::string> out;
  for (const CheckItem& item : check_header_items(c)) out.push_back(check_item_line(item));
  return out;
}

std::string check_cell_line(const RegressionCheck& check, const CellCheck& c) {
  return check_item_line(check_cell_item(check, c));
}

std::string check_omnibus_line(const RegressionCheck& c) {
  const std::optional<CheckItem> item = check_omnibus_item(c);
  return item ? check_item_line(*item) : "";
}

std::string render_markdown(const StudyReport& r, const FigureSet* figures) {
  return render_markdown(build_document(r, figures));
}

std::string render_latex(const StudyReport& r) {
  const Study& d = r.results->study;
  std::ostringstream o;
  const std::vector<std::size_t>& ns = r.agents_per_estimate;
  const bool uniform_n = ns.size() <= 1;
  const std::size_t cols = d.envs.size();
  const LatexTableWords& w = latex_table_words();
  o << "% codelevel report, study " << d.name << (r.reduced ? " (" + w.reduced_tag + ")" : "")
    << "; needs \\usepackage{booktabs}\n";
  o << "\\begin{table}[t]\n\\centering\n\\caption{" << tex_escape(as_sentence(d.description))
    << (r.reduced ? " \\textbf{" + w.reduced_sentence + "}" : "")
    << tex_escape(latex_caption_numbers_text(
           r.options.score, r.options.bootstrap, !r.metric_names.empty(),
           ns.empty() ? -1 : (uniform_n ? static_cast<long long>(ns.front()) : 0)));
  o << ".}\n{\\begin{sc}\n\\begin{tabular}{@{}l" << std::string(cols, 'c') << "@{}}\n\\toprule\n";
  o << " & \\multicolumn{" << cols << "}{c}{" << w.task_header << "} \\\\\n" << row_header_label(d);
  for (const std::string& env : d.envs) o << " & " << tex_escape(env);
  o << " \\\\\n\\midrule\n";
  for (const TableRow& row : r.rows) {
    o << tex_escape(row.label);
    for (int idx : row.columns) {
      o << " & ";
      if (idx < 0 || !r.summaries[idx].mean) {
        o << (idx >= 0 && r.summaries[idx].excluded ? w.excluded : "---");
        continue;
      }
      const CellSummary& s = r.summaries[idx];
      if (!s.ci) {
        o << fmt_int(*s.mean) << " (" << s.scores.size() << ", " << w.no_ci << ")";
        continue;
      }
      o << fmt_mean_ci(s.ci->mean, s.ci->lo, s.ci->hi);
      if (!uniform_n) o << " (" << s.scores.size() << ")";
    }
    o << " \\\\\n";
  }
  latex_metric_rows(o, r, [&o](const MetricRow* m) {
    o << (m && m->ours ? fmt_mean_ci(m->ours->value, m->ours->lo, m->ours->hi) : "---");
  });
  o << "\\bottomrule\n\\end{tabular}\n\\end{sc}\n}\n\\label{tab:codelevel-" << d.name
    << "}\n\\end{table}\n";
  if (!r.paper) return o.str();

  o << "\n\\begin{table}[t]\n\\centering\n\\caption{"
    << tex_escape(latex_paper_caption_text(d.name)) << tex_escape(summary_line(r))
    << "}\n{\\begin{sc}\n\\begin{tabular}{@{}l";
  for (std::size_t i = 0; i < cols; ++i) o << "cc";
  o << "@{}}\n\\toprule\n";
  for (const std::string& env : d.envs) o << " & \\multicolumn{2}{c}{" << tex_escape(env) << "}";
  o << " \\\\\n";
  for (std::size_t i = 0; i < cols; ++i) {
    o << "\\cmidrule(lr){" << 2 + 2 * i << "-" << 3 + 2 * i << "}";
  }
  o << "\n" << w.step_header;
  for (std::size_t i = 0; i < cols; ++i) o << " & " << w.paper << " & " << w.ours_minus_paper;
  o << " \\\\\n\\midrule\n";
  for (const TableRow& row : r.rows) {
    o << tex_escape(row.label);
    for (int idx : row.columns) {
      const bool in_paper = idx >= 0 && r.paper_cells[idx];
      o << " & " << (in_paper ? paper_cell_text(*r.paper_cells[idx]) : "---") << " & ";
      if (idx >= 0 && r.comparisons[idx]) {
        const PaperComparison& c = *r.comparisons[idx];
        if (std::isfinite(c.diff)) o << "$" << fmt_signed_int(c.diff) << "$ ";
        o << "(" << (c.verdict == Verdict::overlap ? w.overlap : verdict_text(c.verdict)) << ")";
      } else {
        o << "---";
      }
    }
    o << " \\\\\n";
  }
  latex_metric_rows(o, r, [&o, &w](const MetricRow* m) {
    o << (m ? tex_escape(
                  paper_metric_text(m->paper_printed, m->paper_misprinted, m->paper_recomputed))
            : "---")
      << " & ";
    if (m && m->diff) {
      o << "$" << fmt_signed_int(*m->diff) << "$";
      if (m->verdict != Verdict::not_resolved) {
        o << " (" << (m->verdict == Verdict::overlap ? w.in_our_ci : verdict_text(m->verdict))
          << ")";
      }
    } else {
      o << "---";
    }
  });
  o << "\\bottomrule\n\\end{tabular}\n\\end{sc}\n}\n\\end{table}\n";
  return o.str();
}

std::string render_csv(const StudyReport& r) { return render_csv(results_data_table(r)); }

std::string render_check(const StudyReport& r) {
  std::string out;
  CheckTally t;
  const auto checks = r.checks();
  for (const RegressionCheck* c : checks) {
    for (const std::string& line : check_header_lines(*c)) out += line + "\n";
    for (const CellCheck& cell : c->cells) {
      out += "  " + check_cell_line(*c, cell) + "\n";
      t.other_configuration += cell.configuration_differs;
    }
    if (c->omnibus) out += "  " + check_omnibus_line(*c) + "\n";
    t.cells += static_cast<int>(c->cells.size());
    t.regressions += c->count(CheckOutcome::regression);
    t.inconclusive += c->count(CheckOutcome::inconclusive);
    t.omnibus_regression =
        t.omnibus_regression || (c->omnibus && c->omnibus->outcome == CheckOutcome::regression);
    t.omnibus_underpowered =
        t.omnibus_underpowered || (c->omnibus && c->omnibus->outcome == CheckOutcome::inconclusive);
  }
  t.references = checks.size();
  t.status = check_exit_status(checks);
  return out + check_summary_text(t);
}

}  // namespace codelevel::report
