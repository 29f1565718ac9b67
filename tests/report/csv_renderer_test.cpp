// The CSV renderer (report/csv_renderer.h) and typed cells (report/document.h): a typed number
// is rounded by its format in Markdown, HTML and LaTeX and written unrounded in CSV; text fields
// are quoted only when they must be. Expected values are computed by hand.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "report/csv_renderer.h"
#include "report/document.h"
#include "report/html_renderer.h"
#include "report/latex_renderer.h"
#include "report/markdown_renderer.h"

namespace codelevel::report {
namespace {

using doc::NumberFormat;

// Two rows: a score rounded to an integer, a signed difference, a note needing quotes; then a
// missing score (NaN) and an empty note.
doc::Table sample_table() {
  doc::Table t{.columns = {"algo", "mean", "diff", "note"}, .id = "t"};
  t.rows.push_back({{"PPO"},
                    doc::number_cell(3292.4, NumberFormat::integer),
                    doc::number_cell(-12.6, NumberFormat::signed_integer),
                    {"holds, \"within\" CI"}});
  t.rows.push_back({{"TRPO+"},
                    doc::number_cell(NAN, NumberFormat::integer),
                    doc::number_cell(0.1, NumberFormat::exact),
                    {}});
  return t;
}

TEST(CsvRenderer, NumbersUnroundedTextQuotedWhenNeeded) {
  EXPECT_EQ(render_csv(sample_table()),
            "algo,mean,diff,note\n"
            "PPO,3292.4,-12.6,\"holds, \"\"within\"\" CI\"\n"
            "TRPO+,,0.1,\n");
}

TEST(CsvRenderer, MarkdownRoundsTheSameCellsByTheirFormat) {
  EXPECT_EQ(render_markdown(std::vector<doc::Block>{sample_table()}),
            "\n| algo | mean | diff | note |\n|---|---|---|---|\n"
            "| PPO | 3292 | -13 | holds, \"within\" CI |\n"
            "| TRPO+ | - | 0.1 |  |\n");
}

TEST(CsvRenderer, HtmlAndLatexRoundTheSameCells) {
  const doc::Document d{"T", {doc::Section{"S", "s", 2, {sample_table()}}}};
  const std::string html = render_html(d);
  EXPECT_NE(html.find("<td>PPO</td><td>3292</td><td>-13</td>"), std::string::npos);
  EXPECT_NE(html.find("<td>TRPO+</td><td>-</td><td>0.1</td><td></td>"), std::string::npos);
  const std::string tex = render_latex(d);
  EXPECT_NE(tex.find("PPO & 3292 & -13 & holds, \"within\" CI \\\\"), std::string::npos);
}

TEST(CsvRenderer, CellWithWordsShowsThemAndCsvWritesItsNumber) {
  doc::Cell c = doc::number_cell(0.123456, NumberFormat::sig3);
  c.text = "about 12%";
  EXPECT_EQ(doc::cell_text(c).plain(), "about 12%");
  EXPECT_EQ(csv_cell(c), "0.123456");
  EXPECT_EQ(doc::cell_text(doc::number_cell(0.123456, NumberFormat::sig3)).plain(), "0.123");
  EXPECT_EQ(csv_cell(doc::Cell{"plain"}), "plain");
}

TEST(CsvRenderer, FormatsAsTheReportPrintsNumbers) {
  const auto f = [](double v, NumberFormat n) { return doc::format_number({v, n}); };
  EXPECT_EQ(f(2.5, NumberFormat::integer), "3");   // half away from zero
  EXPECT_EQ(f(-0.4, NumberFormat::integer), "0");  // no "-0"
  EXPECT_EQ(f(9.2, NumberFormat::signed_integer), "+9");
  EXPECT_EQ(f(0.0034, NumberFormat::percent), "+0.3%");
  EXPECT_EQ(f(-0.125, NumberFormat::percent), "-12.5%");
  EXPECT_EQ(f(0.012345, NumberFormat::sig3), "0.0123");
  EXPECT_EQ(f(1.0 / 3.0, NumberFormat::exact), "0.3333333333333333");
  EXPECT_EQ(f(NAN, NumberFormat::exact), "");
  EXPECT_EQ(f(NAN, NumberFormat::signed_integer), "-");
}

}  // namespace
}  // namespace codelevel::report
