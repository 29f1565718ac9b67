#include "report/hypotheses_section.h"

#include <fmt/format.h>

#include "report/registered_hypotheses_section.h"
#include "report/section_vocabulary.h"

namespace codelevel::report {

std::vector<doc::Block> hypotheses_section(const StudyReport& r) {
  if (r.hypotheses.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::hypotheses), .id = "hypotheses"};
  s.blocks = hypotheses_intro(r);
  for (const HypothesisResult& h : r.hypotheses) {
    doc::ListItem heading = hypothesis_heading(h);
    s.blocks.push_back(doc::Paragraph{std::move(heading.text)});
    s.blocks.push_back(doc::List{.items = std::move(heading.items)});
    s.blocks.push_back(doc::text_table(fmt::format("hypothesis-{}", h.declaration.id),
                                       hypothesis_columns(h), hypothesis_rows(h)));
    s.blocks.push_back(doc::List{.items = {hypothesis_verdict(h)}});
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
