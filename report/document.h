// A report as a typed document: sections of paragraphs, lists, tables, figures and collapsed
// details, with inline text runs (plain, strong, code, link). Section builders make one
// (report/report_document.h); renderers format one (report/markdown_renderer.h,
// report/html_renderer.h, report/latex_renderer.h, report/csv_renderer.h) and know no section. The
// ids and classes are hints for HTML (anchors, colours) that the Markdown renderer ignores.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace codelevel::report::doc {

// How a run of inline text is set.
enum class Style {
  plain,   // as is
  strong,  // bold
  code,    // monospace
};

// One run of inline text with one style, optionally a link.
struct Span {
  std::string text;            // the words (not escaped)
  Style style = Style::plain;  // how they are set
  std::string href;            // link target relative to the report ("" for no link)
};

// Inline text: a sequence of runs.
struct Text {
  std::vector<Span> spans;  // in reading order

  Text() = default;
  // Plain text.
  Text(std::string plain) { spans.push_back({std::move(plain)}); }  // NOLINT: implicit on purpose
  // Plain text.
  Text(const char* plain) : Text(std::string(plain)) {}  // NOLINT: implicit on purpose
  // Appends a plain run.
  Text& operator+=(std::string plain);
  // Appends a plain run.
  Text& operator+=(const char* plain) { return *this += std::string(plain); }
  // Appends the runs of `other`.
  Text& operator+=(const Text& other);
  // The words without styles.
  std::string plain() const;
  // True if there are no words.
  bool empty() const;
};

// Bold text.
Text strong(std::string text);
// Monospace text.
Text code(std::string text);
// A link with plain words.
Text link(std::string text, std::string href);
// The concatenation of two texts.
Text operator+(Text a, const Text& b);

// A paragraph.
struct Paragraph {
  Text text;              // its words
  std::string id;         // HTML id ("" none)
  std::string css_class;  // HTML class ("" none)
};

// One item of a list, with its nested items and paragraphs that continue it.
struct ListItem {
  Text text;                          // the item's words
  std::string css_class;              // HTML class ("" none)
  std::vector<ListItem> items;        // nested list (empty: none)
  std::vector<Paragraph> paragraphs;  // paragraphs after the nested list
};

// A bulleted list.
struct List {
  std::vector<ListItem> items;  // in order
  std::string id;               // HTML id ("" none)
  std::string css_class;        // HTML class ("" none)
  bool loose = false;           // items separated by blank lines (Markdown)
};

// How the report prints a typed number (report/text_format.h); CSV writes it unrounded.
enum class NumberFormat {
  integer,         // rounded to an integer, as the paper prints scores ("3292"; "-" for NaN)
  signed_integer,  // a signed difference rounded to an integer ("+9")
  percent,         // a fraction as a signed percentage with one decimal ("+0.3%")
  sig3,            // 3 significant digits (p values, ratios)
  exact,           // the shortest text that reads back to the same double ("" for NaN)
};

// A number a cell shows: its full-precision value and how the report rounds it.
struct Number {
  double value = 0.0;                         // in the unit its column names (NaN: none)
  NumberFormat format = NumberFormat::exact;  // printed precision in Markdown, HTML and LaTeX
};

// One table cell.
struct Cell {
  Text text;                     // its words; with `number` and no words, the number as formatted
  std::string css_class;         // HTML class ("" none)
  std::string data_cell;         // HTML data-cell attribute: the study cell it shows ("" none)
  std::optional<Number> number;  // the value the words round, for CSV (none: words only)
};

// A cell that shows `value` in `format` (CSV: unrounded).
Cell number_cell(double value, NumberFormat format = NumberFormat::exact);

// A number as the report prints it in `format` (fmt_int, fmt_signed_int, fmt_percent, ...).
std::string format_number(const Number& number);

// The words a renderer shows for `cell`: its text, or its number formatted if it has no text.
Text cell_text(const Cell& cell);

// A table with one header row.
struct Table {
  std::vector<std::string> columns;     // header texts
  std::vector<std::vector<Cell>> rows;  // each row one Cell per column
  std::string id;                       // HTML id ("" none)
};

// A figure: a rendered SVG with its title and caption, or a pointer to its script.
struct Figure {
  std::string id;                     // file stem in figures/
  std::string title;                  // one line
  std::string caption;                // what is plotted
  bool rendered = false;              // the SVG exists
  std::string svg_path;               // path of the SVG on disk, for inlining (HTML)
  std::vector<std::string> legend{};  // after the caption, one line per mark or panel
};

// Preformatted text (configurations).
struct Preformatted {
  std::string text;  // shown verbatim
};

struct Block;

// A titled group of blocks, collapsed until opened.
struct Details {
  std::string summary;        // the one line shown collapsed
  std::vector<Block> blocks;  // shown when opened
};

// A titled section with its blocks (nested sections among them).
struct Section {
  std::string title;          // heading text
  std::string id;             // HTML id ("" none)
  int level = 2;              // heading level: 2 section, 3 subsection
  std::vector<Block> blocks;  // in order
};

// Any block of a document.
struct Block : std::variant<Paragraph, List, Table, Figure, Preformatted, Details, Section> {
  using variant::variant;
};

// A table of plain texts.
Table text_table(std::string id, std::vector<std::string> columns,
                 const std::vector<std::vector<std::string>>& rows);

// Appends `lines` to `blocks` as a lead paragraph (the first line, id `lead_id`) and a list of the
// others (id `list_id`): how a section says what its table shows, one line per term, to be scanned.
void append_lead_and_list(std::vector<Block>& blocks, const std::vector<std::string>& lines,
                          std::string list_id, std::string lead_id = "");

// A whole document: a title and its blocks (front matter, then sections).
struct Document {
  std::string title;          // the level-1 heading
  std::vector<Block> blocks;  // in order
};

}  // namespace codelevel::report::doc
