#include "report/attribution_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

namespace fs = std::filesystem;

constexpr int kBlue = 0x1f77b4;  // effect > 0 (high level better)
constexpr int kRed = 0xd62728;   // effect < 0
constexpr int kGrey = 0x9a9a9a;  // contrast holding only 3FI and longer
constexpr int kParetoBars = 30;  // most effects a Pareto chart shows

// A single-quoted gnuplot string.
std::string gq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void write_file(const fs::path& p, const std::string& text) {
  write_file_atomically(p.string(), text);
}

std::string letters(const stats::EffectEstimate& e) {
  return stats::word_letters(e.alias.effects.empty() ? e.alias.contrast : e.alias.effects[0]);
}

std::string legend(const StudyDesign& d) {
  std::string s;
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    s += fmt::format("{}{} {}", f ? ", " : "", stats::factor_letter(static_cast<int>(f)),
                     d.factors[f].key);
  }
  return s;
}

AttributionFigure half_normal(const AttributionAnalysis& a, const AttributionTask& t,
                              const fs::path& dir) {
  const stats::FactorialEffects& fx = *t.effects;
  std::vector<const stats::EffectEstimate*> all;
  for (const auto& e : fx.effects) all.push_back(&e);
  for (const auto& e : fx.higher) all.push_back(&e);
  std::sort(all.begin(), all.end(), [](const auto* x, const auto* y) {
    return std::abs(x->estimate) < std::abs(y->estimate);
  });
  const int m = static_cast<int>(all.size());
  std::ostringstream data;
  data << "# half-normal quantile, |effect|, label, colour\n";
  for (int i = 0; i < m; ++i) {
    const stats::EffectEstimate& e = *all[i];
    const bool label = e.distinguishable || i >= m - 3;
    const int colour = e.alias.effects.empty() ? kGrey : (e.estimate >= 0 ? kBlue : kRed);
    data << stats::half_normal_quantile(i, m) << ' ' << std::abs(e.estimate) << " \""
         << (label ? letters(e) : "") << "\" " << colour << '\n';
  }
  const std::string id = attribution_figure_id("halfnormal", t.algo, t.env);
  write_file(dir / (id + ".dat"), data.str());
  std::ostringstream gp;
  gp << "set terminal svg size 900,560 dynamic enhanced font 'Helvetica,12' background rgb "
        "'white'\nset output "
     << gq(id + ".svg") << "\n";
  gp << "set title "
     << gq(algo_display_name(t.algo) + " on " + t.env + ": half-normal plot of all " +
           std::to_string(m) + " contrasts")
     << " noenhanced\n";
  gp << "set xlabel 'half-normal quantile'\nset ylabel "
     << gq(std::string("|effect| (") + std::string(stats::score_name(a.score)) + " score)")
     << " noenhanced\nset grid\nset key left top noenhanced\nset xrange [0:*]\nset yrange [0:*]\n";
  gp << "plot " << gq(id + ".dat")
     << " using 1:2:4 with points pt 7 ps 1.0 lc rgb variable notitle, \\\n     " << gq(id + ".dat")
     << " using 1:2:3 with labels left offset 0.7,0.5 font ',10' notitle, \\\n     "
     << fmt::format("{:.17g}", fx.standard_error)
     << "*x with lines dt 2 lc rgb 'black' title 'noise: SE x quantile', \\\n     "
     << fmt::format("{:.17g}", fx.margin)
     << " with lines dt 3 lc rgb '#d62728' title 'margin (CI half-width)'\n";
  write_file(dir / (id + ".gp"), gp.str());
  Figure f{id, "Half-normal plot of effects, " + algo_display_name(t.algo) + " on " + t.env,
           fmt::format("The absolute values of all {} contrasts of the design against half-normal "
                       "quantiles (blue: effect > 0, red: < 0, grey: columns holding only "
                       "interactions of three or more factors). Contrasts that are noise lie "
                       "near the dashed line SE x quantile (SE {} from {}); effects "
                       "distinguishable from zero lie above the dotted margin and are labelled, "
                       "as are the three largest. Letters: {}.",
                       m, fmt_sig3(fx.standard_error), stats::effect_error_method_name(fx.method),
                       legend(a.design)),
           (dir / (id + ".svg")).string(), false};
  return AttributionFigure{f, id + ".gp"};
}

AttributionFigure pareto(const AttributionAnalysis& a, const AttributionTask& t,
                         const fs::path& dir) {
  const stats::FactorialEffects& fx = *t.effects;
  const int n = std::min<int>(kParetoBars, static_cast<int>(fx.effects.size()));
  std::ostringstream data;
  data << "# position, |effect|, letters, colour\n";
  for (int i = 0; i < n; ++i) {
    const stats::EffectEstimate& e = fx.effects[i];
    data << i + 1 << ' ' << std::abs(e.estimate) << " \"" << letters(e) << "\" "
         << (e.estimate >= 0 ? kBlue : kRed) << '\n';
  }
  const std::string id = attribution_figure_id("pareto", t.algo, t.env);
  write_file(dir / (id + ".dat"), data.str());
  std::ostringstream gp;
  gp << "set terminal svg size 1000,520 dynamic enhanced font 'Helvetica,12' background rgb "
        "'white'\nset output "
     << gq(id + ".svg") << "\n";
  gp << "set title " << gq(algo_display_name(t.algo) + " on " + t.env + ": Pareto chart of effects")
     << " noenhanced\n";
  gp << "set ylabel "
     << gq(std::string("|effect| (") + std::string(stats::score_name(a.score)) + " score)")
     << " noenhanced\nset grid ytics\nset key right top noenhanced\n"
     << "set style fill solid 0.85 noborder\nset boxwidth 0.8\nset xtics rotate by -60 font "
        "',9'\n"
     << fmt::format("set xrange [0.4:{}]\nset yrange [0:*]\n", n + 0.6);
  gp << "plot " << gq(id + ".dat")
     << " using 1:2:4:xtic(3) with boxes lc rgb variable notitle, \\\n     "
     << fmt::format("{:.17g}", fx.margin)
     << " with lines dt 2 lc rgb 'black' lw 1.5 title 'margin (CI half-width)', \\\n     "
     << fmt::format("{:.17g}", fx.simultaneous_margin)
     << " with lines dt 3 lc rgb 'black' lw 1.5 title 'simultaneous margin'\n";
  write_file(dir / (id + ".gp"), gp.str());
  Figure f{id, "Pareto chart of effects, " + algo_display_name(t.algo) + " on " + t.env,
           fmt::format("The {} largest of the {} main effects and two-factor interactions by "
                       "absolute value (blue: higher score at the high level, red: lower), with "
                       "the CI half-width (dashed; a bar above it is distinguishable from zero) "
                       "and the simultaneous margin over all {} effects (dotted). Aliased 2FIs "
                       "are one bar, named by the first of the chain. Letters: {}.",
                       n, fx.effects.size(), fx.effects.size(), legend(a.design)),
           (dir / (id + ".svg")).string(), false};
  return AttributionFigure{f, id + ".gp"};
}

}  // namespace

std::string attribution_figure_id(const std::string& kind, const std::string& algo,
                                  const std::string& env) {
  std::string out = "attribution_" + kind + "_";
  for (char c : algo + "_" + env) {
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  }
  return out;
}

std::vector<AttributionFigure> attribution_figures(const StudyReport& report,
                                                   const std::string& dir) {
  std::vector<AttributionFigure> out;
  if (!report.attribution) return out;
  for (const AttributionTask& t : report.attribution->tasks) {
    if (!t.effects) continue;
    out.push_back(half_normal(*report.attribution, t, dir));
    out.push_back(pareto(*report.attribution, t, dir));
  }
  return out;
}

}  // namespace codelevel::report
