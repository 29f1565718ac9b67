// Text shared by the gnuplot scripts of the report's figures (report/figures.h): quoting, file
// stems, the SVG terminal line and each algorithm's colour.
#pragma once

#include <string>

namespace codelevel::report {

// Ten distinguishable colours (matplotlib's tab10), "#rrggbb".
extern const char* const kFigurePalette[10];

// `s` as a single-quoted gnuplot string (a quote doubled).
std::string gnuplot_quote(const std::string& s);

// `s` with every character other than letters, digits, '.' and '-' replaced by '_' (file stems).
std::string figure_file_stem(const std::string& s);

// The colour of algorithm `algo` ("ppo" blue, "ppo-m" orange, ...); others by `fallback`.
std::string algo_color(const std::string& algo, std::size_t fallback);

// `set terminal svg` at `width` x `height` px with Helvetica at `font_px` px, white background.
// At 96 px per inch (report/figures.h: pdf_script) 12 px become 9 pt in the PDF.
std::string svg_terminal(int width, int height, int font_px = 12);

}  // namespace codelevel::report
