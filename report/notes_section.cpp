#include "report/notes_section.h"

#include "report/vocabulary.h"

namespace codelevel::report {

std::vector<doc::Block> notes_section(const StudyReport& r) {
  if (r.notes.empty()) return {};
  doc::List notes{.id = "notes"};
  for (const Note& n : r.notes) notes.items.push_back({note_text(n)});
  doc::Section s{.title = "Notes", .id = "notes-section"};
  s.blocks.push_back(std::move(notes));
  return {std::move(s)};
}

}  // namespace codelevel::report
