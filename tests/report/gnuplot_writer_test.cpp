// The gnuplot writer (report/gnuplot_writer.h) on hand-written figure specifications: the script
// and data file of a two-series figure, a multiplot with settings after a plot, and the colours
// and file stems of report/figure_spec.h.
#include <gtest/gtest.h>

#include <string>

#include "report/figure_spec.h"
#include "report/gnuplot_writer.h"

namespace codelevel::report {
namespace {

// A band with its line from block 0 and points from block 1, under a title, key and grid.
plot::FigureSpec two_series() {
  plot::FigureSpec f;
  f.id = "two";
  f.canvas = {400, 300, 12};
  plot::Panel& p = f.panels.emplace_back();
  plot::Key key;
  key.h = plot::HAlign::left;
  key.font_px = 11;
  p.settings = {plot::Title{"it's two"}, plot::AxisLabel{plot::Axis::x, "steps"},
                plot::Range{plot::Axis::y, plot::num(0), std::nullopt}, plot::Grid{}, key};
  plot::Series band;
  band.block = 0;
  band.columns = {plot::Column{1, 1e6, std::nullopt, std::nullopt}, plot::Column{3},
                  plot::Column{4}};
  band.kind = plot::Kind::band;
  band.style.colour = "#1f77b4";
  band.fill_density = 0.2;
  plot::Series points;
  points.block = 1;
  points.columns = plot::columns({1, 2});
  points.kind = plot::Kind::points;
  points.style.point_type = 7;
  points.style.point_size = 0.5;
  points.style.width = 2;
  points.style.colour = "#ff7f0e";
  points.title = "b (n=3)";
  p.series = {band, points};
  f.data.blocks = {plot::DataBlock{{"a"}, {{1000000LL, 0.5, 0.25, 1.0 / 3}}},
                   plot::DataBlock{{"b", "x y"}, {{2.5, plot::Missing{}}, {3.0, 1e-5}}}};
  return f;
}

TEST(GnuplotWriter, WritesTheScriptOfATwoSeriesFigure) {
  EXPECT_EQ(gnuplot_script(two_series()),
            "set terminal svg size 400,300 dynamic enhanced font 'Helvetica,12' background rgb "
            "'white'\n"
            "set output 'two.svg'\n"
            "set title 'it''s two' noenhanced\n"
            "set xlabel 'steps'\n"
            "set yrange [0:*]\n"
            "set grid\n"
            "set key left top noenhanced font ',11'\n"
            "plot 'two.dat' index 0 using ($1/1e+06):3:4 with filledcurves fc rgb '#1f77b4' fs "
            "transparent solid 0.2 noborder notitle, \\\n"
            "     'two.dat' index 1 using 1:2 with points pt 7 ps 0.5 lw 2 lc rgb '#ff7f0e' "
            "title 'b (n=3)'\n");
}

TEST(GnuplotWriter, WritesTheDataBlocksWithTwoEmptyLinesBetween) {
  EXPECT_EQ(gnuplot_data(two_series().data),
            "# a\n1000000 0.5 0.25 0.333333\n\n\n# b\n# x y\n2.5 NaN\n3 1e-05\n\n\n");
}

TEST(GnuplotWriter, DataWithoutIndexHasNoSeparatorsAndQuotesTexts) {
  plot::Data d;
  d.indexed = false;
  d.blocks = {plot::DataBlock{{"n, name"}, {{1LL, std::string("say \"hi\"")}, {2LL, ""}}}};
  EXPECT_EQ(gnuplot_data(d), "# n, name\n1 \"say hi\"\n2 \"\"\n");
}

TEST(GnuplotWriter, MultiplotPanelsKeepTheirOrderAndSettingsAfterThePlot) {
  plot::FigureSpec f;
  f.id = "m";
  f.canvas = {100, 80, 11};
  f.utf8 = true;
  f.multiplot = plot::Multiplot{"both", 13};
  plot::Panel a;
  a.settings = {plot::Margins{plot::decimals(0.1, 3), plot::shortest(0.45)},
                plot::LogScale{plot::Axis::y}, plot::TickFormat{plot::Axis::y, "%g"}};
  plot::Series line;
  line.source = plot::Source::function;
  line.coefficient = plot::exact(0.1);
  line.power = 1;
  line.style.dash = 2;
  line.style.width = 1.5;
  line.style.colour = "black";
  line.style.colour_before_width = true;
  a.series = {line};
  a.after = {plot::LogScale{plot::Axis::y, false}, plot::Hide{plot::Element::label, 9}};
  plot::Panel b;
  b.settings = {plot::VerticalLine{1, plot::num(0.07), plot::LineStyle{}, true}};
  plot::Series none;
  none.source = plot::Source::nothing;
  plot::Series entry;
  entry.source = plot::Source::key_only;
  entry.kind = plot::Kind::key_text;
  entry.title = "* disjoint";
  b.series = {none, entry};
  f.panels = {a, b};
  EXPECT_EQ(gnuplot_script(f),
            "set terminal svg size 100,80 dynamic enhanced font 'Helvetica,11' background rgb "
            "'white'\n"
            "set encoding utf8\n"
            "set output 'm.svg'\n"
            "set multiplot title 'both' noenhanced font ',13'\n"
            "set lmargin at screen 0.100\n"
            "set rmargin at screen 0.45\n"
            "set logscale y\n"
            "set format y '%g'\n"
            "plot 0.10000000000000001*x with lines dt 2 lc rgb 'black' lw 1.5 notitle\n"
            "unset logscale y\n"
            "unset label 9\n"
            "set arrow 1 from first 0.07, graph 0 to first 0.07, graph 1 nohead front\n"
            "plot NaN notitle, \\\n"
            "     keyentry title '* disjoint'\n"
            "unset multiplot\n");
}

TEST(GnuplotWriter, PdfScriptSwapsTerminalAndOutputOfAWrittenScript) {
  const std::string pdf = pdf_script(gnuplot_script(two_series()), "two.pdf");
  EXPECT_EQ(pdf.substr(0, pdf.find('\n')),
            "set terminal pdfcairo size 4.167in,3.125in enhanced font 'Helvetica,9' fontscale 1 "
            "linewidth 0.75");
  EXPECT_NE(pdf.find("set output 'two.pdf'\n"), std::string::npos);
}

TEST(FigureSpec, AlgorithmsHaveTheirColoursAndOthersTheRestOfThePalette) {
  EXPECT_EQ(plot::algo_color("ppo", 7), "#1f77b4");
  EXPECT_EQ(plot::algo_color("ppo-m", 7), "#ff7f0e");
  EXPECT_EQ(plot::algo_color("ppo-noclip", 7), "#2ca02c");
  EXPECT_EQ(plot::algo_color("trpo", 7), "#d62728");
  EXPECT_EQ(plot::algo_color("trpo-plus", 7), "#9467bd");
  // Not an algorithm: (5 + fallback) % 10 of the palette.
  EXPECT_EQ(plot::algo_color("sac", 0), "#8c564b");
  EXPECT_EQ(plot::algo_color("sac", 5), "#1f77b4");
}

TEST(FigureSpec, CanvasSizeInInchesAtNinetySixPixelsPerInch) {
  const plot::Canvas c{672, 440, 12};
  EXPECT_DOUBLE_EQ(c.width_in(), 7.0);
  EXPECT_DOUBLE_EQ(c.height_in(), 440.0 / 96.0);
}

TEST(FigureSpec, FileStemsReplaceOtherCharactersByUnderscores) {
  EXPECT_EQ(plot::figure_file_stem("Hopper-v2/train 1.5"), "Hopper-v2_train_1.5");
}

}  // namespace
}  // namespace codelevel::report
