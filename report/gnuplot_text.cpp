#include "report/gnuplot_text.h"

#include <cctype>

#include <fmt/format.h>

namespace codelevel::report {

const char* const kFigurePalette[10] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                        "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string figure_file_stem(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return out;
}

std::string algo_color(const std::string& algo, std::size_t fallback) {
  if (algo == "ppo") return kFigurePalette[0];
  if (algo == "ppo-m") return kFigurePalette[1];
  if (algo == "ppo-noclip") return kFigurePalette[2];
  if (algo == "trpo") return kFigurePalette[3];
  if (algo == "trpo-plus") return kFigurePalette[4];
  return kFigurePalette[(5 + fallback) % 10];
}

std::string svg_terminal(int width, int height, int font_px) {
  return fmt::format(
      "set terminal svg size {},{} dynamic enhanced font 'Helvetica,{}' background rgb 'white'\n",
      width, height, font_px);
}

}  // namespace codelevel::report
