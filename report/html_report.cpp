#include "report/html_report.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "report/ablation_claims_section.h"
#include "report/grid_contrast_section.h"
#include "report/published_section.h"
#include "report/registered_hypotheses_section.h"
#include "report/score_definitions_section.h"
#include "report/score_spread_section.h"
#include "report/standing_section.h"
#include "report/table_render.h"
#include "report/text_format.h"
#include "report/trust_region_section.h"

namespace codelevel::report {

namespace {

const char* kStyle =
    R"(body{font-family:Helvetica,Arial,sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.92em}
th,td{border-top:1px solid #bbb;border-bottom:1px solid #bbb;padding:4px 8px;text-align:center}
th:first-child,td:first-child{text-align:left}
thead th{border-bottom:2px solid #444;border-top:2px solid #444}
td.overlap{color:#1a7f37}td.higher{color:#0550ae}td.lower{color:#cf222e}td.unresolved{color:#6e7781}
li.regression{color:#cf222e}li.inconclusive{color:#9a6700}li.consistent{color:#1a7f37}
.reduced{background:#fff3cd;border:2px solid #d39e00;padding:0.6em 1em;font-weight:bold}
.missing{color:#cf222e}
pre{background:#f6f8fa;padding:0.6em;overflow-x:auto;font-size:0.85em}
figure{margin:1.5em 0}figcaption{font-size:0.9em;color:#444;max-width:1100px}
figure svg{max-width:100%;height:auto}
)";

std::string inline_svg(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::size_t start = text.find("<svg");
  return start == std::string::npos ? "" : text.substr(start);
}

// The values as "a, b", or "-" for none.
// A table of plain texts (escaped) with the given id, header and rows.
std::string text_table(const std::string& id, const std::vector<std::string>& columns,
                       const std::vector<std::vector<std::string>>& rows) {
  std::ostringstream o;
  o << "<table id=\"" << id << "\">\n<thead><tr>";
  for (const std::string& c : columns) o << "<th>" << html_escape(c) << "</th>";
  o << "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    o << "<tr>";
    for (const std::string& cell : row) o << "<td>" << html_escape(cell) << "</td>";
    o << "</tr>\n";
  }
  o << "</tbody>\n</table>\n";
  return o.str();
}

std::string joined(const std::vector<std::string>& values) {
  std::string out;
  for (const std::string& x : values) out += (out.empty() ? "" : ", ") + x;
  return out.empty() ? std::string("-") : out;
}

}  // namespace

std::string render_html(const StudyReport& r, const FigureSet* figures) {
  const Study& d = r.results->study;
  std::ostringstream o;
  const std::string title =
      "codelevel report: " + d.name + (r.reduced ? " (reduced protocol)" : "");
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << html_escape(title) << "</title>\n<style>\n"
    << kStyle << "</style>\n</head>\n<body>\n";
  o << "<h1 id=\"title\">" << html_escape(title) << "</h1>\n";
  if (!d.description.empty()) o << "<p>" << html_escape(d.description) << "</p>\n";
  if (r.reduced) {
    o << "<p class=\"reduced\" id=\"reduced\">REDUCED PROTOCOL: fewer agents and/or env steps "
         "than the paper; these numbers are not a reproduction of the paper's tables.</p>\n";
  }
  o << "<ul id=\"labels\">\n<li>Numbers: " << html_escape(r.number_label()) << ".</li>\n";
  o << "<li>Study: " << d.agents << " agents per cell requested, " << d.steps
    << " env steps per agent; definition "
    << html_escape(r.results->definition_from_store ? "as run, from the store" : "from " + d.source)
    << ".</li>\n";
  o << "<li>Store: " << html_escape(r.options.store_label) << "; report by codelevel "
    << html_escape(r.options.generator_version) << ".</li>\n";
  o << "<li>Compute: " << html_escape(compute_text(r.compute)) << ".</li>\n";
  if (r.paper) {
    o << "<li>Paper: " << html_escape(r.paper->source) << "; " << html_escape(r.paper->agents)
      << " agents per estimate, " << r.paper->bootstrap_resamples << "-sample bootstrap.</li>\n";
  }
  o << "</ul>\n";

  o << "<h2>Results</h2>\n<table id=\"results\">\n<thead><tr><th>" << row_header_label(d)
    << "</th>";
  for (const std::string& env : d.envs) {
    o << "<th>" << html_escape(env) << "</th>";
    if (r.paper) o << "<th>paper</th><th>vs paper</th>";
  }
  o << "</tr></thead>\n<tbody>\n";
  for (const TableRow& row : r.rows) {
    o << "<tr><td>" << html_escape(row.label) << "</td>";
    for (int idx : row.columns) {
      if (idx < 0) {
        o << "<td>-</td>" << (r.paper ? "<td>-</td><td>-</td>" : "");
        continue;
      }
      const CellSummary& s = r.summaries[idx];
      const Cell& k = s.cell->key;
      if (s.ci) {
        o << "<td data-cell=\"" << html_escape(cell_string(k)) << "\">"
          << fmt_mean_ci(s.ci->mean, s.ci->lo, s.ci->hi) << " <small>(n=" << s.scores.size()
          << ")</small></td>";
      } else if (s.mean) {
        o << "<td data-cell=\"" << html_escape(cell_string(k)) << "\">" << fmt_int(*s.mean)
          << " <small>(n=" << s.scores.size() << ", no CI)</small></td>";
      } else if (s.excluded) {
        o << "<td class=\"missing\" data-cell=\"" << html_escape(cell_string(k))
          << "\">excluded</td>";
      } else {
        o << "<td class=\"missing\" data-cell=\"" << html_escape(cell_string(k))
          << "\">missing</td>";
      }
      if (!r.paper) continue;
      const auto& paper = r.paper_cells[idx];
      o << "<td>" << (paper ? paper_cell_text(*paper) : "-") << "</td>";
      const auto& c = r.comparisons[idx];
      if (c) {
        o << "<td class=\"" << verdict_id(c->verdict) << "\">" << html_escape(comparison_text(*c))
          << "</td>";
      } else {
        o << "<td>-</td>";
      }
    }
    o << "</tr>\n";
  }
  for (const std::string& metric : r.metric_names) {
    o << "<tr><td>" << metric_display_name(metric) << "</td>";
    for (const std::string& env : d.envs) {
      const MetricRow* m = r.metric(metric, env);
      o << "<td>"
        << (m && m->ours ? fmt_mean_ci(m->ours->value, m->ours->lo, m->ours->hi) : "missing")
        << "</td>";
      if (!r.paper) continue;
      const std::string p =
          m ? paper_metric_text(m->paper_printed, m->paper_misprinted, m->paper_recomputed) : "-";
      o << "<td>" << p << "</td>";
      if (m && m->verdict != Verdict::not_resolved) {
        o << "<td class=\"" << verdict_id(m->verdict) << "\">"
          << html_escape(metric_comparison_text(*m)) << "</td>";
      } else {
        o << "<td>" << (m ? html_escape(metric_comparison_text(*m)) : "-") << "</td>";
      }
    }
    o << "</tr>\n";
  }
  o << "</tbody>\n</table>\n<p id=\"summary\">" << html_escape(r.summary_line()) << "</p>\n";
  if (const std::string m = r.metrics_line(); !m.empty()) {
    o << "<p id=\"metrics-summary\">" << html_escape(m) << "</p>\n";
  }
  if (r.attribution) o << render_attribution_html(*r.attribution);
  if (!r.explained.cells.empty() || !r.metric_differences.empty()) {
    o << "<h2>Differences from the paper and what was tested</h2>\n<p>"
      << html_escape(explained_differences_method(1.0 - r.options.bootstrap.confidence))
      << "</p>\n<ul id=\"explained\">\n";
    for (const ExplainedDifference& e : r.explained.cells) {
      o << "<li>" << html_escape(difference_text(e)) << "\n<ul>\n";
      for (const ExplainStudy& s : e.studies) {
        o << "<li>" << html_escape(explain_study_text(s)) << "\n<ul>\n";
        for (const ExplainCell& c : s.cells) {
          o << "<li>" << html_escape(explain_cell_text(c)) << "</li>\n";
        }
        o << "</ul></li>\n";
      }
      o << "</ul>\n<p><b>" << html_escape(explained_conclusion(e)) << "</b></p></li>\n";
    }
    o << "</ul>\n";
    if (!r.metric_differences.empty()) {
      const double alpha = 1.0 - r.options.bootstrap.confidence;
      const int compared = metrics_compared(r.metrics);
      o << "<p>" << html_escape(metric_differences_method(alpha))
        << "</p>\n<ul id=\"metric-differences\">\n";
      for (const MetricDifference& d : r.metric_differences) {
        o << "<li>" << html_escape(metric_difference_text(d)) << "\n<ul>\n<li>"
          << html_escape(metric_contrasts_text(d)) << "</li>\n";
        for (const ContrastPart& p : d.parts) {
          o << "<li>" << html_escape(contrast_part_text(p, d)) << "</li>\n";
        }
        o << "<li>" << html_escape(contrast_test_text(d, *r.paper)) << "</li>\n</ul>\n<p><b>"
          << html_escape(metric_difference_conclusion(d, compared)) << "</b></p></li>\n";
      }
      o << "</ul>\n";
    }
  }
  if (!r.score_definitions.empty()) {
    o << "<h2>Score definitions</h2>\n<p>" << html_escape(score_definitions_intro(r)) << "</p>\n"
      << text_table("score-definitions", score_definitions_columns(r), score_definitions_rows(r));
    const std::string counts = score_definitions_counts(r);
    if (!counts.empty()) o << "<p>" << html_escape(counts) << "</p>\n";
  }
  if (!r.spreads.empty()) {
    o << "<h2>Spread between agents</h2>\n<p>" << html_escape(score_spread_intro(r)) << "</p>\n"
      << text_table("score-spread", score_spread_columns(r), score_spread_rows(r)) << "<p>"
      << html_escape(score_spread_counts(r)) << "</p>\n";
  }
  if (!r.standing.empty()) {
    o << "<h2>Standing still (a local optimum)</h2>\n<p>" << html_escape(standing_intro(r))
      << "</p>\n"
      << text_table("standing", standing_columns(r), standing_rows(r));
  }
  if (!r.trust_region.cells.empty()) {
    o << "<h2>Trust regions (paper Figure 2)</h2>\n<p>" << html_escape(trust_region_intro(r))
      << "</p>\n"
      << text_table("trust-region", trust_region_columns(), trust_region_rows(r));
    o << "<ul id=\"trust-region-claims\">\n";
    for (const std::string& line : trust_region_claim_lines(r, false))
      o << "<li>" << html_escape(line) << "</li>\n";
    o << "</ul>\n";
  }
  if (!r.ablation_claims.empty()) {
    o << "<h2>Figure 1's registered claims</h2>\n<p>"
      << html_escape(ablation_claims_intro(r.ablation_claims))
      << "</p>\n<ul id=\"ablation-claims\">\n";
    for (const std::string& line : ablation_claim_lines(r.ablation_claims, false))
      o << "<li>" << html_escape(line) << "</li>\n";
    o << "</ul>\n";
  }
  if (r.declaration.contrast && !r.contrasts.empty()) {
    const auto& [key, baseline] = *r.declaration.contrast;
    o << "<h2>" << html_escape(grid_contrast_heading(key, baseline, r.contrasts)) << "</h2>\n<p>"
      << html_escape(grid_contrast_intro(baseline, r.options.bootstrap.confidence)) << "</p>\n"
      << text_table("contrast", grid_contrast_columns(baseline), grid_contrast_rows(r.contrasts));
  }
  if (!r.hypotheses.empty()) {
    o << "<h2>Registered hypotheses (tested on held-out agents)</h2>\n<p>"
      << html_escape(hypotheses_intro(r)) << "</p>\n";
    for (const HypothesisResult& h : r.hypotheses) {
      o << "<p>" << html_escape(hypothesis_heading(h)) << "</p>\n"
        << text_table(fmt::format("hypothesis-{}", h.declaration.id), hypothesis_columns(h),
                      hypothesis_rows(h))
        << "<p><b>" << html_escape(hypothesis_verdict(h, false)) << "</b></p>\n";
    }
  }

  if (!r.claims.empty()) {
    o << "<h2>Claims of the paper</h2>\n<ul id=\"claims\">\n";
    for (const ClaimCheck& c : r.claims) {
      o << "<li>" << html_escape(c.claim) << " on " << html_escape(c.env) << ": <b>"
        << resolution_text(c.status) << "</b>"
        << html_escape(c.reason.empty() ? "" : " (" + c.reason + ")") << ": "
        << html_escape(c.detail) << "</li>\n";
    }
    o << "</ul>\n";
  }
  if (!r.aggregates.algos.empty()) {
    const StudyAggregates& a = r.aggregates;
    o << "<h2>Aggregates across tasks (rliable)</h2>\n<p>Normalised score = score / reference "
         "score of the task (";
    for (std::size_t t = 0; t < a.envs.size(); ++t) {
      o << (t ? "; " : "") << html_escape(a.envs[t]) << ": " << fmt_int(a.one[t]) << ", "
        << html_escape(a.one_source[t]);
    }
    o << "). IQM and mean pool every agent of every task; "
      << r.options.bootstrap.confidence * 100.0
      << "% stratified bootstrap CIs (agents resampled within each task).</p>\n"
         "<table id=\"aggregates\">\n<thead><tr><th>Algorithm</th><th>agents</th><th>IQM</th>"
         "<th>mean</th></tr></thead>\n<tbody>\n";
    for (const AlgoAggregate& g : a.algos) {
      o << "<tr><td>" << html_escape(algo_display_name(g.algo)) << "</td>";
      if (g.iqm) {
        o << "<td>" << g.agents << "</td><td>" << fmt_ratio_ci(g.iqm->value, g.iqm->lo, g.iqm->hi)
          << "</td><td>" << fmt_ratio_ci(g.mean->value, g.mean->lo, g.mean->hi) << "</td></tr>\n";
      } else {
        o << "<td>-</td><td colspan=\"2\">not computed: " << html_escape(g.reason)
          << "</td></tr>\n";
      }
    }
    o << "</tbody>\n</table>\n";
    if (!a.pairs.empty()) {
      o << "<ul id=\"improvement\">\n";
      for (const ImprovementPair& p : a.pairs) {
        o << "<li>P(" << html_escape(algo_display_name(p.x)) << " &gt; "
          << html_escape(algo_display_name(p.y)) << "), averaged over tasks: "
          << (p.poi ? fmt_ratio_ci(p.poi->value, p.poi->lo, p.poi->hi)
                    : "not computed (" + html_escape(p.reason) + ")")
          << "</li>\n";
      }
      o << "</ul>\n";
    }
  }
  if (!r.published.empty()) {
    o << "<h2>Other implementations' published numbers</h2>\n<p>" << html_escape(published_intro(r))
      << "</p>\n"
      << text_table("published", published_columns(), published_rows_text(r)) << "<p>"
      << html_escape(published_counts(r)) << "</p>\n<ul id=\"published-sources\">\n";
    for (const std::string& line : published_citations(r))
      o << "<li>" << html_escape(line) << "</li>\n";
    o << "</ul>\n";
  }
  for (const RegressionCheck* c : r.checks()) {
    const bool paper = r.paper_check && c == &*r.paper_check;
    o << "<h2>Regression check against " << (paper ? "the paper" : "the reference store")
      << "</h2>\n<ul class=\"check\" id=\"check-" << (paper ? "paper" : "reference") << "\">\n";
    for (const std::string& line : check_header_lines(*c))
      o << "<li>" << html_escape(line) << "</li>\n";
    for (const CellCheck& cell : c->cells) {
      o << "<li class=\"" << check_outcome_id(cell.outcome) << "\">"
        << html_escape(check_cell_line(*c, cell)) << "</li>\n";
    }
    if (c->omnibus) {
      o << "<li class=\"" << check_outcome_id(c->omnibus->outcome) << "\">"
        << html_escape(check_omnibus_line(*c)) << "</li>\n";
    }
    o << "</ul>\n";
  }
  const std::string missing = render_missing(r);
  if (!missing.empty()) {
    o << "<h2>Missing cells</h2>\n<ul id=\"missing\">\n";
    std::istringstream in(missing);
    for (std::string line; std::getline(in, line);) o << "<li>" << html_escape(line) << "</li>\n";
    o << "</ul>\n";
  }
  const std::string excluded = render_excluded(r);
  if (!excluded.empty()) {
    o << "<h2>Excluded cells (a run with a non-finite metric)</h2>\n<ul id=\"excluded\">\n";
    std::istringstream in(excluded);
    for (std::string line; std::getline(in, line);) o << "<li>" << html_escape(line) << "</li>\n";
    o << "</ul>\n";
  }
  if (!r.notes.empty()) {
    o << "<h2>Notes</h2>\n<ul id=\"notes\">\n";
    for (const std::string& n : r.notes) o << "<li>" << html_escape(n) << "</li>\n";
    o << "</ul>\n";
  }
  if (figures != nullptr) {
    o << "<h2>Figures</h2>\n<p id=\"figure-status\">" << html_escape(figures->status) << "</p>\n";
    for (const Figure& f : figures->figures) {
      o << "<figure id=\"fig-" << html_escape(f.id) << "\">\n";
      const std::string svg = f.rendered ? inline_svg(f.svg_path) : "";
      if (svg.empty()) {
        o << "<p class=\"missing\">(not rendered: see " << html_escape(f.id) << ".gp)</p>\n";
      } else {
        o << svg << "\n";
      }
      o << "<figcaption><b>" << html_escape(f.title) << ".</b> " << html_escape(f.caption)
        << "</figcaption>\n</figure>\n";
    }
  }

  o << "<h2>Configuration and numerics version of every cell</h2>\n<table id=\"cells\">\n"
       "<thead><tr><th>cell</th><th>finished</th><th>failed</th><th>pending/running</th>"
       "<th>seeds</th><th>config hash</th><th>numerics version</th><th>mean wall time [s]</th>"
       "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    const CellResults& c = *r.summaries[i].cell;
    const CellProvenance& p = r.provenance[i];
    std::string seeds;
    for (const std::int64_t seed : p.seeds) {
      if (!seeds.empty()) seeds += ' ';
      seeds += std::to_string(seed);
    }
    o << "<tr><td>" << html_escape(cell_string(c.key)) << "</td><td>" << c.finished.size()
      << "</td><td>" << c.failed << "</td><td>" << c.unfinished << "</td><td><small>"
      << html_escape(seeds.empty() ? "-" : seeds) << "</small></td><td>"
      << html_escape(joined(p.config_hashes)) << "</td><td>"
      << html_escape(joined(p.numerics_versions)) << "</td><td>"
      << (p.mean_seconds ? fmt::format("{:.1f}", *p.mean_seconds) : "-") << "</td></tr>\n";
  }
  o << "</tbody>\n</table>\n";
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    for (const AgentRun* a : r.provenance[i].configurations) {
      o << "<details><summary>" << html_escape(cell_string(r.summaries[i].cell->key))
        << ": configuration " << html_escape(a->config_hash) << " (numerics version "
        << html_escape(a->numerics_version) << ")</summary>\n<pre>" << html_escape(a->config_toml)
        << "</pre></details>\n";
    }
  }
  o << "</body>\n</html>\n";
  return o.str();
}

}  // namespace codelevel::report
