#include "report/ablation_claims_section.h"

#include <fmt/format.h>

#include "report/text_format.h"

namespace codelevel::report {
namespace {

std::string verdict_text(AblationOutcome o) {
  switch (o) {
    case AblationOutcome::holds:
      return "holds";
    case AblationOutcome::not_shown:
      return "not shown";
    case AblationOutcome::not_tested:
      return "not tested";
  }
  return "";
}

std::string fmt_p(double p) { return fmt::format("{:.3g}", p); }

// A confidence level as a percentage with one decimal place ("99.4%").
std::string fmt_level(double confidence) { return fmt::format("{:.1f}%", 100.0 * confidence); }

}  // namespace

std::string ablation_claims_intro(const std::vector<AblationClaim>& claims) {
  return fmt::format(
      "Registered in the study file before its agents were trained. Per task and optimization: "
      "the best-lr agents with it on minus those with it off. The test is Welch's, two-sided, "
      "Holm over all {} claims at {:g}. Each interval is Welch's at the level of its claim's "
      "Holm step, so it excludes 0 exactly when the claim holds. A bootstrap within cells of 2-3 "
      "agents was too narrow: its 95% intervals covered 0.76-0.92 in simulation.",
      claims.size(), kAblationClaimAlpha);
}

std::vector<doc::Text> ablation_claim_lines(const std::vector<AblationClaim>& claims) {
  std::vector<doc::Text> lines;
  for (const AblationClaim& c : claims) {
    doc::Text line = doc::Text(fmt::format("{} on {}: ", c.toggle.key, c.env)) +
                     doc::strong(verdict_text(c.outcome));
    line += ". ";
    if (c.outcome == AblationOutcome::not_tested) {
      line += fmt::format("{} of {} cells have 2 agents.", c.cells_ready, c.cells_expected);
    } else {
      line +=
          fmt::format("On minus off: {} [{}, {}] at {} ({} vs {} agents), Holm p = {}. ",
                      fmt_signed_int(c.effect), fmt_signed_int(c.ci.lo), fmt_signed_int(c.ci.hi),
                      fmt_level(c.ci_confidence), c.n_on, c.n_off, fmt_p(c.holm_p));
      line += fmt::format("The best combination has {} = {}.", c.toggle.key,
                          c.best_has_on ? c.toggle.on : c.toggle.off);
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<doc::Block> ablation_claims_section(const std::vector<AblationClaim>& claims) {
  if (claims.empty()) return {};
  doc::Section s{.title = "Figure 1's registered claims", .id = "ablation-claims-section"};
  s.blocks.push_back(doc::Paragraph{ablation_claims_intro(claims)});
  doc::List list{.id = "ablation-claims"};
  for (doc::Text& line : ablation_claim_lines(claims)) list.items.push_back({std::move(line)});
  s.blocks.push_back(std::move(list));
  return {std::move(s)};
}

}  // namespace codelevel::report
