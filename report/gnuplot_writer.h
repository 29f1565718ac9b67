// The one place gnuplot's syntax is written: a figure specification (report/figure_spec.h) as a
// .gp script drawing an SVG and the .dat file its series read; the PDF script derived from an
// SVG script; quoting.
#pragma once

#include <string>

#include "report/figure_spec.h"

namespace codelevel::report {

// `s` as a single-quoted gnuplot string (a quote doubled).
std::string gnuplot_quote(const std::string& s);

// `set terminal svg` at `width` x `height` px with Helvetica at `font_px` px, white background.
// At 96 px per inch (pdf_script) 12 px become 9 pt in the PDF.
std::string svg_terminal(int width, int height, int font_px = 12);

// The gnuplot script of `figure`: it draws <id>.svg from <id>.dat.
std::string gnuplot_script(const plot::FigureSpec& figure);

// The text of `data` as a gnuplot data file: per block its "# " comments and rows of
// space-separated cells (numbers as %g, integers as they are, texts double-quoted, missing as
// NaN); blocks of indexed data end with two empty lines.
std::string gnuplot_data(const plot::Data& data);

// Writes <id>.dat (if the figure has data) and <id>.gp into `dir`; returns the script's file name.
std::string write_gnuplot_figure(const plot::FigureSpec& figure, const std::string& dir);

// The script `svg_script` draws, drawing `pdf_name` with pdfcairo instead: every `set terminal
// svg size W,H ... font 'F,S'` becomes pdfcairo at W/96 x H/96 in with font size 0.75 S, and every
// `set output '<x>.svg'` becomes `set output '<pdf_name>'`.
std::string pdf_script(const std::string& svg_script, const std::string& pdf_name);

}  // namespace codelevel::report
