#include "report/paper_claims_section.h"

#include "report/section_vocabulary.h"
#include "report/vocabulary.h"

namespace codelevel::report {

doc::Text claim_line(const ClaimCheck& c) {
  const std::string reason = claim_reason_text(c.reason);
  return doc::Text(claim_on_env_text(c.spec->text, c.env)) +
         doc::strong(resolution_text(c.status)) +
         doc::Text((reason.empty() ? "" : " (" + reason + ")") + ": " + claim_detail_text(c));
}

std::vector<doc::Block> paper_claims_section(const StudyReport& r) {
  if (r.claims.empty()) return {};
  doc::List claims{.id = "claims"};
  for (const ClaimCheck& c : r.claims) claims.items.push_back({claim_line(c)});
  doc::Section s{.title = section_heading_text(SectionHeading::claims), .id = "claims-section"};
  s.blocks.push_back(std::move(claims));
  return {std::move(s)};
}

}  // namespace codelevel::report
