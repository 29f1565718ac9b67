// Every figure the report's Figures section names exists, non-empty, in each format written: the
// SVG the report links and inlines, and the PDF beside it where gnuplot has pdfcairo. Drawn from
// the synthetic Table 2 study, whose report also declares the paper-table forest plots.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <variant>

#include "fixtures.h"
#include "report/figures.h"
#include "report/figures_section.h"
#include "report/gnuplot_writer.h"

namespace codelevel::report {
namespace {

namespace fs = std::filesystem;

// The synthetic study with every figure kind it can draw, the forest plots included.
std::string study_with_forest_plots() {
  return testing::synth_study_toml() + "[[report.figure]]\nkind = \"paper_table\"\n";
}

// The figures the section names, in order.
std::vector<doc::Figure> named_figures(const FigureSet& set) {
  std::vector<doc::Figure> out;
  for (const doc::Block& b : figures_section(&set)) {
    for (const doc::Block& inner : std::get<doc::Section>(b).blocks) {
      if (const auto* f = std::get_if<doc::Figure>(&inner)) out.push_back(*f);
    }
  }
  return out;
}

// True if `path` is a regular file with at least one byte.
bool non_empty(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && fs::file_size(path, ec) > 0 && !ec;
}

TEST(FigureFiles, EveryNamedFigureExistsInEachFormat) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  auto b =
      testing::build_synthetic_report("figure_files", study_with_forest_plots(),
                                      [](testing::SyntheticStore& st) { testing::fill_synth(st); });
  FigureOptions options;
  options.out_dir = testing::temp_dir("figure_files_out");
  const FigureSet set = write_figures(b->report, options);
  const std::vector<doc::Figure> named = named_figures(set);
  ASSERT_EQ(named.size(), set.figures.size());
  std::set<std::string> ids;
  for (const Figure& f : set.figures) ids.insert(f.id);
  // The learning curves, the profile, Figure 2 and both forest plots are drawn.
  EXPECT_TRUE(ids.count("forest_synth")) << set.status;
  EXPECT_TRUE(ids.count("forest_synth_metrics")) << set.status;
  EXPECT_TRUE(ids.count("learning_Walker2d-v2")) << set.status;
  const bool pdf = gnuplot_pdf_available();
  for (std::size_t i = 0; i < named.size(); ++i) {
    const Figure& f = set.figures[i];
    EXPECT_EQ(named[i].id, f.id);
    EXPECT_TRUE(named[i].rendered) << f.id << ": " << set.status;
    EXPECT_TRUE(non_empty(named[i].svg_path)) << named[i].svg_path;
    if (pdf) {
      EXPECT_TRUE(f.pdf_rendered) << f.id;
      EXPECT_EQ(fs::path(f.pdf_path).parent_path(), fs::path(f.svg_path).parent_path());
      EXPECT_TRUE(non_empty(f.pdf_path)) << f.pdf_path;
    } else {
      EXPECT_FALSE(f.pdf_rendered) << f.id;
    }
    // No empty gnuplot log is left beside a figure.
    const std::string log = options.out_dir + "/" + f.id + ".log";
    EXPECT_FALSE(fs::exists(log) && !non_empty(log)) << log;
  }
}

TEST(FigureFiles, PdfScriptSwapsTheTerminalAndOutput) {
  const std::string svg =
      "set terminal svg size 960,480 dynamic enhanced font 'Helvetica,12' background rgb "
      "'white'\nset output 'x.svg'\nplot sin(x)\n";
  const std::string pdf = pdf_script(svg, "x.pdf");
  EXPECT_EQ(pdf,
            "set terminal pdfcairo size 10.000in,5.000in enhanced font 'Helvetica,9' fontscale 1 "
            "linewidth 0.75\nset output 'x.pdf'\nplot sin(x)\n");
}

}  // namespace
}  // namespace codelevel::report
