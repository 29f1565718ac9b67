// Reading `codelevel export-scores` output in the coverage benchmark: a CSV line's fields and the
// grid values of an algorithm label. Shared by the attribution and ablation simulations.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace codelevel::bench {

// The fields of one CSV line (RFC 4180 quotes, no embedded newlines).
std::vector<std::string> csv_fields(const std::string& line);

// "key=value" pairs of an algorithm label "ppo [k1=v1, k2=v2]" (empty without brackets).
std::map<std::string, std::string> label_values(const std::string& label);

}  // namespace codelevel::bench
