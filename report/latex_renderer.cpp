#include "report/latex_renderer.h"

#include <string>
#include <vector>

#include "report/block_visit.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

void render_blocks(const std::vector<doc::Block>& blocks, std::string& out);

void render_items(const std::vector<doc::ListItem>& items, std::string& out) {
  out += "\\begin{itemize}\n";
  for (const doc::ListItem& item : items) {
    out += "\\item " + latex_text(item.text) + "\n";
    if (!item.items.empty()) render_items(item.items, out);
    for (const doc::Paragraph& p : item.paragraphs) out += "\n" + latex_text(p.text) + "\n";
  }
  out += "\\end{itemize}\n";
}

struct BlockRenderer {
  std::string& out;

  void operator()(const doc::Paragraph& p) const { out += latex_text(p.text) + "\n"; }

  void operator()(const doc::List& l) const { render_items(l.items, out); }

  void operator()(const doc::Table& t) const {
    out += "\\begin{center}\n\\resizebox{\\linewidth}{!}{%\n\\begin{tabular}{@{}l" +
           std::string(t.columns.size() > 0 ? t.columns.size() - 1 : 0, 'c') + "@{}}\n\\toprule\n";
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
      out += (i ? " & " : "") + tex_escape(t.columns[i]);
    }
    out += " \\\\\n\\midrule\n";
    for (const std::vector<doc::Cell>& row : t.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) {
        out += (i ? " & " : "") + latex_text(doc::cell_text(row[i]));
      }
      out += " \\\\\n";
    }
    out += "\\bottomrule\n\\end{tabular}}\n\\end{center}\n";
  }

  void operator()(const doc::Figure& f) const {
    out += "\\begin{figure}[htbp]\n\\centering\n";
    if (f.rendered) {
      out += "\\includegraphics[width=\\linewidth]{figures/" + f.id + ".pdf}\n";
    } else {
      out += "\\fbox{not rendered: see figures/" + tex_escape(f.id) + ".gp}\n";
    }
    std::string legend;
    for (const std::string& line : f.legend) legend += " " + tex_escape(line);
    out += "\\caption{\\textbf{" + tex_escape(f.title) + ".} " + tex_escape(f.caption) + legend +
           "}\n\\end{figure}\n";
  }

  void operator()(const doc::Preformatted& p) const {
    out += "\\begin{verbatim}\n" + p.text + (p.text.empty() || p.text.back() == '\n' ? "" : "\n") +
           "\\end{verbatim}\n";
  }

  void operator()(const doc::Details& d) const {
    out += "\\paragraph{" + tex_escape(d.summary) + "}\n";
    render_blocks(d.blocks, out);
  }

  void operator()(const doc::Section& s) const {
    out +=
        std::string(s.level <= 2 ? "\\section*{" : "\\subsection*{") + tex_escape(s.title) + "}\n";
    render_blocks(s.blocks, out);
  }
};

void render_blocks(const std::vector<doc::Block>& blocks, std::string& out) {
  visit_blocks<BlockRenderer>(blocks, out, "\n");
}

}  // namespace

std::string latex_text(const doc::Text& text) {
  std::string out;
  for (const doc::Span& s : text.spans) {
    std::string words;
    // A line may break after '/' and '_', so paths and ids never run into the margin.
    for (const char c : tex_escape(s.text)) {
      words += c;
      if (c == '/' || c == '_') words += "\\allowbreak{}";
    }
    if (s.style == doc::Style::strong) words = "\\textbf{" + words + "}";
    if (s.style == doc::Style::code) words = "\\texttt{" + words + "}";
    out += s.href.empty() ? words : "\\href{" + tex_escape(s.href) + "}{" + words + "}";
  }
  return out;
}

std::string render_latex(const doc::Document& document) {
  std::string out =
      "% codelevel report; compile with pdflatex (packages: booktabs, graphicx, hyperref)\n"
      "\\documentclass[10pt]{article}\n\\usepackage[utf8]{inputenc}\n\\usepackage[T1]{fontenc}\n"
      "\\usepackage[margin=2cm]{geometry}\n\\usepackage{booktabs}\n\\usepackage{graphicx}\n"
      "\\usepackage{hyperref}\n"
      "\\DeclareUnicodeCharacter{2212}{\\ensuremath{-}}\n"
      "\\DeclareUnicodeCharacter{03B5}{\\ensuremath{\\varepsilon}}\n"
      "\\DeclareUnicodeCharacter{03B4}{\\ensuremath{\\delta}}\n"
      "\\DeclareUnicodeCharacter{03C4}{\\ensuremath{\\tau}}\n"
      "\\DeclareUnicodeCharacter{2016}{\\ensuremath{\\|}}\n"
      "\\DeclareUnicodeCharacter{2264}{\\ensuremath{\\leq}}\n"
      "\\DeclareUnicodeCharacter{2265}{\\ensuremath{\\geq}}\n"
      "\\DeclareUnicodeCharacter{2192}{\\ensuremath{\\rightarrow}}\n"
      "\\begin{document}\n\\sloppy\n\\section*{" +
      tex_escape(document.title) + "}\n";
  render_blocks(document.blocks, out);
  out += "\\end{document}\n";
  return out;
}

}  // namespace codelevel::report
