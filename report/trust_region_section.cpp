#include "report/trust_region_section.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "report/section_vocabulary.h"
#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::vector<std::string> trust_region_intro(const StudyReport& r) {
  return trust_region_intro_text(r.options.bootstrap.confidence, r.options.bootstrap.method);
}

const std::vector<std::string>& trust_region_columns() { return trust_region_columns_text(); }

std::vector<std::vector<std::string>> trust_region_rows(const StudyReport& r) {
  std::vector<std::vector<std::string>> rows;
  for (const TrustRegionCell& c : r.trust_region.cells) {
    const Cell& key = r.summaries[c.summary].cell->key;
    rows.push_back({algo_display_name(key.algo), key.env, c.batch, std::to_string(c.agents),
                    std::to_string(c.points),
                    ratio_share_text(agent_mean_text(c.ratio_share, "{:.2f}"), c.ratio_bound),
                    kl_share_text(agent_mean_text(c.kl_share, "{:.2f}"), c.kl_bound),
                    agent_mean_text(c.kl_third[0], "{:.3g}") + " / " +
                        agent_mean_text(c.kl_third[1], "{:.3g}") + " / " +
                        agent_mean_text(c.kl_third[2], "{:.3g}")});
  }
  return rows;
}

std::vector<doc::Block> trust_region_section(const StudyReport& r) {
  if (r.trust_region.cells.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::trust_region),
                 .id = "trust-region-section"};
  doc::append_lead_and_list(s.blocks, trust_region_intro(r), "trust-region-legend");
  s.blocks.push_back(doc::Paragraph{trust_region_claims_rule_text()});
  s.blocks.push_back(doc::text_table("trust-region", trust_region_columns(), trust_region_rows(r)));
  if (!r.trust_region.claims.empty()) {
    doc::List claims{.id = "trust-region-claims"};
    for (const TrustRegionClaim& c : r.trust_region.claims) {
      claims.items.push_back({doc::Text(claim_on_env_text(trust_region_claim_text(c.id), c.env)) +
                              doc::strong(resolution_text(c.status)) +
                              doc::Text(": " + trust_region_detail_text(c))});
    }
    s.blocks.push_back(std::move(claims));
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
