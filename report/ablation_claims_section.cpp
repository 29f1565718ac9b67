#include "report/ablation_claims_section.h"

#include "report/section_vocabulary.h"

namespace codelevel::report {

std::vector<std::string> ablation_claims_legend(const std::vector<AblationClaim>& claims) {
  return ablation_claims_legend_text(claims.size(), kAblationClaimAlpha);
}

std::vector<doc::Text> ablation_claim_lines(const std::vector<AblationClaim>& claims) {
  std::vector<doc::Text> lines;
  for (std::size_t i = 0; i < claims.size();) {
    if (claims[i].outcome != AblationOutcome::not_tested) {
      lines.push_back(ablation_claim_text(claims[i++]));
      continue;
    }
    // The task's consecutive untested claims (all of its claims: a task is tested or not).
    const std::string& env = claims[i].env;
    std::vector<const AblationClaim*> untested;
    for (; i < claims.size() && claims[i].outcome == AblationOutcome::not_tested &&
           claims[i].env == env;
         ++i) {
      untested.push_back(&claims[i]);
    }
    lines.push_back(ablation_untested_claims_text(untested));
  }
  return lines;
}

std::vector<doc::Block> ablation_claims_section(const std::vector<AblationClaim>& claims) {
  if (claims.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::ablation_claims),
                 .id = "ablation-claims-section"};
  s.blocks.push_back(doc::Paragraph{ablation_claims_intro_text()});
  doc::List list{.id = "ablation-claims"};
  for (doc::Text& line : ablation_claim_lines(claims)) list.items.push_back({std::move(line)});
  s.blocks.push_back(std::move(list));
  doc::append_lead_and_list(s.blocks, ablation_claims_legend(claims), "ablation-claims-legend");
  return {std::move(s)};
}

}  // namespace codelevel::report
