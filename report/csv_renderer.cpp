#include "report/csv_renderer.h"

#include "report/text_format.h"

namespace codelevel::report {

std::string csv_cell(const doc::Cell& cell) {
  if (cell.number) return csv_field(fmt_exact(cell.number->value));
  return csv_field(cell.text.plain());
}

std::string render_csv(const doc::Table& table) {
  std::string out;
  for (std::size_t i = 0; i < table.columns.size(); ++i) {
    out += (i ? "," : "") + csv_field(table.columns[i]);
  }
  out += "\n";
  for (const std::vector<doc::Cell>& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + csv_cell(row[i]);
    out += "\n";
  }
  return out;
}

}  // namespace codelevel::report
