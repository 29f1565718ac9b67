// The "Figure 1's registered claims" section of a report (report/ablation_claims.h): its intro, one
// line per claim, and how the claims are tested.
#pragma once

#include <string>
#include <vector>

#include "report/ablation_claims.h"
#include "report/document.h"

namespace codelevel::report {

// The legend under the claims: a lead, then the test and its family, the interval.
std::vector<std::string> ablation_claims_legend(const std::vector<AblationClaim>& claims);

// One line per tested claim: "<toggle> on <env>: <verdict, strong>. <numbers>."; one line for
// the untested claims of each task.
std::vector<doc::Text> ablation_claim_lines(const std::vector<AblationClaim>& claims);

// The section, or nothing if there are no claims.
std::vector<doc::Block> ablation_claims_section(const std::vector<AblationClaim>& claims);

}  // namespace codelevel::report
