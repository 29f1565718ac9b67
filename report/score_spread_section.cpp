#include "report/score_spread_section.h"

#include <algorithm>
#include <sstream>

#include <fmt/format.h>

#include "report/text_format.h"
#include "report/vocabulary.h"
#include "stats/bootstrap.h"
#include "stats/sd_ci.h"

namespace codelevel::report {

namespace {

// The verdict of our sd against the paper's bound, in the table's words.
std::string spread_verdict_text(Verdict v) {
  switch (v) {
    case Verdict::higher:
      return "above";
    case Verdict::lower:
      return "below";
    case Verdict::overlap:
      return "bound in our CI";
    case Verdict::not_resolved:
      break;
  }
  return "not resolved";
}

// Whether an estimate's sample is heavy-tailed enough that its CI is measured below its level.
bool below_level(const SpreadEstimate& e) {
  return stats::bonett_below_level(stats::SdCi{.kurtosis = e.kurtosis});
}

}  // namespace

std::string score_spread_intro(const StudyReport& r) {
  const int agents = r.spreads.empty() ? 0 : r.spreads.front().paper_agents;
  const stats::BootstrapParams& b = r.options.bootstrap;
  return fmt::format(
      "The paper trains {} agents per estimate (more, it says, for some high-variance cases) and "
      "prints {:g}% CIs. So each CI gives the standard error of its mean, se = (hi - lo) / (2 z). "
      "It also gives a lower bound on its per-agent standard deviation, se x sqrt({}) (the sd "
      "itself with exactly {} agents). Ours, from the same agents under each score definition: sd "
      "(n - 1) [{:g}% Bonett CI] (n), and whether its CI lies above the paper's bound, below it, "
      "or holds it. Above it, either the paper's cell came from more agents than {}, or its "
      "agents' scores spread less than ours. The last column gives that number of agents at our "
      "{} sd, (sd / se)^2. Less spread could come from another score definition, or from agents "
      "that behave more alike. Below it, our agents spread less than the paper's can. Bonett's "
      "(2006) CI widens with the agents' kurtosis; a bootstrap CI of an sd is too narrow on "
      "heavy-tailed cells.",
      r.paper ? r.paper->agents : std::to_string(agents),
      r.paper ? r.paper->confidence * 100.0 : 95.0, agents, agents, b.confidence * 100.0, agents,
      stats::score_name(r.options.score));
}

std::vector<std::string> score_spread_columns(const StudyReport& r) {
  const Study& d = r.results->study;
  std::vector<std::string> columns = {row_header_label(d), "Task", "paper's sd, at least"};
  for (const ScoreDefinition& def : r.score_definitions) {
    columns.push_back(std::string(stats::score_name(def.score)) + " sd");
  }
  columns.push_back(fmt::format("paper's agents at our {} sd", stats::score_name(r.options.score)));
  return columns;
}

std::vector<std::vector<std::string>> score_spread_rows(const StudyReport& r) {
  const Study& d = r.results->study;
  std::vector<std::vector<std::string>> rows;
  for (const TableCell& t : r.table_cells()) {
    const auto it = std::find_if(r.spreads.begin(), r.spreads.end(),
                                 [&](const SpreadCell& c) { return c.summary == t.summary; });
    if (it == r.spreads.end()) continue;
    std::vector<std::string> cells = {t.row->label, d.envs[t.env], fmt_int(it->paper_sd_bound)};
    for (const auto& est : it->ours) {
      cells.push_back(
          est ? fmt::format("{} (n={}), {}{}", fmt_mean_ci(est->sd.value, est->sd.lo, est->sd.hi),
                            est->n, spread_verdict_text(est->verdict),
                            below_level(*est) ? fmt::format("; kurtosis {:.1f}: CI below its level",
                                                            est->kurtosis)
                                              : "")
              : "-");
    }
    cells.push_back(it->agents_at_our_sd ? fmt_int(*it->agents_at_our_sd) : "-");
    rows.push_back(std::move(cells));
  }
  return rows;
}

std::string score_spread_counts(const StudyReport& r) {
  if (r.spreads.empty()) return "";
  std::ostringstream o;
  o << "Our per-agent sd against the lower bound of the paper's:";
  for (std::size_t k = 0; k < r.score_definitions.size(); ++k) {
    int resolved = 0, above = 0, below = 0;
    for (const SpreadCell& c : r.spreads) {
      if (k >= c.ours.size() || !c.ours[k] || c.ours[k]->verdict == Verdict::not_resolved) {
        continue;
      }
      ++resolved;
      above += c.ours[k]->verdict == Verdict::higher;
      below += c.ours[k]->verdict == Verdict::lower;
    }
    o << (k ? ";" : "") << " " << stats::score_name(r.score_definitions[k].score) << " above in "
      << above << "/" << resolved << " cells, below in " << below;
  }
  std::vector<double> needed;
  for (const SpreadCell& c : r.spreads) {
    if (c.agents_at_our_sd) needed.push_back(*c.agents_at_our_sd);
  }
  if (!needed.empty()) {
    std::sort(needed.begin(), needed.end());
    const double median = stats::quantile_sorted(needed, 0.5);
    o << ". At our " << stats::score_name(r.options.score) << " sd the paper's CIs would come from "
      << fmt_int(needed.front()) << " to " << fmt_int(needed.back()) << " agents (median "
      << fmt_int(median) << ") against its stated "
      << (r.paper ? r.paper->agents : std::to_string(r.spreads.front().paper_agents));
  }
  o << ".";
  return o.str();
}

std::vector<doc::Block> score_spread_section(const StudyReport& r) {
  if (r.spreads.empty()) return {};
  doc::Section s{.title = "Spread between agents", .id = "score-spread-section"};
  s.blocks.push_back(doc::Paragraph{score_spread_intro(r)});
  s.blocks.push_back(
      doc::text_table("score-spread", score_spread_columns(r), score_spread_rows(r)));
  s.blocks.push_back(doc::Paragraph{score_spread_counts(r)});
  const bool flagged = std::any_of(r.spreads.begin(), r.spreads.end(), [](const SpreadCell& c) {
    return std::any_of(c.ours.begin(), c.ours.end(),
                       [](const auto& e) { return e && below_level(*e); });
  });
  if (flagged) {
    s.blocks.push_back(doc::Paragraph{fmt::format(
        "A cell marked \"CI below its level\" has a kurtosis estimate of at least {:g}. On the "
        "shipped cells with such kurtosis Bonett's CI covered {:.2f}-{:.2f} at nominal 0.95 "
        "(BENCHMARKS.md, interval coverage). Its verdict is not at the stated level.",
        stats::kBonettHeavyTailKurtosis, stats::kBonettHeavyTailCoverageLow,
        stats::kBonettHeavyTailCoverageHigh)});
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
