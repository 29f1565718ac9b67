#include "report/foreign_standing_section.h"

#include <fmt/format.h>

#include "report/section_vocabulary.h"

namespace codelevel::report {

std::vector<doc::Block> foreign_standing_section(const StudyReport& r) {
  if (r.foreign_standings.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::foreign_standing),
                 .id = "foreign-standing"};
  s.blocks.push_back(doc::Paragraph{foreign_standing_intro()});
  doc::Table t{.columns = foreign_standing_columns(r.options.score),
               .id = "foreign-standing-table"};
  for (const ForeignStanding& f : r.foreign_standings) {
    t.rows.push_back(
        {{f.cell},
         {f.run_id},
         {fmt::format("{:.0f}", f.score)},
         {fmt::format("{:.1f}", f.percentile)},
         {foreign_rank_counts_text(f.below, f.equal, f.reference_agents - f.below - f.equal,
                                   f.reference_agents)}});
  }
  s.blocks.push_back(std::move(t));
  return {std::move(s)};
}

}  // namespace codelevel::report
