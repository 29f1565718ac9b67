#include "report/figures_section.h"

#include "report/section_vocabulary.h"

namespace codelevel::report {

std::vector<doc::Block> figures_section(const FigureSet* figures) {
  if (figures == nullptr) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::figures), .id = "figures"};
  s.blocks.push_back(doc::Paragraph{figures->status, "figure-status"});
  if (!figures->figures.empty()) {
    // The data and scripts are kept beside each figure: what regenerates it by hand.
    const std::string& id = figures->figures.front().id;
    s.blocks.push_back(doc::Paragraph{figure_sources_text(id), "figure-sources"});
  }
  for (const Figure& f : figures->figures) {
    s.blocks.push_back(doc::Figure{f.id, f.title, f.caption, f.rendered, f.svg_path, f.legend});
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
