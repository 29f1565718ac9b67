#include "report/document.h"

#include "report/text_format.h"

namespace codelevel::report::doc {

Text& Text::operator+=(std::string plain) {
  if (!spans.empty() && spans.back().style == Style::plain && spans.back().href.empty()) {
    spans.back().text += plain;
  } else {
    spans.push_back({std::move(plain)});
  }
  return *this;
}

Text& Text::operator+=(const Text& other) {
  for (const Span& s : other.spans) {
    if (s.style == Style::plain && s.href.empty()) {
      *this += s.text;
    } else {
      spans.push_back(s);
    }
  }
  return *this;
}

std::string Text::plain() const {
  std::string out;
  for (const Span& s : spans) out += s.text;
  return out;
}

bool Text::empty() const {
  for (const Span& s : spans) {
    if (!s.text.empty()) return false;
  }
  return true;
}

Text strong(std::string text) {
  Text t;
  t.spans.push_back({std::move(text), Style::strong});
  return t;
}

Text code(std::string text) {
  Text t;
  t.spans.push_back({std::move(text), Style::code});
  return t;
}

Text link(std::string text, std::string href) {
  Text t;
  t.spans.push_back({std::move(text), Style::plain, std::move(href)});
  return t;
}

Text operator+(Text a, const Text& b) {
  a += b;
  return a;
}

Cell number_cell(double value, NumberFormat format) {
  Cell c;
  c.number = Number{value, format};
  return c;
}

std::string format_number(const Number& number) {
  switch (number.format) {
    case NumberFormat::integer:
      return fmt_int(number.value);
    case NumberFormat::signed_integer:
      return fmt_signed_int(number.value);
    case NumberFormat::percent:
      return fmt_percent(number.value);
    case NumberFormat::sig3:
      return fmt_sig3(number.value);
    case NumberFormat::exact:
      return fmt_exact(number.value);
  }
  return fmt_exact(number.value);
}

Text cell_text(const Cell& cell) {
  if (!cell.text.empty() || !cell.number) return cell.text;
  return Text(format_number(*cell.number));
}

Table text_table(std::string id, std::vector<std::string> columns,
                 const std::vector<std::vector<std::string>>& rows) {
  Table t{.columns = std::move(columns), .id = std::move(id)};
  t.rows.reserve(rows.size());
  for (const std::vector<std::string>& row : rows) {
    std::vector<Cell> cells;
    cells.reserve(row.size());
    for (const std::string& text : row) cells.push_back({text});
    t.rows.push_back(std::move(cells));
  }
  return t;
}

void append_lead_and_list(std::vector<Block>& blocks, const std::vector<std::string>& lines,
                          std::string list_id, std::string lead_id) {
  if (lines.empty()) return;
  blocks.push_back(Paragraph{lines.front(), std::move(lead_id)});
  if (lines.size() == 1) return;
  List list{.id = std::move(list_id)};
  for (std::size_t i = 1; i < lines.size(); ++i) list.items.push_back({lines[i]});
  blocks.push_back(std::move(list));
}

}  // namespace codelevel::report::doc
