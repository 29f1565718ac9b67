#include "report/html_renderer.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "report/block_visit.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

const char* kStyle =
    R"(body{font-family:Helvetica,Arial,sans-serif;margin:2em;max-width:1400px;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:0.92em}
th,td{border-top:1px solid #bbb;border-bottom:1px solid #bbb;padding:4px 8px;text-align:center}
th:first-child,td:first-child{text-align:left}
thead th{border-bottom:2px solid #444;border-top:2px solid #444}
td.overlap{color:#1a7f37}td.higher{color:#0550ae}td.lower{color:#cf222e}td.unresolved{color:#6e7781}
li.regression{color:#cf222e}li.inconclusive{color:#9a6700}li.consistent{color:#1a7f37}
.reduced{background:#fff3cd;border:2px solid #d39e00;padding:0.6em 1em;font-weight:bold}
.missing{color:#cf222e}
pre{background:#f6f8fa;padding:0.6em;overflow-x:auto;font-size:0.85em}
figure{margin:1.5em 0}figcaption{font-size:0.9em;color:#444;max-width:1100px}
figure svg{max-width:100%;height:auto}
)";

// The SVG element of the file at `path` ("" if it cannot be read or holds none).
std::string inline_svg(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const std::size_t start = text.find("<svg");
  return start == std::string::npos ? "" : text.substr(start);
}

// ' id="x"' and ' class="y"' for the non-empty ones.
std::string attributes(const std::string& id, const std::string& css_class) {
  std::string out;
  if (!id.empty()) out += " id=\"" + html_escape(id) + "\"";
  if (!css_class.empty()) out += " class=\"" + html_escape(css_class) + "\"";
  return out;
}

void render_blocks(const std::vector<doc::Block>& blocks, std::string& out);

void render_item(const doc::ListItem& item, std::string& out) {
  out += "<li" + attributes("", item.css_class) + ">" + html_text(item.text);
  if (!item.items.empty()) {
    out += "\n<ul>\n";
    for (const doc::ListItem& child : item.items) render_item(child, out);
    out += "</ul>";
  }
  for (const doc::Paragraph& p : item.paragraphs) {
    out += "\n<p" + attributes(p.id, p.css_class) + ">" + html_text(p.text) + "</p>";
  }
  out += "</li>\n";
}

struct BlockRenderer {
  std::string& out;

  void operator()(const doc::Paragraph& p) const {
    out += "<p" + attributes(p.id, p.css_class) + ">" + html_text(p.text) + "</p>\n";
  }

  void operator()(const doc::List& l) const {
    out += "<ul" + attributes(l.id, l.css_class) + ">\n";
    for (const doc::ListItem& item : l.items) render_item(item, out);
    out += "</ul>\n";
  }

  void operator()(const doc::Table& t) const {
    out += "<table" + attributes(t.id, "") + ">\n<thead><tr>";
    for (const std::string& c : t.columns) out += "<th>" + html_escape(c) + "</th>";
    out += "</tr></thead>\n<tbody>\n";
    for (const std::vector<doc::Cell>& row : t.rows) {
      out += "<tr>";
      for (const doc::Cell& c : row) {
        out += "<td" + attributes("", c.css_class);
        if (!c.data_cell.empty()) out += " data-cell=\"" + html_escape(c.data_cell) + "\"";
        out += ">" + html_text(doc::cell_text(c)) + "</td>";
      }
      out += "</tr>\n";
    }
    out += "</tbody>\n</table>\n";
  }

  void operator()(const doc::Figure& f) const {
    out += "<figure id=\"fig-" + html_escape(f.id) + "\">\n";
    const std::string svg = f.rendered ? inline_svg(f.svg_path) : "";
    if (svg.empty()) {
      out += "<p class=\"missing\">(not rendered: see figures/" + html_escape(f.id) + ".gp)</p>\n";
    } else {
      out += svg + "\n";
    }
    out += "<figcaption><b>" + html_escape(f.title) + ".</b> " + html_escape(f.caption);
    if (!f.legend.empty()) {
      out += "\n<ul>\n";
      for (const std::string& line : f.legend) out += "<li>" + html_escape(line) + "</li>\n";
      out += "</ul>\n";
    }
    out += "</figcaption>\n</figure>\n";
  }

  void operator()(const doc::Preformatted& p) const {
    out += "<pre>" + html_escape(p.text) + "</pre>\n";
  }

  void operator()(const doc::Details& d) const {
    out += "<details><summary>" + html_escape(d.summary) + "</summary>\n";
    render_blocks(d.blocks, out);
    out += "</details>\n";
  }

  void operator()(const doc::Section& s) const {
    const std::string h = "h" + std::to_string(s.level);
    out += "<" + h + attributes(s.id, "") + ">" + html_escape(s.title) + "</" + h + ">\n";
    render_blocks(s.blocks, out);
  }
};

void render_blocks(const std::vector<doc::Block>& blocks, std::string& out) {
  visit_blocks<BlockRenderer>(blocks, out, "");
}

}  // namespace

std::string html_text(const doc::Text& text) {
  std::string out;
  for (const doc::Span& s : text.spans) {
    std::string words = html_escape(s.text);
    if (s.style == doc::Style::strong) words = "<b>" + words + "</b>";
    if (s.style == doc::Style::code) words = "<code>" + words + "</code>";
    out += s.href.empty() ? words : "<a href=\"" + html_escape(s.href) + "\">" + words + "</a>";
  }
  return out;
}

std::string render_html(const doc::Document& document) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
      html_escape(document.title) + "</title>\n<style>\n" + kStyle +
      "</style>\n</head>\n<body>\n<h1 id=\"title\">" + html_escape(document.title) + "</h1>\n";
  render_blocks(document.blocks, out);
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace codelevel::report
