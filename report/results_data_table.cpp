#include "report/results_data_table.h"

#include <optional>
#include <string>
#include <vector>

#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

namespace {

using doc::NumberFormat;

// The columns, in order (report/results_data_table.h).
const std::vector<std::string> kColumns = {"kind",
                                           "study",
                                           "reduced",
                                           "cell",
                                           "algo",
                                           "env",
                                           "grid",
                                           "score",
                                           "agents",
                                           "failed",
                                           "unfinished",
                                           "no_score",
                                           "mean",
                                           "ci_lo",
                                           "ci_hi",
                                           "ci_method",
                                           "confidence",
                                           "resamples",
                                           "seed",
                                           "paper_mean",
                                           "paper_ci_lo",
                                           "paper_ci_hi",
                                           "paper_recomputed",
                                           "verdict",
                                           "verdict_reason",
                                           "diff",
                                           "rel_diff",
                                           "tolerance",
                                           "check",
                                           "check_reason",
                                           "min_detectable_diff",
                                           "power_at_tolerance",
                                           "check_p",
                                           "check_adjusted_p"};

// A number cell, or an empty cell if there is none.
doc::Cell opt_number(const std::optional<double>& v, NumberFormat format) {
  return v ? doc::number_cell(*v, format) : doc::Cell{};
}

// `n` empty cells appended to `row`.
void blank(std::vector<doc::Cell>& row, std::size_t n) { row.resize(row.size() + n); }

}  // namespace

doc::Table results_data_table(const StudyReport& r) {
  const Study& d = r.results->study;
  const stats::BootstrapParams& b = r.options.bootstrap;
  doc::Table t{.columns = kColumns, .id = "results-data"};
  const std::string score(stats::score_name(r.options.score));
  const auto head = [&](const std::string& kind, const std::string& cell) {
    return std::vector<doc::Cell>{{kind}, {d.name}, {r.reduced ? "true" : "false"}, {cell}};
  };
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    const CellSummary& s = r.summaries[i];
    const Cell& k = s.cell->key;
    std::vector<doc::Cell> row = head("cell", cell_string(k));
    row.insert(row.end(), {{k.algo},
                           {k.env},
                           {grid_label(k)},
                           {score},
                           {std::to_string(s.scores.size())},
                           {std::to_string(s.cell->failed)},
                           {std::to_string(s.cell->unfinished)},
                           {std::to_string(s.no_score)},
                           opt_number(s.mean, NumberFormat::integer)});
    if (s.ci) {
      row.push_back(doc::number_cell(s.ci->lo, NumberFormat::integer));
      row.push_back(doc::number_cell(s.ci->hi, NumberFormat::integer));
    } else {
      blank(row, 2);
    }
    row.insert(row.end(), {{std::string(stats::ci_method_name(b.method))},
                           doc::number_cell(b.confidence),
                           {std::to_string(b.resamples)},
                           {std::to_string(s.seed)}});
    if (r.paper_cells[i]) {
      const stats::PaperCell& p = *r.paper_cells[i];
      row.push_back(doc::number_cell(p.mean, NumberFormat::integer));
      row.push_back(opt_number(p.ci_lo, NumberFormat::integer));
      row.push_back(opt_number(p.ci_hi, NumberFormat::integer));
    } else {
      blank(row, 3);
    }
    blank(row, 1);  // paper_recomputed: AAI/ACLI rows only
    if (const auto& c = r.comparisons[i]) {
      row.insert(row.end(), {{verdict_id(c->verdict)},
                             {unresolved_reason_text(c->reason)},
                             doc::number_cell(c->diff, NumberFormat::signed_integer),
                             doc::number_cell(c->rel_diff, NumberFormat::percent)});
    } else {
      blank(row, 4);
    }
    row.push_back(opt_number(r.tolerance, NumberFormat::percent));
    if (const CellCheck* chk = r.paper_check_of(i)) {
      row.insert(row.end(), {{check_outcome_id(chk->outcome)},
                             {check_reason_text(*r.paper_check, chk->reason)}});
      if (chk->test) {
        row.insert(row.end(), {doc::number_cell(chk->min_detectable, NumberFormat::integer),
                               doc::number_cell(chk->power_at_tolerance, NumberFormat::sig3),
                               doc::number_cell(chk->test->p_value, NumberFormat::sig3),
                               doc::number_cell(chk->adjusted_p, NumberFormat::sig3)});
      } else {
        blank(row, 4);
      }
    } else {
      blank(row, 6);
    }
    t.rows.push_back(std::move(row));
  }
  for (const MetricRow& m : r.metrics) {
    std::vector<doc::Cell> row = head(m.metric, m.metric + "/" + m.env);
    row.insert(row.end(), {{}, {m.env}, {}, {score}});
    blank(row, 4);  // agents, failed, unfinished, no_score
    if (m.ours) {
      row.insert(row.end(), {doc::number_cell(m.ours->value, NumberFormat::integer),
                             doc::number_cell(m.ours->lo, NumberFormat::integer),
                             doc::number_cell(m.ours->hi, NumberFormat::integer)});
    } else {
      blank(row, 3);
    }
    // AAI/ACLI intervals are projections of Welch contrast intervals: no resamples, no seed.
    row.insert(row.end(), {{"projection-welch"},
                           doc::number_cell(m.ours ? m.ours->confidence : b.confidence),
                           {"0"},
                           {},
                           opt_number(m.paper_printed, NumberFormat::integer)});
    blank(row, 2);  // paper_ci_lo, paper_ci_hi
    row.push_back(opt_number(m.paper_recomputed, NumberFormat::integer));
    row.push_back({m.verdict != Verdict::not_resolved ? verdict_id(m.verdict) : ""});
    blank(row, 1);  // verdict_reason
    if (m.diff) {
      row.push_back(doc::number_cell(*m.diff, NumberFormat::signed_integer));
      row.push_back(opt_number(m.rel_diff, NumberFormat::percent));
    } else {
      blank(row, 2);
    }
    blank(row, 7);  // tolerance and the check's columns
    t.rows.push_back(std::move(row));
  }
  const auto stat_row = [&](const std::string& kind, const std::string& cell,
                            const std::string& algo, const std::optional<stats::StatCi>& v,
                            int agents) {
    std::vector<doc::Cell> row = head(kind, cell);
    row.insert(row.end(), {{algo}, {}, {}, {score}, {agents > 0 ? std::to_string(agents) : ""}});
    blank(row, 3);  // failed, unfinished, no_score
    if (v) {
      row.insert(row.end(), {doc::number_cell(v->value, NumberFormat::sig3),
                             doc::number_cell(v->lo, NumberFormat::sig3),
                             doc::number_cell(v->hi, NumberFormat::sig3),
                             {std::string(stats::ci_method_name(v->method))},
                             doc::number_cell(v->confidence),
                             {std::to_string(v->resamples)},
                             {std::to_string(v->seed)}});
    } else {
      blank(row, 3);
      row.insert(row.end(), {{std::string(stats::ci_method_name(b.method))},
                             doc::number_cell(b.confidence),
                             {std::to_string(r.aggregates.resamples)},
                             {}});
    }
    blank(row, 15);  // the paper's, the verdict's and the check's columns
    t.rows.push_back(std::move(row));
  };
  for (const AlgoAggregate& g : r.aggregates.algos) {
    stat_row("iqm", "iqm/" + g.algo, g.algo, g.iqm, g.agents);
    stat_row("mean_normalised", "mean/" + g.algo, g.algo, g.mean, g.agents);
    stat_row("median_normalised", "median/" + g.algo, g.algo, g.median, g.agents);
    stat_row("optimality_gap", "optimality-gap/" + g.algo, g.algo, g.optimality_gap, g.agents);
  }
  for (const ImprovementPair& p : r.aggregates.pairs) {
    stat_row("probability_of_improvement", "poi/" + p.x + "/" + p.y, p.x + ">" + p.y, p.poi, 0);
  }
  return t;
}

}  // namespace codelevel::report
