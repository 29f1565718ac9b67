#include "report/check_section.h"

#include "report/section_vocabulary.h"
#include "report/table_render.h"

namespace codelevel::report {

namespace {

// A check item as a list item: its statement with its facts nested under it.
doc::ListItem list_item(const CheckItem& c, std::string css_class = "") {
  doc::ListItem item{.text = c.statement, .css_class = std::move(css_class)};
  for (const std::string& fact : c.facts) item.items.push_back({fact});
  return item;
}

}  // namespace

std::vector<doc::Block> check_sections(const StudyReport& r) {
  std::vector<doc::Block> out;
  for (const RegressionCheck* c : r.checks()) {
    const bool paper = r.paper_check && c == &*r.paper_check;
    doc::Section s{.title = section_heading_text(paper ? SectionHeading::check_paper
                                                       : SectionHeading::check_reference),
                   .id = paper ? "check-paper-section" : "check-reference-section"};
    doc::List header{.css_class = "check"};
    for (const CheckItem& item : check_header_items(*c)) header.items.push_back(list_item(item));
    doc::List cells{.id = paper ? "check-paper" : "check-reference", .css_class = "check"};
    for (const CellCheck& cell : c->cells) {
      cells.items.push_back(list_item(check_cell_item(*c, cell), check_outcome_id(cell.outcome)));
    }
    if (const std::optional<CheckItem> all = check_omnibus_item(*c)) {
      cells.items.push_back(list_item(*all, check_outcome_id(c->omnibus->outcome)));
    }
    s.blocks.push_back(std::move(header));
    s.blocks.push_back(std::move(cells));
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace codelevel::report
