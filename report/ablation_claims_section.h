// The "Figure 1's registered claims" section of a report (report/ablation_claims.h): its intro and
// one line per claim, shared by the Markdown and HTML renderers.
#pragma once

#include <string>
#include <vector>

#include "report/ablation_claims.h"

namespace codelevel::report {

// The paragraph above the claims: what is compared, the interval, the test and its family.
std::string ablation_claims_intro(const std::vector<AblationClaim>& claims);

// One line per claim: "<toggle> on <env>: **<verdict>**. <numbers>." (bold in Markdown only).
std::vector<std::string> ablation_claim_lines(const std::vector<AblationClaim>& claims,
                                              bool markdown);

// The section in Markdown, or "" if there are no claims.
std::string render_ablation_claims_markdown(const std::vector<AblationClaim>& claims);

}  // namespace codelevel::report
