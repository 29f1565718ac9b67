#include "report/aggregates_section.h"

#include "report/section_vocabulary.h"
#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

namespace {

// "0.62 [0.59, 0.66]", or "-" when absent.
std::string ci_or_dash(const std::optional<stats::StatCi>& v) {
  return v ? fmt_ratio_ci(v->value, v->lo, v->hi) : "-";
}

}  // namespace

std::vector<doc::Block> aggregates_section(const StudyReport& r) {
  if (r.aggregates.algos.empty()) return {};
  const StudyAggregates& a = r.aggregates;
  doc::Section s{.title = section_heading_text(SectionHeading::aggregates),
                 .id = "aggregates-section"};
  s.blocks.push_back(doc::Paragraph{aggregates_normalisation_text()});
  doc::List anchors{.id = "aggregate-anchors"};
  for (std::size_t t = 0; t < a.envs.size(); ++t) {
    anchors.items.push_back(
        {aggregate_anchor_text(a.envs[t], a.random[t], random_source_text(a.random_source[t]),
                               a.one[t], one_source_text(a.one_source[t]))});
  }
  s.blocks.push_back(std::move(anchors));
  doc::append_lead_and_list(
      s.blocks, aggregates_method_text(a.gamma, r.options.bootstrap.confidence, a.resamples),
      "aggregates-legend");
  doc::Table t{.columns = aggregates_columns(), .id = "aggregates"};
  for (const AlgoAggregate& g : a.algos) {
    if (g.iqm) {
      t.rows.push_back({{algo_display_name(g.algo)},
                        {std::to_string(g.agents)},
                        {ci_or_dash(g.iqm)},
                        {ci_or_dash(g.mean)},
                        {ci_or_dash(g.median)},
                        {ci_or_dash(g.optimality_gap)}});
    } else {
      t.rows.push_back({{algo_display_name(g.algo)},
                        {"-"},
                        {aggregate_not_computed_text(aggregate_reason_text(g.reason))},
                        {"-"},
                        {"-"},
                        {"-"}});
    }
  }
  s.blocks.push_back(std::move(t));
  if (!a.pairs.empty()) {
    doc::List pairs{.id = "improvement"};
    for (const ImprovementPair& p : a.pairs) {
      pairs.items.push_back({improvement_text(p)});
    }
    s.blocks.push_back(std::move(pairs));
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
