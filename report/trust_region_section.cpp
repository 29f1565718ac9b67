#include "report/trust_region_section.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "report/text_format.h"

namespace codelevel::report {

std::string trust_region_intro(const StudyReport& r) {
  return fmt::format(
      "From the stored trust-region diagnostics (measured every diagnostics_every iterations on "
      "the train batch and on a heldout batch of the same policy): per agent, the share of its "
      "measurements whose max ratio pi_new / pi_sample exceeds 1 + eps (eps: clip_eps of the "
      "task's PPO cells), the share whose mean KL(old || new) stays within delta (a TRPO-step "
      "cell's own max_kl; for a PPO-step cell, max_kl of the task's TRPO cell), and its mean KL "
      "over the first, middle and last third of its "
      "iterations; each cell: the mean over agents [{:g}% {} bootstrap CI over agents]. The "
      "paper's claims (section 5 and Figure 2, on Humanoid-v2, with appendix plots for the other "
      "tasks) are checked on the train batch of every task with diagnostics: a share claim holds "
      "when its CI lies above 1/2 (\"most measurements\"), a trend when the CI of the difference "
      "of thirds lies above 0; a CI on the other side reverses it.",
      r.options.bootstrap.confidence * 100.0, stats::ci_method_name(r.options.bootstrap.method));
}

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

std::vector<std::string> trust_region_claim_lines(const StudyReport& r, bool markdown) {
  std::vector<std::string> lines;
  const std::string b = markdown ? "**" : "";
  for (const TrustRegionClaim& c : r.trust_region.claims) {
    lines.push_back(c.claim + " on " + c.env + ": " + b + resolution_text(c.status) + b + ": " +
                    c.detail);
  }
  return lines;
}

std::string render_trust_region_markdown(const StudyReport& r) {
  if (r.trust_region.cells.empty()) return "";
  std::ostringstream o;
  o << "\n## Trust regions (paper Figure 2)\n\n"
    << trust_region_intro(r) << "\n\n"
    << md_table(trust_region_columns(), trust_region_rows(r));
  if (!r.trust_region.claims.empty()) {
    o << "\n";
    for (const std::string& line : trust_region_claim_lines(r, true)) o << "- " << line << "\n";
  }
  return o.str();
}

}  // namespace codelevel::report
