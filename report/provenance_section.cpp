#include "report/provenance_section.h"

#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "report/section_vocabulary.h"

namespace codelevel::report {

namespace {

// The values as "a, b", or "-" for none.
std::string joined(const std::vector<std::string>& values) {
  std::string out;
  for (const std::string& x : values) out += (out.empty() ? "" : ", ") + x;
  return out.empty() ? std::string("-") : out;
}

}  // namespace

std::vector<doc::Block> provenance_section(const StudyReport& r) {
  doc::Table t{.columns = provenance_columns(), .id = "cells"};
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    const CellResults& c = *r.summaries[i].cell;
    const CellProvenance& p = r.provenance[i];
    std::string seeds;
    for (const std::int64_t seed : p.seeds) {
      if (!seeds.empty()) seeds += ' ';
      seeds += std::to_string(seed);
    }
    if (p.seeds.size() > kMaxSeedsShown) {
      seeds = seeds_summary_text(p.seeds.size(), p.seeds.front(), p.seeds.back());
    }
    t.rows.push_back({{cell_string(c.key)},
                      {std::to_string(c.finished.size())},
                      {std::to_string(c.failed)},
                      {std::to_string(c.unfinished)},
                      {seeds.empty() ? "-" : seeds},
                      {joined(p.config_hashes)},
                      {joined(p.numerics_versions)},
                      {p.mean_seconds ? fmt::format("{:.1f}", *p.mean_seconds) : "-"},
                      {mean_cpu_time_text(p.mean_cpu_seconds, p.cpu_agents, c.finished.size())}});
  }
  doc::Section s{.title = section_heading_text(SectionHeading::provenance), .id = "provenance"};
  s.blocks.push_back(std::move(t));
  std::size_t configurations = 0;
  for (const CellProvenance& p : r.provenance) configurations += p.configurations.size();
  if (configurations > kMaxConfigurationsShown) {
    s.blocks.push_back(doc::Paragraph{configurations_omitted_text(configurations)});
    return {std::move(s)};
  }
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    for (const AgentRun* a : r.provenance[i].configurations) {
      s.blocks.push_back(
          doc::Details{configuration_summary_text(cell_string(r.summaries[i].cell->key),
                                                  a->config_hash, a->numerics_version),
                       {doc::Preformatted{a->config_toml}}});
    }
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
