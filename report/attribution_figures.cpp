#include "report/attribution_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "harness/switch_catalog.h"
#include "report/gnuplot_text.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

namespace fs = std::filesystem;

constexpr int kBlue = 0x1f77b4;  // effect > 0 (high level better)
constexpr int kRed = 0xd62728;   // effect < 0
constexpr int kGrey = 0x9a9a9a;  // contrast holding only 3FI and longer
constexpr int kParetoBars = 20;  // most effects a Pareto chart shows
constexpr int kNamedPoints = 8;  // most effects the half-normal plot numbers and names
constexpr int kWidth = 672;      // canvas width [SVG px at 96 px/in]: a paper's text width, 7 in

void write_file(const fs::path& p, const std::string& text) {
  write_file_atomically(p.string(), text);
}

// The name of factor `f`: its switch's name in the catalog ("value clipping"), else its key.
std::string factor_name(const StudyDesign& d, int f) {
  const std::string& key = d.factors[f].key;
  const harness::SwitchEntry* s = harness::find_switch(key);
  return s != nullptr ? std::string(s->name) : key;
}

// A gnuplot data-file string: double-quoted, with any double quote dropped.
std::string dq(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c != '"') out += c;
  }
  return out + "\"";
}

// A signed effect rounded as the plots print it ("+1419", "-777").
std::string signed_effect(double v) { return fmt_signed_int(v); }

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
  // The numbered points: the distinguishable effects and at least the three largest, at most
  // kNamedPoints, numbered from the largest.
  int named = 0;
  for (int i = m - 1; i >= 0 && named < kNamedPoints; --i) {
    if (!(all[i]->distinguishable || m - 1 - i < 3)) break;
    ++named;
  }
  std::ostringstream data;
  data << "# half-normal quantile, |effect|, number (largest first; \"\" unnamed), colour\n";
  for (int i = 0; i < m; ++i) {
    const stats::EffectEstimate& e = *all[i];
    const int rank = m - i;
    const int colour = e.alias.effects.empty() ? kGrey : (e.estimate >= 0 ? kBlue : kRed);
    data << stats::half_normal_quantile(i, m) << ' ' << std::abs(e.estimate) << ' '
         << dq(rank <= named ? std::to_string(rank) : "") << ' ' << colour << '\n';
  }
  const std::string id = attribution_figure_id("halfnormal", t.algo, t.env);
  write_file(dir / (id + ".dat"), data.str());
  std::ostringstream gp;
  gp << svg_terminal(kWidth, 470) << "set encoding utf8\nset output " << gnuplot_quote(id + ".svg")
     << "\n";
  gp << "set title "
     << gnuplot_quote(algo_display_name(t.algo) + " on " + t.env + ": half-normal plot of all " +
                      std::to_string(m) + " contrasts")
     << " noenhanced\n";
  gp << "set xlabel 'half-normal quantile'\nset ylabel "
     << gnuplot_quote(std::string("|effect| (") + std::string(stats::score_name(a.score)) +
                      " score, episode return)")
     << " noenhanced\nset grid lc rgb '#dddddd'\nset border 3\nset tics nomirror\n"
        "set key at graph 0.98, graph 0.55 right top noenhanced font ',11'\nset xrange [0:*]\n"
        "set yrange [0:*]\n"
        "set lmargin 9\nset rmargin 3\n";
  // The key of the numbers, in the plot's empty upper left (effects lie along the diagonal).
  for (int r = 1; r <= named; ++r) {
    const stats::EffectEstimate& e = *all[m - r];
    gp << "set label " << r << ' '
       << gnuplot_quote(
              fmt::format("{}  {} ({})", r, effect_label(a.design, e), signed_effect(e.estimate)))
       << fmt::format(" at graph 0.03, graph {:.3f}", 0.95 - 0.055 * (r - 1))
       << " left noenhanced font ',10'\n";
  }
  gp << "plot " << gnuplot_quote(id + ".dat")
     << " using 1:2:4 with points pt 7 ps 0.8 lc rgb variable notitle, \\\n     "
     << gnuplot_quote(id + ".dat")
     << " using 1:2:3 with labels right offset -0.6,0.3 font ',10' notitle, \\\n     "
     << fmt::format("{:.17g}", fx.standard_error)
     << "*x with lines dt 2 lc rgb 'black' title 'noise: SE × quantile', \\\n     "
     << fmt::format("{:.17g}", fx.margin)
     << " with lines dt 3 lw 1.5 lc rgb '#d62728' title 'margin (CI half-width)'\n";
  write_file(dir / (id + ".gp"), gp.str());
  Figure f{id, "Half-normal plot of effects, " + algo_display_name(t.algo) + " on " + t.env,
           fmt::format("The absolute values of all {} contrasts of the design against half-normal "
                       "quantiles. Blue: effect > 0; red: < 0; grey: columns holding only "
                       "interactions of three or more factors. Noise lies near the dashed line "
                       "SE x quantile (SE {} from {}). Effects above the dotted margin are "
                       "distinguishable from zero. The {} largest are numbered and named on the "
                       "plot. Letters: {}.",
                       m, fmt_sig3(fx.standard_error), stats::effect_error_method_name(fx.method),
                       named, legend(a.design)),
           (dir / (id + ".svg")).string(), false};
  return AttributionFigure{f, id + ".gp"};
}

AttributionFigure pareto(const AttributionAnalysis& a, const AttributionTask& t,
                         const fs::path& dir) {
  const stats::FactorialEffects& fx = *t.effects;
  const int n = std::min<int>(kParetoBars, static_cast<int>(fx.effects.size()));
  std::ostringstream data;
  data << "# row (1 = top), |effect|, name, colour, value label (distinguishable only)\n";
  for (int i = 0; i < n; ++i) {
    const stats::EffectEstimate& e = fx.effects[i];
    data << i + 1 << ' ' << std::abs(e.estimate) << ' ' << dq(effect_label(a.design, e)) << ' '
         << (e.estimate >= 0 ? kBlue : kRed) << ' '
         << dq(e.distinguishable ? signed_effect(e.estimate) : "") << '\n';
  }
  const std::string id = attribution_figure_id("pareto", t.algo, t.env);
  write_file(dir / (id + ".dat"), data.str());
  std::ostringstream gp;
  const int height = 110 + 19 * n;
  gp << svg_terminal(kWidth, height) << "set encoding utf8\nset output "
     << gnuplot_quote(id + ".svg") << "\n";
  gp << "set title "
     << gnuplot_quote(algo_display_name(t.algo) + " on " + t.env + ": the " + std::to_string(n) +
                      " largest effects")
     << " noenhanced\n";
  gp << "set xlabel "
     << gnuplot_quote(std::string("|effect| (") + std::string(stats::score_name(a.score)) +
                      " score, episode return)")
     << " noenhanced\nset grid xtics lc rgb '#dddddd'\nset border 3\nset tics nomirror\n"
     << "set ytics scale 0 font ',10' noenhanced\nset key bottom right noenhanced font ',11'\n"
     << "set style fill solid 0.85 noborder\nset style textbox opaque noborder margins 1,1\n"
     << "set lmargin at screen 0.5\nset rmargin at screen "
        "0.97\n"
     << fmt::format("set yrange [{}:0.4]\nset xrange [0:*]\n", n + 0.6)
     << "set offsets 0, graph 0.1, 0, 0\n";
  // The margins as vertical lines over the whole plot, named in the key.
  gp << "set arrow 1 from first " << fmt::format("{:.17g}", fx.margin) << ", graph 0 to first "
     << fmt::format("{:.17g}", fx.margin) << ", graph 1 nohead dt 2 lw 1.5 lc rgb 'black'\n"
     << "set arrow 2 from first " << fmt::format("{:.17g}", fx.simultaneous_margin)
     << ", graph 0 to first " << fmt::format("{:.17g}", fx.simultaneous_margin)
     << ", graph 1 nohead dt 3 lw 1.5 lc rgb 'black'\n";
  gp << "plot " << gnuplot_quote(id + ".dat")
     << " using ($2/2):1:(0):2:($1-0.4):($1+0.4):4:ytic(3) with boxxyerror lc rgb variable "
        "notitle, \\\n     "
     << gnuplot_quote(id + ".dat")
     << " using 2:1:5 with labels left offset 0.4,0 boxed font ',10' notitle, \\\n     "
     << gnuplot_quote(id + ".dat") << " using (" << fmt::format("{:.17g}", fx.simultaneous_margin)
     << "):1 with points ps 0 notitle, \\\n"
     << "     keyentry with lines dt 2 lc rgb 'black' lw 1.5 title 'margin (CI half-width)', \\\n"
     << "     keyentry with lines dt 3 lc rgb 'black' lw 1.5 title 'simultaneous margin'\n";
  write_file(dir / (id + ".gp"), gp.str());
  Figure f{id, "Pareto chart of effects, " + algo_display_name(t.algo) + " on " + t.env,
           fmt::format("The {} largest of the {} main effects and two-factor interactions by "
                       "absolute value, named by their switches. Blue: higher score at the high "
                       "level; red: lower. Dashed: the CI half-width; a bar past it is "
                       "distinguishable from zero and carries its signed value. Dotted: the "
                       "simultaneous margin over all {} effects. Aliased 2FIs are one bar, named "
                       "by the first of the chain. Letters: {}.",
                       n, fx.effects.size(), fx.effects.size(), legend(a.design)),
           (dir / (id + ".svg")).string(), false};
  return AttributionFigure{f, id + ".gp"};
}

}  // namespace

std::string effect_label(const StudyDesign& design, const stats::EffectEstimate& e) {
  if (e.alias.effects.empty()) {
    return "3FI+ column " + stats::word_letters(e.alias.contrast);
  }
  const stats::EffectWord w = e.alias.effects[0];
  std::string out;
  for (int f = 0; f < static_cast<int>(design.factors.size()); ++f) {
    if (w >> f & 1U) out += (out.empty() ? "" : " × ") + factor_name(design, f);
  }
  if (e.alias.effects.size() > 1) out += fmt::format(" (+{} aliased)", e.alias.effects.size() - 1);
  return out;
}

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
