#include "report/forest_plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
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

// A single-quoted gnuplot string.
std::string gq(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// A number for a data file; NaN (which gnuplot skips) when absent.
std::string num(std::optional<double> v) {
  return v && std::isfinite(*v) ? fmt::format("{:.6g}", *v) : std::string("NaN");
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

// The data file of `panels` (one block per panel; y = row position, ours above the paper's).
std::string panel_data(const std::vector<Panel>& panels) {
  std::ostringstream d;
  for (const Panel& p : panels) {
    d << "# " << p.title << "\n# y_ours ours lo hi y_paper paper lo hi\n";
    const int n = static_cast<int>(p.rows.size());
    for (int i = 0; i < n; ++i) {
      const Row& r = p.rows[i];
      const double y = n - 1 - i;
      d << y + 0.17 << ' ' << num(r.ours) << ' ' << num(r.lo) << ' ' << num(r.hi) << ' ' << y - 0.17
        << ' ' << num(r.paper) << ' ' << num(r.plo) << ' ' << num(r.phi) << '\n';
    }
    d << "\n\n";
  }
  return d.str();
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
std::string panel_x_axis(const Panel& p) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Row& r : p.rows) {
    for (const std::optional<double>& v : {r.ours, r.lo, r.hi, r.paper, r.plo, r.phi}) {
      if (v && std::isfinite(*v)) {
        lo = std::min(lo, *v);
        hi = std::max(hi, *v);
      }
    }
  }
  if (!std::isfinite(lo)) return "set autoscale x\nset xtics autofreq\n";
  const double tic = nice_tic(hi - lo);
  const double from = std::floor(lo / tic) * tic, to = std::ceil(hi / tic) * tic;
  return fmt::format("set xrange [{:g}:{:g}]\nset xtics {:g}\n", from, to == from ? to + tic : to,
                     tic);
}

// The gnuplot script drawing `panels` stacked in one column, with one key on top.
std::string panel_script(const std::string& id, const std::vector<Panel>& panels,
                         const std::string& xlabel, const std::string& ours_key, bool any_differs) {
  int rows = 0;
  for (const Panel& p : panels) rows += static_cast<int>(p.rows.size());
  const int titles = panels.size() > 1 ? static_cast<int>(panels.size()) : 0;
  const int height = 66 + 58 + kRowHeight * rows + 22 * titles + kGap * (panels.size() - 1);
  std::ostringstream gp;
  gp << "set terminal svg size " << kWidth << ',' << height
     << " dynamic enhanced font 'Helvetica,11' background rgb 'white'\n";
  gp << "set output " << gq(id + ".svg") << "\n";
  // Fractions of the canvas: the top 66 px hold the key (three rows), the bottom the x label.
  const double top = 1.0 - 66.0 / height, bottom = 52.0 / height;
  const double gap = static_cast<double>(kGap) / height;
  gp << "set multiplot\n";
  gp << "set grid xtics lc rgb '#dddddd'\nset border 3\nset tics nomirror\nset ytics scale 0\n";
  gp << "set bars 0.6\nset tics font ',10'\n";
  // The left margin holds the longest row label (with its " *").
  std::size_t longest = 0;
  for (const Panel& p : panels) {
    for (const Row& r : p.rows) longest = std::max(longest, r.label.size() + (r.differs ? 2 : 0));
  }
  const double left = std::clamp((kLabelCharWidth * longest + 14.0) / kWidth, 0.2, 0.5);
  gp << fmt::format("set lmargin at screen {:.3f}\nset rmargin at screen 0.96\n", left);
  // Each panel's height is proportional to its rows, titles above each of several panels.
  const double usable = top - bottom - gap * (panels.size() - 1);
  const double per_row = usable / (rows + titles * 22.0 / kRowHeight);
  double y_top = top;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    const int n = static_cast<int>(p.rows.size());
    const double title_h = titles ? per_row * 22.0 / kRowHeight : 0.0;
    const double y_bottom = y_top - title_h - per_row * n;
    gp << fmt::format("set tmargin at screen {:.4f}\nset bmargin at screen {:.4f}\n",
                      y_top - title_h, y_bottom);
    gp << "set yrange [-0.6:" << n - 0.4 << "]\nset ytics (";
    for (int i = 0; i < n; ++i) {
      gp << (i ? ", " : "") << gq(p.rows[i].label + (p.rows[i].differs ? " *" : "")) << ' '
         << n - 1 - i;
    }
    gp << ")\n" << panel_x_axis(p);
    if (titles) {
      gp << "set title " << gq(p.title) << " noenhanced offset 0,-0.6 font ',10'\n";
    } else {
      gp << "unset title\n";
    }
    const bool last = k + 1 == panels.size();
    gp << "set xlabel " << (last ? gq(xlabel) : std::string("''")) << " noenhanced\n";
    if (k == 0) {
      gp << "set key at screen 0.5, screen " << 1.0 - 4.0 / height
         << " center top vertical noenhanced samplen 1 font ',10'\n";
    } else {
      gp << "unset key\n";
    }
    const std::string file = gq(id + ".dat");
    gp << "plot " << file << " index " << k << " using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 "
       << "lc rgb " << gq(kOurs) << " title " << gq(ours_key) << ", \\\n     " << file << " index "
       << k << " using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb " << gq(kPaper)
       << " title 'paper'";
    if (k == 0 && any_differs) gp << ", \\\n     keyentry title '* disjoint'";
    gp << "\n";
    y_top = y_bottom - gap;
  }
  gp << "unset multiplot\n";
  return gp.str();
}

// "n=80", or "n=48-80" when the cells' agent counts differ.
std::string agents_text(std::size_t lo, std::size_t hi) {
  return lo == hi ? fmt::format("n={}", lo) : fmt::format("n={}-{}", lo, hi);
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
  write_file_atomically((dir / (id + ".dat")).string(), panel_data(panels));
  const std::string ours_key =
      n_hi == 0 ? std::string("ours") : "ours (" + agents_text(n_lo, n_hi) + ")";
  const std::string xlabel =
      std::string(stats::score_name(r.options.score)) + " score (mean episode return)";
  write_file_atomically((dir / (id + ".gp")).string(),
                        panel_script(id, panels, xlabel, ours_key, differs > 0));
  const stats::BootstrapParams& b = r.options.bootstrap;
  Figure f{id, "Ours against the paper's " + study.paper_table + ", cell by cell",
           fmt::format("Per task, one row per algorithm: our mean {} score (blue circle) with its "
                       "{:g}% {} bootstrap CI over agents ({} resamples), and the paper's printed "
                       "mean (orange square) with its printed {:g}% CI. * marks the {} of {} cells "
                       "whose CIs do not overlap (the results table's \"ours higher\" or \"ours "
                       "lower\"). Each task has its own x axis.",
                       stats::score_name(r.options.score), b.confidence * 100,
                       stats::ci_method_name(b.method), b.resamples,
                       r.paper ? r.paper->confidence * 100 : 95.0, differs, cells),
           (dir / (id + ".svg")).string(), false};
  return ForestPlot{f, id + ".gp"};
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
    row.label = metric_display_name(m.metric) + " " + m.env;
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
  write_file_atomically((dir / (id + ".dat")).string(), panel_data({panel}));
  write_file_atomically(
      (dir / (id + ".gp")).string(),
      panel_script(id, {panel}, "max |contrast| (mean episode return)", "ours", differs > 0));
  Figure f{id, "AAI and ACLI against the paper's printed values",
           fmt::format("Per task, AAI = max(|PPO - TRPO+|, |PPO-M - TRPO|) and ACLI = max(|PPO - "
                       "PPO-M|, |TRPO+ - TRPO|): ours (blue circle) with its {:g}% interval (the "
                       "projection of its two contrasts' Welch intervals) and the paper's printed "
                       "value (orange square; the paper prints no interval). * marks the {} of {} "
                       "metrics whose test of ours minus the paper's (both sides' errors) finds a "
                       "difference.",
                       confidence * 100, differs, compared),
           (dir / (id + ".svg")).string(), false};
  return ForestPlot{f, id + ".gp"};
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
