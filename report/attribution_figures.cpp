#include "report/attribution_figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "harness/switch_catalog.h"
#include "report/figure_vocabulary.h"
#include "report/gnuplot_writer.h"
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

// The name of factor `f`: its switch's name in the catalog ("value clipping"), else its key.
std::string factor_name(const StudyDesign& d, int f) {
  const std::string& key = d.factors[f].key;
  const harness::SwitchEntry* s = harness::find_switch(key);
  return s != nullptr ? std::string(s->name) : key;
}

// A signed effect rounded as the plots print it ("+1419", "-777").
std::string signed_effect(double v) { return fmt_signed_int(v); }

// The factors' letters and keys ("A value_clipping, B ...").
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
  plot::FigureSpec f;
  f.id = attribution_figure_id("halfnormal", t.algo, t.env);
  f.canvas = {kWidth, 470, 12};
  f.utf8 = true;
  f.data.indexed = false;
  plot::DataBlock& block = f.data.blocks.emplace_back();
  block.comments = {half_normal_block_columns()};
  for (int i = 0; i < m; ++i) {
    const stats::EffectEstimate& e = *all[i];
    const int rank = m - i;
    const int colour = e.alias.effects.empty() ? kGrey : (e.estimate >= 0 ? kBlue : kRed);
    block.rows.push_back({stats::half_normal_quantile(i, m), std::abs(e.estimate),
                          rank <= named ? std::to_string(rank) : std::string(), colour});
  }
  plot::TickStyle nomirror;
  nomirror.nomirror = true;
  plot::Key key;
  key.at = plot::Point{plot::Coordinates::graph, plot::num(0.98), plot::Coordinates::graph,
                       plot::num(0.55)};
  key.font_px = 11;
  plot::Margins margins{plot::num(9), plot::num(3)};
  margins.screen = false;
  plot::Panel& panel = f.panels.emplace_back();
  panel.settings = {plot::Title{half_normal_panel_title(t.algo, t.env, m)},
                    plot::AxisLabel{plot::Axis::x, half_normal_x_label()},
                    plot::AxisLabel{plot::Axis::y, attribution_effect_axis_label(a.score), false},
                    plot::Grid{std::nullopt, "#dddddd"},
                    plot::OpenBorder{},
                    nomirror,
                    key,
                    plot::Range{plot::Axis::x, plot::num(0)},
                    plot::Range{plot::Axis::y, plot::num(0)},
                    margins};
  // The key of the numbers, in the plot's empty upper left (effects lie along the diagonal).
  for (int r = 1; r <= named; ++r) {
    const stats::EffectEstimate& e = *all[m - r];
    panel.settings.push_back(plot::Label{
        r, fmt::format("{}  {} ({})", r, effect_label(a.design, e), signed_effect(e.estimate)),
        plot::Point{plot::Coordinates::graph, plot::num(0.03), plot::Coordinates::graph,
                    plot::decimals(0.95 - 0.055 * (r - 1), 3)},
        plot::HAlign::left, std::nullopt, false, 10});
  }
  plot::Series points;
  points.columns = plot::columns({1, 2});
  points.colour_column = 4;
  points.kind = plot::Kind::points;
  points.style.point_type = 7;
  points.style.point_size = 0.8;
  plot::Series numbers;
  numbers.columns = plot::columns({1, 2, 3});
  numbers.kind = plot::Kind::labels;
  numbers.text_align = plot::HAlign::right;
  numbers.text_offset = plot::Offset{-0.6, 0.3};
  numbers.font_px = 10;
  plot::Series noise;
  noise.source = plot::Source::function;
  noise.coefficient = plot::exact(fx.standard_error);
  noise.power = 1;
  noise.style.dash = 2;
  noise.style.colour = "black";
  noise.title = half_normal_noise_key();
  plot::Series margin;
  margin.source = plot::Source::function;
  margin.coefficient = plot::exact(fx.margin);
  margin.style.dash = 3;
  margin.style.width = 1.5;
  margin.style.colour = "#d62728";
  margin.title = attribution_margin_key();
  panel.series = {points, numbers, noise, margin};
  const std::string script = write_gnuplot_figure(f, dir.string());
  f.title = half_normal_title(t.algo, t.env);
  set_caption(f, half_normal_caption(m, fx.standard_error, fx.method, named, legend(a.design)));
  return AttributionFigure{figure_of(f, dir.string()), script};
}

AttributionFigure pareto(const AttributionAnalysis& a, const AttributionTask& t,
                         const fs::path& dir) {
  const stats::FactorialEffects& fx = *t.effects;
  const int n = std::min<int>(kParetoBars, static_cast<int>(fx.effects.size()));
  plot::FigureSpec f;
  f.id = attribution_figure_id("pareto", t.algo, t.env);
  f.canvas = {kWidth, 110 + 19 * n, 12};
  f.utf8 = true;
  f.data.indexed = false;
  plot::DataBlock& block = f.data.blocks.emplace_back();
  block.comments = {pareto_block_columns()};
  for (int i = 0; i < n; ++i) {
    const stats::EffectEstimate& e = fx.effects[i];
    block.rows.push_back({i + 1, std::abs(e.estimate), effect_label(a.design, e),
                          e.estimate >= 0 ? kBlue : kRed,
                          e.distinguishable ? signed_effect(e.estimate) : std::string()});
  }
  plot::TickStyle nomirror;
  nomirror.nomirror = true;
  plot::TickStyle names;
  names.axis = plot::Axis::y;
  names.scale = 0;
  names.font_px = 10;
  names.markup = false;
  plot::Key key;
  key.v = plot::VAlign::bottom;
  key.v_first = true;
  key.font_px = 11;
  // A black line of dash type `dash`, 1.5 wide.
  auto black = [](int dash) {
    plot::LineStyle s;
    s.dash = dash;
    s.width = 1.5;
    s.colour = "black";
    return s;
  };
  plot::Panel& panel = f.panels.emplace_back();
  panel.settings = {plot::Title{pareto_panel_title(t.algo, t.env, n)},
                    plot::AxisLabel{plot::Axis::x, attribution_effect_axis_label(a.score), false},
                    plot::Grid{plot::Axis::x, "#dddddd"}, plot::OpenBorder{}, nomirror, names, key,
                    plot::FillStyle{0.85, false}, plot::TextBoxStyle{1, 1},
                    plot::Margins{plot::num(0.5), plot::num(0.97)},
                    plot::Range{plot::Axis::y, plot::shortest(n + 0.6), plot::shortest(0.4)},
                    plot::Range{plot::Axis::x, plot::num(0)}, plot::RightRoom{0.1},
                    // The margins as vertical lines over the whole plot, named in the key.
                    plot::VerticalLine{1, plot::exact(fx.margin), black(2), false},
                    plot::VerticalLine{2, plot::exact(fx.simultaneous_margin), black(3), false}};
  plot::Series bars;
  bars.columns = {plot::Column{2, 2.0, std::nullopt, std::nullopt},
                  plot::Column{1},
                  plot::Column{1, std::nullopt, std::nullopt, plot::num(0)},
                  plot::Column{2},
                  plot::Column{1, std::nullopt, -0.4, std::nullopt},
                  plot::Column{1, std::nullopt, 0.4, std::nullopt}};
  bars.colour_column = 4;
  bars.tick_label_column = 3;
  bars.kind = plot::Kind::xy_boxes;
  plot::Series values;
  values.columns = plot::columns({2, 1, 5});
  values.kind = plot::Kind::labels;
  values.text_offset = plot::Offset{0.4, 0};
  values.boxed = true;
  values.font_px = 10;
  // The x range must take in the simultaneous margin, which a vertical line does not.
  plot::Series reach;
  reach.columns = {plot::Column{1, std::nullopt, std::nullopt, plot::exact(fx.simultaneous_margin)},
                   plot::Column{1}};
  reach.kind = plot::Kind::points;
  reach.style.point_size = 0;
  panel.series = {bars, values, reach};
  for (const auto& [dash, text] : {std::pair{2, attribution_margin_key()},
                                   std::pair{3, attribution_simultaneous_margin_key()}}) {
    plot::Series entry;
    entry.source = plot::Source::key_only;
    entry.style = black(dash);
    entry.style.colour_before_width = true;
    entry.title = text;
    panel.series.push_back(entry);
  }
  const std::string script = write_gnuplot_figure(f, dir.string());
  f.title = pareto_title(t.algo, t.env);
  set_caption(f, pareto_caption(n, fx.effects.size(), legend(a.design)));
  return AttributionFigure{figure_of(f, dir.string()), script};
}

}  // namespace

std::string effect_label(const StudyDesign& design, const stats::EffectEstimate& e) {
  if (e.alias.effects.empty()) {
    return higher_order_column_label(stats::word_letters(e.alias.contrast));
  }
  const stats::EffectWord w = e.alias.effects[0];
  std::string out;
  for (int f = 0; f < static_cast<int>(design.factors.size()); ++f) {
    if (w >> f & 1U) out += (out.empty() ? "" : " × ") + factor_name(design, f);
  }
  if (e.alias.effects.size() > 1) out += aliased_suffix(e.alias.effects.size() - 1);
  return out;
}

std::string attribution_figure_id(const std::string& kind, const std::string& algo,
                                  const std::string& env) {
  return "attribution_" + kind + "_" + plot::figure_file_stem(algo + "_" + env);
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
