// Small text helpers shared by the report renderers: printed algorithm names, number formats,
// escaping for Markdown, LaTeX, CSV and HTML.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace codelevel::report {

// The paper's printed name of an algorithm id (ppo -> PPO, trpo-plus -> TRPO+; common/
// algorithm_id.h); any other id (a foreign implementation's cell) as is.
std::string algo_display_name(std::string_view algo);

// A value rounded to an integer as the paper prints it ("3292"; "-" for NaN; no "-0").
std::string fmt_int(double value);

// A signed difference rounded to an integer ("+9", "-13", "+0").
std::string fmt_signed_int(double value);

// A signed percentage with one decimal ("+0.3%").
std::string fmt_percent(double fraction);

// Shortest text that reads back to the same double ("" for NaN), for CSV.
std::string fmt_exact(double value);

// A value with 3 significant digits (KL divergences, ratios).
std::string fmt_sig3(double value);

// "mean [lo, hi]" rounded to integers.
std::string fmt_mean_ci(double mean, double lo, double hi);

// "value [lo, hi]" with two decimals (normalised scores, probabilities).
std::string fmt_ratio_ci(double value, double lo, double hi);

// Text escaped for HTML element content and attributes.
std::string html_escape(std::string_view text);

// Text escaped for LaTeX (\, {, }, _, %, &, #, $, ^, ~).
std::string tex_escape(std::string_view text);

// A CSV field: quoted (with doubled quotes) if it holds a comma, quote or newline.
std::string csv_field(std::string_view text);

// Text with '|' escaped for a Markdown table cell.
std::string md_cell(std::string_view text);

// `text` ending as a sentence: a '.' appended unless it ends in '.', '!' or '?' ("" stays "").
std::string as_sentence(std::string_view text);

// A Markdown table: the header row, the separator and one line per row (cells escaped by md_cell).
std::string md_table(const std::vector<std::string>& columns,
                     const std::vector<std::vector<std::string>>& rows);

}  // namespace codelevel::report
