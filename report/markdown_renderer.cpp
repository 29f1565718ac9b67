#include "report/markdown_renderer.h"

#include <string>
#include <vector>

#include "report/block_visit.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

void render_blocks(const std::vector<doc::Block>& blocks, std::string& out);

void render_item(const doc::ListItem& item, const std::string& indent, std::string& out) {
  out += indent + "- " + md_cell(markdown_text(item.text)) + "\n";
  for (const doc::ListItem& child : item.items) render_item(child, indent + "  ", out);
  for (const doc::Paragraph& p : item.paragraphs) {
    out += "\n" + indent + "  " + md_cell(markdown_text(p.text)) + "\n";
  }
}

struct BlockRenderer {
  std::string& out;

  void operator()(const doc::Paragraph& p) const { out += markdown_text(p.text) + "\n"; }

  void operator()(const doc::List& l) const {
    for (std::size_t i = 0; i < l.items.size(); ++i) {
      if (l.loose && i > 0) out += "\n";
      render_item(l.items[i], "", out);
    }
  }

  void operator()(const doc::Table& t) const {
    std::vector<std::vector<std::string>> rows;
    rows.reserve(t.rows.size());
    for (const std::vector<doc::Cell>& row : t.rows) {
      std::vector<std::string> texts;
      texts.reserve(row.size());
      for (const doc::Cell& c : row) texts.push_back(markdown_text(doc::cell_text(c)));
      rows.push_back(std::move(texts));
    }
    out += md_table(t.columns, rows);
  }

  void operator()(const doc::Figure& f) const {
    out += "**" + f.title + ".** " + f.caption + "\n\n";
    for (const std::string& line : f.legend) out += "- " + line + "\n";
    if (!f.legend.empty()) out += "\n";
    out += f.rendered ? "![" + f.title + "](figures/" + f.id + ".svg)\n"
                      : "(not rendered: see figures/" + f.id + ".gp)\n";
  }

  void operator()(const doc::Preformatted& p) const {
    out += "```\n" + p.text + (p.text.empty() || p.text.back() == '\n' ? "" : "\n") + "```\n";
  }

  void operator()(const doc::Details& d) const {
    out += "<details><summary>" + d.summary + "</summary>\n";
    render_blocks(d.blocks, out);
    out += "\n</details>\n";
  }

  void operator()(const doc::Section& s) const {
    out += std::string(static_cast<std::size_t>(s.level), '#') + " " + s.title + "\n";
    render_blocks(s.blocks, out);
  }
};

void render_blocks(const std::vector<doc::Block>& blocks, std::string& out) {
  visit_blocks<BlockRenderer>(blocks, out, "\n");
}

}  // namespace

std::string markdown_text(const doc::Text& text) {
  std::string out;
  for (const doc::Span& s : text.spans) {
    std::string words = s.text;
    if (s.style == doc::Style::strong) words = "**" + words + "**";
    if (s.style == doc::Style::code) words = "`" + words + "`";
    out += s.href.empty() ? words : "[" + words + "](" + s.href + ")";
  }
  return out;
}

std::string render_markdown(const std::vector<doc::Block>& blocks) {
  std::string out;
  render_blocks(blocks, out);
  return out;
}

std::string render_markdown(const doc::Document& document) {
  std::string out = "# " + document.title + "\n";
  render_blocks(document.blocks, out);
  return out;
}

}  // namespace codelevel::report
