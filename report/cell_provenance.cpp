#include "report/cell_provenance.h"

#include <set>

namespace codelevel::report {

CellProvenance cell_provenance(const CellResults& cell) {
  CellProvenance p;
  std::set<std::string> hashes, versions;
  double seconds = 0.0, cpu = 0.0;  // [s]
  for (const AgentRun& a : cell.finished) {
    if (hashes.insert(a.config_hash).second) p.configurations.push_back(&a);
    versions.insert(a.numerics_version);
    p.seeds.push_back(a.seed);
    seconds += a.seconds;
    if (a.cpu_seconds) {
      cpu += *a.cpu_seconds;
      ++p.cpu_agents;
    }
  }
  if (p.cpu_agents > 0) p.mean_cpu_seconds = cpu / static_cast<double>(p.cpu_agents);
  p.config_hashes.assign(hashes.begin(), hashes.end());
  p.numerics_versions.assign(versions.begin(), versions.end());
  if (!cell.finished.empty()) p.mean_seconds = seconds / cell.finished.size();
  return p;
}

std::vector<std::string> numerics_versions(const std::vector<CellProvenance>& cells) {
  std::set<std::string> versions;
  for (const CellProvenance& c : cells) {
    versions.insert(c.numerics_versions.begin(), c.numerics_versions.end());
  }
  return {versions.begin(), versions.end()};
}

}  // namespace codelevel::report
