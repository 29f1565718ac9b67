// Reading `codelevel export-scores` output in the coverage benchmark: a CSV line's fields and the
// grid values of an algorithm label, and the rows of a scores file. Shared by the attribution and
// ablation simulations.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace codelevel::bench {

// The fields of one CSV line (RFC 4180 quotes, no embedded newlines).
std::vector<std::string> csv_fields(const std::string& line);

// Calls `row` with the 6 fields of each row of the export-scores CSV file `path` (header
// skipped), in file order; throws InputError on a file it cannot open or a row of another width.
void for_each_score_row(const std::string& path,
                        const std::function<void(const std::vector<std::string>&)>& row);

// "key=value" pairs of an algorithm label "ppo [k1=v1, k2=v2]" (empty without brackets).
std::map<std::string, std::string> label_values(const std::string& label);

}  // namespace codelevel::bench
