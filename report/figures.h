// The report's figures, drawn by gnuplot as SVG and, where gnuplot has the pdfcairo terminal, as
// PDF beside it: for each figure a data file and a .gp script (SVG) are written into the output
// directory and gnuplot is run there if it is installed (its messages go to <figure>.log, which
// is removed when empty); the PDF is drawn by the same script with the terminal swapped for
// pdfcairo at the same size (96 px per inch, fonts 0.75 pt per px). Only the
// figures the study declares ([report] figure, report/report_declaration.h) are drawn, in that
// order, from the numbers the report model already holds:
//   - learning curves: per env, the mean over agents of the per-iteration mean return with a
//     bootstrap band, one line per table row (report/learning_curves.h);
//   - paper Figure 2 (trust region): per env and diagnostics batch, mean reward, max ratio with
//     the 1+eps line, mean KL (with the TRPO bound), max KL against mean KL, as the median and
//     interquartile band over agents with three agents' own lines (report/trust_region_figure.h);
//   - paper Figure 1 (ablation): per env, for every declared toggle, the distribution of agents'
//     scores with the toggle on and off, taking the best value of the declared lr_axis per
//     combination (report/ablation_panels.h, drawn by report/ablation_figure.h);
//   - performance profiles (rliable): per algorithm, the fraction of agents above each
//     normalised score, with a stratified bootstrap band (report/study_aggregates.h);
//   - paper table (forest plots): every cell's mean and CI beside the paper's, and AAI/ACLI
//     beside the paper's printed values (report/forest_plot.h).
#pragma once

#include <string>
#include <vector>

#include "report/figure_spec.h"
#include "report/study_report.h"

namespace codelevel::report {

// One figure written (and, if gnuplot ran, rendered).
struct Figure {
  std::string id;                   // file stem, e.g. "learning_Hopper-v2"
  std::string title;                // one-line title
  std::string caption;              // what is plotted and how
  std::vector<std::string> legend;  // after the caption, one line per mark or panel
  std::string svg_path;             // path of the SVG (exists only if rendered)
  bool rendered = false;            // gnuplot produced the SVG
  std::string pdf_path;             // path of the PDF beside the SVG ("" unless pdf_rendered)
  bool pdf_rendered = false;        // gnuplot's pdfcairo produced the PDF
};

// The figures of a report and whether gnuplot could draw them.
struct FigureSet {
  std::vector<Figure> figures;  // in the order they appear in the report
  std::string status;           // one line: "gnuplot 5.4 ..." or why nothing was rendered
};

// Options of write_figures.
struct FigureOptions {
  std::string out_dir;      // data, scripts and SVGs go here (created if missing)
  bool run_gnuplot = true;  // false: write data and scripts only
};

// True if a `gnuplot` executable is on PATH.
bool gnuplot_available();

// True if gnuplot is on PATH and lists the pdfcairo terminal.
bool gnuplot_pdf_available();

// The report's figure of `spec`, drawn (once rendered) into `dir`/<id>.svg.
Figure figure_of(const plot::FigureSpec& spec, const std::string& dir);

// Writes the figures `report` declares (in declared order) into options.out_dir and renders them
// with gnuplot.
FigureSet write_figures(const StudyReport& report, const FigureOptions& options);

}  // namespace codelevel::report
