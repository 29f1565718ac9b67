#include "report/ablation_figure.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "harness/switch_catalog.h"
#include "report/figure_vocabulary.h"
#include "report/gnuplot_writer.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

constexpr int kBins = 20;        // histogram bins over the agents' score range
constexpr int kWidth = 672;      // canvas width [SVG px at 96 px/in]: a paper's text width, 7 in
constexpr int kRowHeight = 215;  // height of one row of panels [SVG px]
constexpr int kMaxColumns = 4;   // panels per row (the paper's four optimizations)

// True if `a` and `b` name the same level: equal numbers when both are numbers, else equal text.
bool same_level(const std::string& a, std::string_view b) {
  const std::string bs(b);
  char *ea = nullptr, *eb = nullptr;
  const double x = std::strtod(a.c_str(), &ea), y = std::strtod(bs.c_str(), &eb);
  if (!a.empty() && !bs.empty() && *ea == '\0' && *eb == '\0') return x == y;
  return a == bs;
}

// Ticks and range of a score axis from `lo` to `hi` [episode return]: about four ticks, in
// thousands ("2k") when the range reaches 2000.
void score_axis(double lo, double hi, std::vector<plot::Setting>& out) {
  const double raw = std::max(hi - lo, 1e-9) / 4.0;
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  double tic = 10.0 * p10;
  for (double f : {1.0, 2.0, 5.0}) {
    if (f * p10 >= raw * (1 - 1e-9)) {
      tic = f * p10;
      break;
    }
  }
  const double from = std::floor(lo / tic) * tic, to = std::ceil(hi / tic) * tic;
  const bool k = std::max(std::abs(from), std::abs(to)) >= 2000.0;
  std::vector<plot::Tick> tics;
  const int n = static_cast<int>(std::lround((to - from) / tic));
  for (int i = 0; i <= n; ++i) {
    const double x = from + i * tic;
    const std::string text = x == 0.0 ? std::string("0")
                             : k      ? fmt::format("{:g}k", x / 1000.0)
                                      : fmt::format("{:g}", x);
    tics.push_back({text, plot::num(x)});
  }
  out.push_back(plot::Ticks{plot::Axis::x, tics});
  out.push_back(
      plot::Range{plot::Axis::x, plot::num(from), plot::num(to > from ? to : from + tic)});
}

// The colour of level `label` at position `v`: on blue, off orange, others from the palette.
std::string level_color(const std::string& label, std::size_t v) {
  if (label == "on") return plot::kFigurePalette[0];
  if (label == "off") return plot::kFigurePalette[1];
  return plot::kFigurePalette[(2 + v) % 10];
}

}  // namespace

std::string toggle_title(const std::string& key) {
  const harness::SwitchEntry* s = harness::find_switch(key);
  if (s == nullptr) return key;
  std::string out(s->name);
  if (!out.empty()) out[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

std::string toggle_level(const std::string& key, const std::string& value) {
  const harness::SwitchEntry* s = harness::find_switch(key);
  if (s != nullptr && !s->levels.on.empty() && same_level(value, s->levels.on)) return "on";
  if (s != nullptr && !s->levels.off.empty() && same_level(value, s->levels.off)) return "off";
  return value;
}

AblationFigure write_ablation_figure(const AblationPanels& a, const std::string& score_name,
                                     const std::string& dir) {
  const double width = a.hi > a.lo ? (a.hi - a.lo) / kBins : 1.0;
  const double lo = a.hi > a.lo ? a.lo : a.lo - 0.5 * kBins;
  plot::FigureSpec f;
  int top = 1;  // the highest bin count [agents]
  for (const AblationPanel& p : a.panels) {
    for (std::size_t v = 0; v < p.values.size(); ++v) {
      std::vector<int> count(kBins, 0);
      for (double x : p.scores[v]) {
        ++count[std::clamp(static_cast<int>((x - lo) / width), 0, kBins - 1)];
      }
      top = std::max(top, *std::max_element(count.begin(), count.end()));
      plot::DataBlock& block = f.data.blocks.emplace_back();
      block.comments = {ablation_block_comment(p.toggle, p.values[v])};
      for (int b = 0; b < kBins; ++b) block.rows.push_back({lo + (b + 0.5) * width, count[b]});
    }
  }
  f.id = "ablation_" + plot::figure_file_stem(a.algo) + "_" + plot::figure_file_stem(a.env);

  const int panels = static_cast<int>(a.panels.size());
  const int columns = std::clamp(panels, 1, kMaxColumns);
  const int rows = std::max(1, (panels + columns - 1) / columns);
  const int height = 40 + kRowHeight * rows;
  // Plot areas in screen fractions: 62 px on the left for the y label and ticks, 34 px between
  // panels; per row 58 px above (title and key) and 40 px below (ticks and the shared x label).
  const double left = 62.0 / kWidth, right = 1.0 - 10.0 / kWidth, gap = 34.0 / kWidth;
  const double panel_w = (right - left - gap * (columns - 1)) / columns;
  f.canvas = {kWidth, height, 12};
  f.utf8 = true;
  f.multiplot = plot::Multiplot{ablation_multiplot_title(a.algo, a.env, a.lr_axis), 12};
  plot::TickStyle nomirror;
  nomirror.nomirror = true;
  plot::TickStyle tic_font;
  tic_font.font_px = 10;
  plot::Key key;
  key.h = plot::HAlign::left;
  key.v_first = true;
  key.text_left_of_sample = true;
  key.sample_length = 1;
  key.font_px = 10;
  key.spacing = 1.1;
  std::vector<plot::Setting> shared = {
      plot::FillStyle{0.5, true},
      plot::BarWidth{plot::num(width * 0.95)},
      plot::Grid{plot::Axis::y, "#dddddd"},
      plot::OpenBorder{},
      nomirror,
      tic_font,
      key,
      plot::Range{plot::Axis::y, plot::num(0), plot::num(std::ceil(top * 1.45))}};
  score_axis(lo, lo + kBins * width, shared);
  shared.push_back(plot::AxisLabel{plot::Axis::x, ablation_x_label(score_name), false,
                                   plot::Offset{0, 0.7}, 10});
  shared.push_back(plot::Label{99, ablation_y_label(),
                               plot::Point{plot::Coordinates::screen, plot::num(0.018),
                                           plot::Coordinates::screen, plot::num(0.5)},
                               plot::HAlign::center, 90.0, true, 11});
  std::size_t block = 0;
  for (int k = 0; k < panels; ++k) {
    const AblationPanel& p = a.panels[k];
    const int row = k / columns, column = k % columns;
    const double x0 = left + column * (panel_w + gap);
    const double row_top = 1.0 - (40.0 + row * kRowHeight) / height;
    plot::Panel& out = f.panels.emplace_back();
    if (k == 0) out.settings = shared;
    out.settings.push_back(
        plot::Margins{plot::decimals(x0, 4), plot::decimals(x0 + panel_w, 4),
                      plot::decimals(row_top - 28.0 / height, 4),
                      plot::decimals(row_top - (kRowHeight - 42.0) / height, 4)});
    out.settings.push_back(plot::Title{toggle_title(p.toggle), false, plot::Offset{0, -0.4}, 11});
    for (std::size_t v = 0; v < p.values.size(); ++v) {
      const std::string level = toggle_level(p.toggle, p.values[v]);
      plot::Series bars;
      bars.block = block++;
      bars.columns = plot::columns({1, 2});
      bars.kind = plot::Kind::bars;
      bars.style.colour = level_color(level, v);
      bars.title = ablation_bars_key(level, p.scores[v].size());
      out.series.push_back(bars);
    }
    if (k == 0) out.after = {plot::Hide{plot::Element::label, 99}};
  }
  const std::string script = write_gnuplot_figure(f, dir);

  std::string levels;
  for (const AblationPanel& p : a.panels) {
    std::string on, off;
    for (const std::string& v : p.values) {
      const std::string level = toggle_level(p.toggle, v);
      if (level == "on") on = v;
      if (level == "off") off = v;
    }
    if (!on.empty() && !off.empty() && (on != "true" || off != "false")) {
      levels += ablation_levels_item(p.toggle, on, off, levels.empty());
    }
  }
  f.title = ablation_figure_title(a.algo, a.env);
  set_caption(f, ablation_caption(a.best.size(), a.lr_axis, a.agents, score_name, levels));
  return AblationFigure{figure_of(f, dir), script};
}

}  // namespace codelevel::report
