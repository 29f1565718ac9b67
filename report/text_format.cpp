#include "report/text_format.h"

#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "common/algorithm_id.h"

namespace codelevel::report {

std::string algo_display_name(std::string_view algo) {
  const std::optional<AlgorithmId> id = find_algorithm_id(algo);
  return std::string(id ? algorithm_display_name(*id) : algo);
}

std::string fmt_int(double value) {
  if (std::isnan(value)) return "-";
  const double r = std::round(value);
  return fmt::format("{:.0f}", r == 0.0 ? 0.0 : r);
}

std::string fmt_signed_int(double value) {
  if (std::isnan(value)) return "-";
  const double r = std::round(value);
  return fmt::format("{}{:.0f}", r >= 0.0 ? "+" : "", r == 0.0 ? 0.0 : r);
}

std::string fmt_percent(double fraction) {
  if (!std::isfinite(fraction)) return "-";
  double p = std::round(fraction * 1000.0) / 10.0;
  if (p == 0.0) p = 0.0;
  return fmt::format("{}{:.1f}%", p >= 0.0 ? "+" : "", p);
}

std::string fmt_exact(double value) {
  if (std::isnan(value)) return "";
  return fmt::format("{}", value);
}

std::string fmt_sig3(double value) {
  if (std::isnan(value)) return "-";
  return fmt::format("{:.3g}", value);
}

std::string fmt_mean_ci(double mean, double lo, double hi) {
  return fmt_int(mean) + " [" + fmt_int(lo) + ", " + fmt_int(hi) + "]";
}

std::string fmt_ratio_ci(double value, double lo, double hi) {
  return fmt::format("{:.2f} [{:.2f}, {:.2f}]", value, lo, hi);
}

std::string html_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string tex_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '{':
        out += "\\{";
        break;
      case '}':
        out += "\\}";
        break;
      case '_':
        out += "\\_";
        break;
      case '%':
        out += "\\%";
        break;
      case '&':
        out += "\\&";
        break;
      case '#':
        out += "\\#";
        break;
      case '$':
        out += "\\$";
        break;
      case '^':
        out += "\\^{}";
        break;
      case '~':
        out += "\\~{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string md_cell(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string as_sentence(std::string_view text) {
  std::string out(text);
  if (!out.empty() && out.back() != '.' && out.back() != '!' && out.back() != '?') out += '.';
  return out;
}

std::string md_table(const std::vector<std::string>& columns,
                     const std::vector<std::vector<std::string>>& rows) {
  std::string out = "|";
  for (const std::string& c : columns) out += fmt::format(" {} |", md_cell(c));
  out += "\n|";
  for (std::size_t i = 0; i < columns.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& row : rows) {
    out += "|";
    for (const std::string& cell : row) out += fmt::format(" {} |", md_cell(cell));
    out += "\n";
  }
  return out;
}

}  // namespace codelevel::report
