// What produced each cell's finished agents, computed once by build_report for the report's
// provenance table (HTML), its "Store:" label and its notes on mixed cells: the distinct config
// hashes and numerics versions, the agents' seeds, their mean wall and CPU time, and the first
// agent of each configuration (whose resolved TOML the report shows).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/stored_results.h"

namespace codelevel::report {

// The provenance of one cell's finished agents.
struct CellProvenance {
  std::vector<std::string> config_hashes;       // distinct config hashes, sorted
  std::vector<std::string> numerics_versions;   // distinct numerics versions, sorted
  std::vector<std::int64_t> seeds;              // per finished agent, by replicate
  std::optional<double> mean_seconds;           // mean training wall time [s]; absent: no agent
  std::optional<double> mean_cpu_seconds;       // mean training thread CPU time [s] over the agents
                                                // with one; absent: none measured
  std::size_t cpu_agents = 0;                   // finished agents with a recorded CPU time
  std::vector<const AgentRun*> configurations;  // the first agent of each distinct config hash,
                                                // in agent order (owned by the StudyResults)
};

// The provenance of `cell`'s finished agents.
CellProvenance cell_provenance(const CellResults& cell);

// The distinct numerics versions of all of `cells`, sorted.
std::vector<std::string> numerics_versions(const std::vector<CellProvenance>& cells);

}  // namespace codelevel::report
