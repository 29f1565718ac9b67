#include "report/ablation_claims_section.h"

#include "report/section_vocabulary.h"

namespace codelevel::report {

std::string ablation_claims_intro(const std::vector<AblationClaim>& claims) {
  return ablation_claims_intro_text(claims.size(), kAblationClaimAlpha);
}

std::vector<doc::Text> ablation_claim_lines(const std::vector<AblationClaim>& claims) {
  std::vector<doc::Text> lines;
  for (const AblationClaim& c : claims) lines.push_back(ablation_claim_text(c));
  return lines;
}

std::vector<doc::Block> ablation_claims_section(const std::vector<AblationClaim>& claims) {
  if (claims.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::ablation_claims),
                 .id = "ablation-claims-section"};
  s.blocks.push_back(doc::Paragraph{ablation_claims_intro(claims)});
  doc::List list{.id = "ablation-claims"};
  for (doc::Text& line : ablation_claim_lines(claims)) list.items.push_back({std::move(line)});
  s.blocks.push_back(std::move(list));
  return {std::move(s)};
}

}  // namespace codelevel::report
