#include "report/figure_spec.h"

#include <cctype>

#include "common/algorithm_id.h"

namespace codelevel::report::plot {

const char* const kFigurePalette[10] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                        "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string algo_color(const std::string& algo, std::size_t fallback) {
  if (const std::optional<AlgorithmId> id = find_algorithm_id(algo)) {
    switch (*id) {
      case AlgorithmId::kPpo:
        return kFigurePalette[0];
      case AlgorithmId::kPpoM:
        return kFigurePalette[1];
      case AlgorithmId::kPpoNoClip:
        return kFigurePalette[2];
      case AlgorithmId::kTrpo:
        return kFigurePalette[3];
      case AlgorithmId::kTrpoPlus:
        return kFigurePalette[4];
    }
  }
  return kFigurePalette[(5 + fallback) % 10];
}

std::string figure_file_stem(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return out;
}

}  // namespace codelevel::report::plot
