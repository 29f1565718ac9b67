#include "report/trust_region_section.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::string trust_region_intro(const StudyReport& r) {
  return fmt::format(
      "The stored trust-region diagnostics are measured every diagnostics_every iterations, on "
      "the train batch and on a heldout batch of the same policy. Per agent, the table has three "
      "measures. The first is the share of its measurements whose max ratio pi_new / pi_sample "
      "exceeds 1 + eps (eps: clip_eps of the task's PPO cells). The second is the share whose "
      "mean KL(old || new) stays within delta. Delta is a TRPO-step cell's own max_kl; for a "
      "PPO-step cell, it is max_kl of the task's TRPO cell. The third is its mean KL over the "
      "first, middle and last third of its iterations. Each cell shows the mean over agents "
      "[{:g}% CI over agents: Wilson score interval with the agents as trials for the two shares, "
      "{} bootstrap for the KL thirds].",
      r.options.bootstrap.confidence * 100.0, stats::ci_method_name(r.options.bootstrap.method));
}

namespace {

// The paragraph on how the paper's claims are decided.
std::string trust_region_claims_rule() {
  return "The paper's claims (section 5 and Figure 2, on Humanoid-v2, with appendix plots for the "
         "other tasks) are checked on the train batch of every task with diagnostics. A share "
         "claim holds when its CI lies above 1/2 (\"most measurements\"). A trend holds when the "
         "CI of the difference of thirds lies above 0. A CI on the other side reverses the claim.";
}

}  // namespace

const std::vector<std::string>& trust_region_columns() {
  static const std::vector<std::string> columns = {"Cell",
                                                   "Task",
                                                   "batch",
                                                   "agents",
                                                   "measurements",
                                                   "max ratio > 1 + eps: share",
                                                   "mean KL <= delta: share",
                                                   "mean KL: first / middle / last third"};
  return columns;
}

std::vector<std::vector<std::string>> trust_region_rows(const StudyReport& r) {
  std::vector<std::vector<std::string>> rows;
  for (const TrustRegionCell& c : r.trust_region.cells) {
    const Cell& key = r.summaries[c.summary].cell->key;
    rows.push_back(
        {algo_display_name(key.algo), key.env, c.batch, std::to_string(c.agents),
         std::to_string(c.points),
         fmt::format("{} (1 + eps = {:g})", agent_mean_text(c.ratio_share, "{:.2f}"),
                     c.ratio_bound),
         std::isnan(c.kl_bound)
             ? "- (no TRPO cell)"
             : fmt::format("{} (delta = {:g})", agent_mean_text(c.kl_share, "{:.2f}"), c.kl_bound),
         agent_mean_text(c.kl_third[0], "{:.3g}") + " / " +
             agent_mean_text(c.kl_third[1], "{:.3g}") + " / " +
             agent_mean_text(c.kl_third[2], "{:.3g}")});
  }
  return rows;
}

std::vector<doc::Block> trust_region_section(const StudyReport& r) {
  if (r.trust_region.cells.empty()) return {};
  doc::Section s{.title = "Trust regions (paper Figure 2)", .id = "trust-region-section"};
  s.blocks.push_back(doc::Paragraph{trust_region_intro(r)});
  s.blocks.push_back(doc::Paragraph{trust_region_claims_rule()});
  s.blocks.push_back(doc::text_table("trust-region", trust_region_columns(), trust_region_rows(r)));
  if (!r.trust_region.claims.empty()) {
    doc::List claims{.id = "trust-region-claims"};
    for (const TrustRegionClaim& c : r.trust_region.claims) {
      claims.items.push_back({doc::Text(trust_region_claim_text(c.id) + " on " + c.env + ": ") +
                              doc::strong(resolution_text(c.status)) +
                              doc::Text(": " + trust_region_detail_text(c))});
    }
    s.blocks.push_back(std::move(claims));
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
