// The Markdown and HTML renderers of a document (report/markdown_renderer.h,
// report/html_renderer.h): exact output on a small document, and the same words in both formats
// for a small document and for a whole report built from a synthetic store.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "fixtures.h"
#include "report/document.h"
#include "report/html_renderer.h"
#include "report/latex_renderer.h"
#include "report/markdown_renderer.h"
#include "report/report_document.h"
#include "report/study_report.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

// A document with one of every block kind.
doc::Document sample() {
  doc::Document d{"Title", {}};
  d.blocks.push_back(doc::Paragraph{doc::Text("A ") + doc::strong("bold") + doc::Text(" word.")});
  doc::Section s{.title = "Section", .id = "sec"};
  s.blocks.push_back(doc::Paragraph{"Intro with a | pipe."});
  doc::List tight{.id = "tight"};
  tight.items.push_back({"one"});
  tight.items.push_back({"two", "", {{"two a"}, {"two b"}}, {}});
  s.blocks.push_back(tight);
  doc::List loose{.loose = true};
  loose.items.push_back({"first", "", {{"child"}}, {{doc::strong("so first.")}}});
  loose.items.push_back({"second"});
  s.blocks.push_back(loose);
  s.blocks.push_back(doc::text_table("t", {"a", "b"}, {{"1", "x|y"}, {"2", "z"}}));
  doc::Section sub{.title = "Sub", .level = 3};
  sub.blocks.push_back(
      doc::Paragraph{doc::Text("See ") + doc::link("the plot", "figures/p.svg") + doc::Text(".")});
  s.blocks.push_back(sub);
  s.blocks.push_back(doc::Details{"More", {doc::Preformatted{"k = 1\n"}}});
  d.blocks.push_back(s);
  return d;
}

TEST(DocumentRenderers, MarkdownHasOneBlankLineBetweenBlocks) {
  EXPECT_EQ(render_markdown(sample()),
            "# Title\n"
            "\n"
            "A **bold** word.\n"
            "\n"
            "## Section\n"
            "\n"
            "Intro with a | pipe.\n"
            "\n"
            "- one\n"
            "- two\n"
            "  - two a\n"
            "  - two b\n"
            "\n"
            "- first\n"
            "  - child\n"
            "\n"
            "  **so first.**\n"
            "\n"
            "- second\n"
            "\n"
            "| a | b |\n"
            "|---|---|\n"
            "| 1 | x\\|y |\n"
            "| 2 | z |\n"
            "\n"
            "### Sub\n"
            "\n"
            "See [the plot](figures/p.svg).\n"
            "\n"
            "<details><summary>More</summary>\n"
            "\n"
            "```\n"
            "k = 1\n"
            "```\n"
            "\n"
            "</details>\n");
}

TEST(DocumentRenderers, HtmlCarriesIdsClassesAndEscapes) {
  const std::string html = render_html(sample());
  EXPECT_NE(html.find("<h1 id=\"title\">Title</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<p>A <b>bold</b> word.</p>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2 id=\"sec\">Section</h2>"), std::string::npos) << html;
  EXPECT_NE(html.find("<ul id=\"tight\">\n<li>one</li>\n<li>two\n<ul>\n<li>two a</li>\n"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<table id=\"t\">"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>x|y</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<a href=\"figures/p.svg\">the plot</a>"), std::string::npos) << html;
  EXPECT_NE(html.find("<details><summary>More</summary>\n<pre>k = 1\n</pre>"), std::string::npos)
      << html;
}

TEST(DocumentRenderers, LatexIsAStandaloneArticleWithScaledTables) {
  const std::string tex = render_latex(sample());
  EXPECT_EQ(tex.rfind("% codelevel report", 0), 0u) << tex;
  EXPECT_NE(tex.find("\\documentclass[10pt]{article}"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\section*{Title}"), std::string::npos) << tex;
  EXPECT_NE(tex.find("A \\textbf{bold} word."), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\begin{itemize}\n\\item one\n\\item two\n\\begin{itemize}\n\\item two a"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("\\resizebox{\\linewidth}{!}{%\n\\begin{tabular}{@{}lc@{}}\n\\toprule\na & b"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("2 & z \\\\\n\\bottomrule"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\subsection*{Sub}"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\href{figures/p.svg}{the plot}"), std::string::npos) << tex;
  EXPECT_NE(tex.find("\\begin{verbatim}\nk = 1\n\\end{verbatim}"), std::string::npos) << tex;
  EXPECT_EQ(tex.substr(tex.size() - 15), "\\end{document}\n") << tex;
}

TEST(DocumentRenderers, AFiguresLegendIsOneLinePerMarkAfterItsCaption) {
  doc::Document d{"T", {}};
  d.blocks.push_back(doc::Figure{.id = "f",
                                 .title = "Fig",
                                 .caption = "What is plotted.",
                                 .legend = {"Dashed: the clip.", "Dotted: a || b."}});
  EXPECT_EQ(render_markdown(d),
            "# T\n\n**Fig.** What is plotted.\n\n- Dashed: the clip.\n- Dotted: a || b.\n\n"
            "(not rendered: see figures/f.gp)\n");
  EXPECT_NE(render_html(d).find("<figcaption><b>Fig.</b> What is plotted.\n<ul>\n<li>Dashed: the "
                                "clip.</li>\n<li>Dotted: a || b.</li>\n</ul>\n</figcaption>"),
            std::string::npos)
      << render_html(d);
  EXPECT_NE(render_latex(d).find(
                "\\caption{\\textbf{Fig.} What is plotted. Dashed: the clip. Dotted: a "),
            std::string::npos)
      << render_latex(d);
}

// The words of a text, in order: runs of letters, digits and the characters numbers hold.
std::vector<std::string> words(const std::string& text) {
  static const std::regex word("[A-Za-z0-9.+%-]*[A-Za-z0-9]");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), word); it != std::sregex_iterator();
       ++it) {
    out.push_back(it->str());
  }
  return out;
}

// The words of a Markdown page: table separators, link targets and markup dropped.
std::vector<std::string> markdown_words(std::string md) {
  md = std::regex_replace(md, std::regex("\\|(---\\|)+"), " ");
  md = std::regex_replace(md, std::regex("\\]\\([^)]*\\)"), "]");
  md = std::regex_replace(md, std::regex("</?(details|summary)>"), " ");
  md = std::regex_replace(md, std::regex("```"), " ");
  return words(md);
}

// The words of an HTML page's body: tags dropped, entities decoded, the head skipped.
std::vector<std::string> html_words(std::string html) {
  html = html.substr(html.find("<body>"));
  html = std::regex_replace(html, std::regex("<[^>]*>"), " ");
  html = std::regex_replace(html, std::regex("&#39;"), "'");
  html = std::regex_replace(html, std::regex("&quot;"), "\"");
  html = std::regex_replace(html, std::regex("&lt;"), "<");
  html = std::regex_replace(html, std::regex("&gt;"), ">");
  html = std::regex_replace(html, std::regex("&amp;"), "&");
  return words(html);
}

TEST(DocumentRenderers, MarkdownAndHtmlSayTheSameWords) {
  const doc::Document d = sample();
  EXPECT_EQ(markdown_words(render_markdown(d)), html_words(render_html(d)));
}

TEST(DocumentRenderers, AWholeReportSaysTheSameWordsInBothFormats) {
  const std::string dir = testing::temp_dir("document_both_formats");
  const std::string study = dir + "/synth.toml";
  testing::write_text(study, testing::synth_study_toml());
  {
    testing::SyntheticStore store(dir + "/results.db");
    testing::fill_synth(
        store, [](const std::string& a, const std::string& e) { return testing::paper_mean(a, e); },
        [](const std::string& a, const std::string& e) {
          return a == "ppo-m" && e == "Hopper-v2";
        });
  }
  const StudyResults results = load_study_results(dir + "/results.db", study);
  ReportOptions options;
  options.store_label = "results.db";
  options.generator_version = "testversion";
  const StudyReport report = build_report(results, options);
  const doc::Document d = build_document(report);
  const std::vector<std::string> md = markdown_words(render_markdown(d));
  EXPECT_GT(md.size(), 500u);
  EXPECT_EQ(md, html_words(render_html(d)));
}

}  // namespace
}  // namespace codelevel::report
