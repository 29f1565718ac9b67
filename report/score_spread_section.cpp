#include "report/score_spread_section.h"

#include <algorithm>

#include <fmt/format.h>

#include "report/row_head.h"
#include "report/section_vocabulary.h"
#include "report/text_format.h"
#include "report/vocabulary.h"
#include "stats/bootstrap.h"
#include "stats/sd_ci.h"

namespace codelevel::report {

namespace {

// Whether an estimate's sample is heavy-tailed enough that its CI is measured below its level.
bool below_level(const SpreadEstimate& e) {
  return stats::bonett_below_level(stats::SdCi{.kurtosis = e.kurtosis});
}

}  // namespace

std::vector<std::string> score_spread_intro(const StudyReport& r) {
  const int agents = r.spreads.empty() ? 0 : r.spreads.front().paper_agents;
  return score_spread_intro_text(r.paper ? r.paper->agents : std::to_string(agents),
                                 r.paper ? r.paper->confidence : 0.95, agents,
                                 r.options.bootstrap.confidence, r.options.score);
}

std::vector<std::string> score_spread_columns(const StudyReport& r) {
  std::vector<stats::Score> scores;
  for (const ScoreDefinition& def : r.score_definitions) scores.push_back(def.score);
  return score_spread_columns_text(row_head_columns(r, row_grid_keys(r)), scores, r.options.score);
}

std::vector<std::vector<std::string>> score_spread_rows(const StudyReport& r) {
  const Study& d = r.results->study;
  const std::vector<std::string> keys = row_grid_keys(r);
  std::vector<std::vector<std::string>> rows;
  for (const TableCell& t : r.table_cells()) {
    const auto it = std::find_if(r.spreads.begin(), r.spreads.end(),
                                 [&](const SpreadCell& c) { return c.summary == t.summary; });
    if (it == r.spreads.end()) continue;
    std::vector<std::string> cells = row_head_texts(*t.row, keys);
    cells.insert(cells.end(), {d.envs[t.env], fmt_int(it->paper_sd_bound)});
    for (const auto& est : it->ours) {
      cells.push_back(est ? spread_estimate_text(*est, below_level(*est)) : "-");
    }
    cells.push_back(it->agents_at_our_sd ? fmt_int(*it->agents_at_our_sd) : "-");
    rows.push_back(std::move(cells));
  }
  return rows;
}

std::string score_spread_counts(const StudyReport& r) {
  if (r.spreads.empty()) return "";
  std::vector<SpreadCount> counts;
  for (std::size_t k = 0; k < r.score_definitions.size(); ++k) {
    SpreadCount count{.score = r.score_definitions[k].score};
    for (const SpreadCell& c : r.spreads) {
      if (k >= c.ours.size() || !c.ours[k] || c.ours[k]->verdict == Verdict::not_resolved) {
        continue;
      }
      ++count.resolved;
      count.above += c.ours[k]->verdict == Verdict::higher;
      count.below += c.ours[k]->verdict == Verdict::lower;
    }
    counts.push_back(count);
  }
  std::vector<double> needed;
  for (const SpreadCell& c : r.spreads) {
    if (c.agents_at_our_sd) needed.push_back(*c.agents_at_our_sd);
  }
  std::optional<AgentsNeeded> at_our_sd;
  if (!needed.empty()) {
    std::sort(needed.begin(), needed.end());
    at_our_sd = AgentsNeeded{
        .lo = needed.front(),
        .hi = needed.back(),
        .median = stats::quantile_sorted(needed, 0.5),
        .stated = r.paper ? r.paper->agents : std::to_string(r.spreads.front().paper_agents)};
  }
  return score_spread_counts_text(counts, r.options.score, at_our_sd);
}

std::vector<doc::Block> score_spread_section(const StudyReport& r) {
  if (r.spreads.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::score_spread),
                 .id = "score-spread-section"};
  doc::append_lead_and_list(s.blocks, score_spread_intro(r), "score-spread-legend");
  s.blocks.push_back(
      doc::text_table("score-spread", score_spread_columns(r), score_spread_rows(r)));
  s.blocks.push_back(doc::Paragraph{score_spread_counts(r)});
  const bool flagged = std::any_of(r.spreads.begin(), r.spreads.end(), [](const SpreadCell& c) {
    return std::any_of(c.ours.begin(), c.ours.end(),
                       [](const auto& e) { return e && below_level(*e); });
  });
  if (flagged) {
    s.blocks.push_back(doc::Paragraph{spread_heavy_tail_text(stats::kBonettHeavyTailKurtosis,
                                                             stats::kBonettHeavyTailCoverageLow,
                                                             stats::kBonettHeavyTailCoverageHigh)});
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
