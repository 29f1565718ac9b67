#include "report/forest_plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "report/figure_vocabulary.h"
#include "report/gnuplot_writer.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

namespace fs = std::filesystem;

const char* kOurs = "#1f77b4";   // blue: our mean and CI
const char* kPaper = "#d95f02";  // orange: the paper's

// Width of every forest plot [SVG px at 96 px/in]: a two-column paper's column, 3.33 in.
constexpr int kWidth = 320;
// Height of one row of a forest plot [SVG px].
constexpr int kRowHeight = 24;
// Space between two panels [SVG px]: the upper one's tick labels and the lower one's title.
constexpr int kGap = 30;
// Width of one character of a row label at the tick font (10 px Helvetica) [SVG px], generous.
constexpr double kLabelCharWidth = 5.8;

// A value of a data file; missing (which gnuplot skips) when absent or not finite.
plot::Cell cell(std::optional<double> v) {
  if (v && std::isfinite(*v)) return *v;
  return plot::Missing{};
}

// One row of a forest plot: our estimate and the paper's.
struct Row {
  std::string label;                      // y tic label
  std::optional<double> ours, lo, hi;     // our value and CI, score units
  std::optional<double> paper, plo, phi;  // the paper's value and CI (point: lo = hi = value)
  bool differs = false;                   // the CIs (or the printed point and ours) disjoint
};

// One panel: a title and its rows, top first.
struct Panel {
  std::string title;
  std::vector<Row> rows;
};

// The data of `panels` (one block per panel; y = row position, ours above the paper's).
plot::Data panel_data(const std::vector<Panel>& panels) {
  plot::Data d;
  for (const Panel& p : panels) {
    plot::DataBlock& block = d.blocks.emplace_back();
    block.comments = {p.title, forest_block_columns()};
    const int n = static_cast<int>(p.rows.size());
    for (int i = 0; i < n; ++i) {
      const Row& r = p.rows[i];
      const double y = n - 1 - i;
      block.rows.push_back({y + 0.17, cell(r.ours), cell(r.lo), cell(r.hi), y - 0.17, cell(r.paper),
                            cell(r.plo), cell(r.phi)});
    }
  }
  return d;
}

// A tick interval of about four ticks over `range` (1, 2 or 5 times a power of ten).
double nice_tic(double range) {
  const double raw = std::max(range, 1e-9) / 4.0;
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0}) {
    if (f * p10 >= raw * (1 - 1e-9)) return f * p10;
  }
  return 10.0 * p10;
}

// The x range and ticks of a panel: from its smallest to its largest interval end, widened to
// whole ticks.
void panel_x_axis(const Panel& p, std::vector<plot::Setting>& out) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Row& r : p.rows) {
    for (const std::optional<double>& v : {r.ours, r.lo, r.hi, r.paper, r.plo, r.phi}) {
      if (v && std::isfinite(*v)) {
        lo = std::min(lo, *v);
        hi = std::max(hi, *v);
      }
    }
  }
  if (!std::isfinite(lo)) {
    out.push_back(plot::Autoscale{plot::Axis::x});
    out.push_back(plot::Ticks{plot::Axis::x, plot::AutoTicks{}});
    return;
  }
  const double tic = nice_tic(hi - lo);
  const double from = std::floor(lo / tic) * tic, to = std::ceil(hi / tic) * tic;
  out.push_back(plot::Range{plot::Axis::x, plot::num(from), plot::num(to == from ? to + tic : to)});
  out.push_back(plot::Ticks{plot::Axis::x, plot::num(tic)});
}

// One row of error bars per data row of block `block` (x, y, lo, hi in `cols`): a marker of
// point type `pt` and size `ps` in `colour`, named `title`.
plot::Series error_bars(std::size_t block, std::initializer_list<int> cols, int pt, double ps,
                        const char* colour, const std::string& title) {
  plot::Series s;
  s.block = block;
  s.columns = plot::columns(cols);
  s.kind = plot::Kind::xerror_bars;
  s.style.point_type = pt;
  s.style.point_size = ps;
  s.style.width = 1.5;
  s.style.colour = colour;
  s.title = title;
  return s;
}

// The figure of `panels` stacked in one column, with one key on top.
plot::FigureSpec panel_figure(const std::string& id, const std::vector<Panel>& panels,
                              const std::string& xlabel, const std::string& ours_key,
                              bool any_differs) {
  int rows = 0;
  for (const Panel& p : panels) rows += static_cast<int>(p.rows.size());
  const int titles = panels.size() > 1 ? static_cast<int>(panels.size()) : 0;
  const int height = 66 + 58 + kRowHeight * rows + 22 * titles + kGap * (panels.size() - 1);
  plot::FigureSpec f;
  f.id = id;
  f.canvas = {kWidth, height, 11};
  f.multiplot = plot::Multiplot{};
  f.data = panel_data(panels);
  // Fractions of the canvas: the top 66 px hold the key (three rows), the bottom the x label.
  const double top = 1.0 - 66.0 / height, bottom = 52.0 / height;
  const double gap = static_cast<double>(kGap) / height;
  // The left margin holds the longest row label (with its " *").
  std::size_t longest = 0;
  for (const Panel& p : panels) {
    for (const Row& r : p.rows) longest = std::max(longest, r.label.size() + (r.differs ? 2 : 0));
  }
  const double left = std::clamp((kLabelCharWidth * longest + 14.0) / kWidth, 0.2, 0.5);
  plot::TickStyle nomirror;
  nomirror.nomirror = true;
  plot::TickStyle no_ytic_marks;
  no_ytic_marks.axis = plot::Axis::y;
  no_ytic_marks.scale = 0;
  plot::TickStyle tic_font;
  tic_font.font_px = 10;
  plot::Margins sides;
  sides.left = plot::decimals(left, 3);
  sides.right = plot::num(0.96);
  const std::vector<plot::Setting> shared = {plot::Grid{plot::Axis::x, "#dddddd"},
                                             plot::OpenBorder{},
                                             nomirror,
                                             no_ytic_marks,
                                             plot::ErrorBarEnds{0.6},
                                             tic_font,
                                             sides};
  // Each panel's height is proportional to its rows, titles above each of several panels.
  const double usable = top - bottom - gap * (panels.size() - 1);
  const double per_row = usable / (rows + titles * 22.0 / kRowHeight);
  double y_top = top;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    plot::Panel& out = f.panels.emplace_back();
    if (k == 0) out.settings = shared;
    const int n = static_cast<int>(p.rows.size());
    const double title_h = titles ? per_row * 22.0 / kRowHeight : 0.0;
    const double y_bottom = y_top - title_h - per_row * n;
    plot::Margins tb;
    tb.top = plot::decimals(y_top - title_h, 4);
    tb.bottom = plot::decimals(y_bottom, 4);
    out.settings.push_back(tb);
    out.settings.push_back(plot::Range{plot::Axis::y, plot::num(-0.6), plot::num(n - 0.4)});
    std::vector<plot::Tick> ytics;
    for (int i = 0; i < n; ++i) {
      ytics.push_back({forest_row_tick(p.rows[i].label, p.rows[i].differs), plot::num(n - 1 - i)});
    }
    out.settings.push_back(plot::Ticks{plot::Axis::y, ytics});
    panel_x_axis(p, out.settings);
    if (titles) {
      out.settings.push_back(plot::Title{p.title, false, plot::Offset{0, -0.6}, 10});
    } else {
      out.settings.push_back(plot::Hide{plot::Element::title});
    }
    const bool last = k + 1 == panels.size();
    plot::AxisLabel x{plot::Axis::x, last ? xlabel : std::string()};
    x.markup = false;
    out.settings.push_back(x);
    if (k == 0) {
      plot::Key key;
      key.at = plot::Point{plot::Coordinates::screen, plot::num(0.5), plot::Coordinates::screen,
                           plot::num(1.0 - 4.0 / height)};
      key.h = plot::HAlign::center;
      key.horizontal = false;
      key.sample_length = 1;
      key.font_px = 10;
      out.settings.push_back(key);
    } else {
      out.settings.push_back(plot::Hide{plot::Element::key});
    }
    out.series.push_back(error_bars(k, {2, 1, 3, 4}, 7, 0.7, kOurs, ours_key));
    out.series.push_back(error_bars(k, {6, 5, 7, 8}, 5, 0.6, kPaper, forest_paper_key()));
    if (k == 0 && any_differs) {
      plot::Series disjoint;
      disjoint.source = plot::Source::key_only;
      disjoint.kind = plot::Kind::key_text;
      disjoint.title = forest_disjoint_key();
      out.series.push_back(disjoint);
    }
    y_top = y_bottom - gap;
  }
  return f;
}

// The forest plot of every cell with a paper value, one panel per task.
std::optional<ForestPlot> cells_plot(const StudyReport& r, const fs::path& dir) {
  const Study& study = r.results->study;
  std::vector<Panel> panels(study.envs.size());
  for (std::size_t e = 0; e < study.envs.size(); ++e) panels[e].title = study.envs[e];
  std::size_t n_lo = SIZE_MAX, n_hi = 0;
  int differs = 0, cells = 0;
  for (const TableCell& c : r.table_cells()) {
    const std::optional<stats::PaperCell>& paper = r.paper_cells[c.summary];
    if (!paper) continue;
    const CellSummary& s = r.summaries[c.summary];
    Row row;
    row.label = c.row->label;
    row.ours = s.mean;
    if (s.ci) {
      row.lo = s.ci->lo;
      row.hi = s.ci->hi;
      n_lo = std::min(n_lo, s.ci->n);
      n_hi = std::max(n_hi, s.ci->n);
    }
    row.paper = paper->mean;
    row.plo = paper->ci_lo.value_or(paper->mean);
    row.phi = paper->ci_hi.value_or(paper->mean);
    const std::optional<PaperComparison>& cmp = r.comparisons[c.summary];
    row.differs = cmp && (cmp->verdict == Verdict::higher || cmp->verdict == Verdict::lower);
    differs += row.differs;
    ++cells;
    panels[c.env].rows.push_back(row);
  }
  std::erase_if(panels, [](const Panel& p) { return p.rows.empty(); });
  if (panels.empty()) return std::nullopt;
  const std::string id = "forest_" + study.name;
  plot::FigureSpec f = panel_figure(id, panels, forest_cells_x_label(r.options.score),
                                    forest_ours_key(n_lo, n_hi), differs > 0);
  f.title = forest_cells_title(study.paper_table);
  set_caption(f, forest_cells_caption(r.options.score, r.options.bootstrap,
                                      r.paper ? r.paper->confidence : 0.95, differs, cells));
  const std::string script = write_gnuplot_figure(f, dir.string());
  return ForestPlot{figure_of(f, dir.string()), script};
}

// The forest plot of AAI/ACLI, one row per task and metric.
std::optional<ForestPlot> metrics_plot(const StudyReport& r, const fs::path& dir) {
  Panel panel;
  int differs = 0, compared = 0;
  double confidence = r.options.bootstrap.confidence;
  for (const MetricRow& m : r.metrics) {
    if (!m.ours && !m.paper_printed) continue;
    if (m.ours) confidence = m.ours->confidence;
    Row row;
    row.label = forest_metric_row_label(metric_display_name(m.metric), m.env);
    if (m.ours) {
      row.ours = m.ours->value;
      row.lo = m.ours->lo;
      row.hi = m.ours->hi;
    }
    row.paper = m.paper_printed;
    row.plo = m.paper_printed;
    row.phi = m.paper_printed;
    row.differs = m.verdict == Verdict::higher || m.verdict == Verdict::lower;
    differs += row.differs;
    compared += m.verdict != Verdict::not_resolved;
    panel.rows.push_back(row);
  }
  if (panel.rows.empty()) return std::nullopt;
  const std::string id = "forest_" + r.results->study.name + "_metrics";
  plot::FigureSpec f =
      panel_figure(id, {panel}, forest_metrics_x_label(), forest_ours_key(0, 0), differs > 0);
  f.title = forest_metrics_title();
  set_caption(f, forest_metrics_caption(confidence, differs, compared));
  const std::string script = write_gnuplot_figure(f, dir.string());
  return ForestPlot{figure_of(f, dir.string()), script};
}

}  // namespace

std::vector<ForestPlot> forest_plots(const StudyReport& report, const std::string& dir) {
  std::vector<ForestPlot> out;
  if (!report.paper) return out;
  if (auto p = cells_plot(report, dir)) out.push_back(std::move(*p));
  if (auto p = metrics_plot(report, dir)) out.push_back(std::move(*p));
  return out;
}

}  // namespace codelevel::report
