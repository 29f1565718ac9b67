#include "report/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "report/ablation_figure.h"
#include "report/attribution_figures.h"
#include "report/figure_vocabulary.h"
#include "report/forest_plot.h"
#include "report/gnuplot_writer.h"
#include "report/text_format.h"
#include "report/trust_region_figure.h"

namespace codelevel::report {

namespace {

namespace fs = std::filesystem;

void write_file(const fs::path& p, const std::string& text) {
  write_file_atomically(p.string(), text);
}

struct Pending {
  Figure figure;
  std::string script;  // .gp file name
};

// An x axis of env steps read in thousands or millions: ticks like 0.2M ... 1M.
struct StepAxis {
  double scale = 1.0;  // env steps per axis unit (1, 1e3 or 1e6)
  std::string suffix;  // "", "k" or "M"
  double tic = 1.0;    // tick interval [axis units]
  double upper = 1.0;  // right end of the axis, a multiple of tic [axis units]
};

// The axis of a plot whose largest x is `max_steps` env steps: about five ticks from 0.
StepAxis step_axis(double max_steps) {
  StepAxis a;
  if (max_steps >= 2e5) {
    a.scale = 1e6;
    a.suffix = "M";
  } else if (max_steps >= 2e2) {
    a.scale = 1e3;
    a.suffix = "k";
  }
  const double m = std::max(max_steps / a.scale, 1e-9);
  const double raw = m / 5.0;
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    a.tic = f * p10;
    if (a.tic >= raw * (1 - 1e-9)) break;
  }
  a.upper = std::ceil(m / a.tic - 1e-6) * a.tic;
  return a;
}

// The ticks ("0", "0.2M", ... "1M") of `a`.
std::vector<plot::Tick> step_ticks(const StepAxis& a) {
  std::vector<plot::Tick> tics;
  const int n = static_cast<int>(std::lround(a.upper / a.tic));
  for (int i = 0; i <= n; ++i) {
    const double x = i * a.tic;
    tics.push_back({i ? fmt::format("{:g}{}", x, a.suffix) : std::string("0"), plot::num(x)});
  }
  return tics;
}

// One band (columns lo, hi) and its line (column y) of data block `block`, read at x column
// `x`, in `colour`; the line is drawn as `kind` and named `title` in the key.
void band_and_line(std::vector<plot::Series>& out, std::size_t block, const plot::Column& x, int lo,
                   int y, const std::string& colour, plot::Kind kind, const std::string& title) {
  plot::Series band;
  band.block = block;
  band.columns = {x, plot::Column{lo}, plot::Column{lo + 1}};
  band.kind = plot::Kind::band;
  band.style.colour = colour;
  out.push_back(band);
  plot::Series line;
  line.block = block;
  line.columns = {x, plot::Column{y}};
  line.kind = kind;
  line.style.width = 2;
  line.style.colour = colour;
  line.style.colour_before_width = true;
  line.title = title;
  out.push_back(line);
}

// Learning curves of every row on one env (StudyReport::learning_curves).
std::optional<Pending> learning_curves(const StudyReport& r, const EnvCurves& curves,
                                       const fs::path& dir) {
  const std::string& env = curves.env;
  plot::FigureSpec spec;
  spec.id = "learning_" + plot::figure_file_stem(env);
  spec.canvas = {640, 420, 12};
  plot::Panel panel;
  double max_steps = 0.0;
  for (const LearningCurve& c : curves.curves) {
    for (const CurvePoint& p : c.points) {
      max_steps = std::max(max_steps, static_cast<double>(p.env_steps));
    }
  }
  const StepAxis axis = step_axis(max_steps);
  const plot::Column x{1, axis.scale, std::nullopt, std::nullopt};
  std::size_t k = 0;
  for (const LearningCurve& c : curves.curves) {
    plot::DataBlock block{{cell_string(c.summary->cell->key)}, {}};
    for (const CurvePoint& p : c.points) block.rows.push_back({p.env_steps, p.mean, p.lo, p.hi});
    spec.data.blocks.push_back(std::move(block));
    band_and_line(panel.series, k, x, 3, 2, plot::algo_color(c.algo, k), plot::Kind::lines,
                  learning_curve_key(c.label, c.summary->cell->finished.size()));
    ++k;
  }
  if (k == 0) return std::nullopt;
  plot::Key key;
  key.h = plot::HAlign::left;
  key.font_px = 11;
  panel.settings = {
      plot::Title{learning_panel_title(env)},
      plot::AxisLabel{plot::Axis::x, learning_x_label()},
      plot::AxisLabel{plot::Axis::y, learning_y_label()},
      plot::Grid{},
      plot::Ticks{plot::Axis::x, step_ticks(axis)},
      plot::Range{plot::Axis::x, plot::num(0), plot::num(axis.upper)},
      key,
      plot::FillStyle{0.2, true},
  };
  spec.panels = {panel};
  spec.title = learning_title(env);
  set_caption(spec, learning_caption(r.options.bootstrap, r.options.max_curve_points));
  const std::string script = write_gnuplot_figure(spec, dir.string());
  return Pending{figure_of(spec, dir.string()), script};
}

// The performance profiles of the study's aggregates (rliable's score distributions).
std::optional<Pending> performance_profile(const StudyReport& r, const fs::path& dir) {
  const StudyAggregates& a = r.aggregates;
  plot::FigureSpec spec;
  spec.id = "performance_profile";
  spec.canvas = {672, 440, 12};
  plot::Panel panel;
  std::size_t k = 0;
  for (const AlgoAggregate& g : a.algos) {
    if (g.profile.empty()) continue;
    plot::DataBlock block{{g.algo}, {}};
    for (std::size_t i = 0; i < a.thresholds.size(); ++i) {
      block.rows.push_back({a.thresholds[i], g.profile[i], g.profile_lo[i], g.profile_hi[i]});
    }
    spec.data.blocks.push_back(std::move(block));
    band_and_line(panel.series, k, plot::Column{1}, 3, 2, plot::algo_color(g.algo, k),
                  plot::Kind::steps, profile_key(g.algo, g.agents));
    ++k;
  }
  if (k == 0) return std::nullopt;
  panel.settings = {
      plot::Title{profile_panel_title(a.envs.size())},
      plot::Encoding{},
      plot::AxisLabel{plot::Axis::x, profile_x_label()},
      plot::AxisLabel{plot::Axis::y, profile_y_label()},
      plot::Grid{},
      plot::Range{plot::Axis::y, plot::num(0), plot::num(1)},
      plot::Autoscale{plot::Axis::x, true},
      plot::Key{},
      plot::FillStyle{0.2, true},
  };
  spec.panels = {panel};
  std::string norm;
  for (std::size_t t = 0; t < a.envs.size(); ++t) {
    norm += profile_normalisation_item(a.envs[t], a.random[t], a.one[t], t == 0);
  }
  spec.title = profile_title();
  set_caption(spec, profile_caption(r.options.score, r.options.bootstrap.confidence,
                                    a.profile_resamples, norm));
  const std::string script = write_gnuplot_figure(spec, dir.string());
  return Pending{figure_of(spec, dir.string()), script};
}

// Sets the CreationDate of the PDF at `path` to 1970-01-01 00:00:00 in place (same length, so
// its cross-reference offsets hold), so that a regenerated figure is byte-identical.
void fix_pdf_date(const fs::path& path) {
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string key = "/CreationDate (D:";
  const std::size_t at = bytes.find(key);
  if (at == std::string::npos || at + key.size() + 14 > bytes.size()) return;
  const std::size_t from = at + key.size();
  if (!std::all_of(bytes.begin() + from, bytes.begin() + from + 14,
                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    return;
  }
  bytes.replace(from, 14, "19700101000000");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

}  // namespace

Figure figure_of(const plot::FigureSpec& spec, const std::string& dir) {
  Figure f;
  f.id = spec.id;
  f.title = spec.title;
  f.caption = spec.caption;
  f.legend = spec.legend;
  f.svg_path = (fs::path(dir) / (spec.id + ".svg")).string();
  return f;
}

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool gnuplot_pdf_available() {
  return gnuplot_available() &&
         std::system("gnuplot -e 'set terminal' 2>&1 | grep -qw pdfcairo") == 0;
}

FigureSet write_figures(const StudyReport& report, const FigureOptions& options) {
  FigureSet set;
  const fs::path dir = options.out_dir;
  fs::create_directories(dir);
  std::vector<Pending> pending;
  const Study& d = report.results->study;
  const std::vector<FigureDeclaration>& declared = report.declaration.figures;
  for (std::size_t i = 0; i < declared.size(); ++i) {
    switch (declared[i].kind) {
      case FigureKind::learning_curves:
        for (const EnvCurves& curves : report.learning_curves) {
          if (auto p = learning_curves(report, curves, dir)) pending.push_back(*p);
        }
        break;
      case FigureKind::performance_profile:
        if (auto p = performance_profile(report, dir)) pending.push_back(*p);
        break;
      case FigureKind::trust_region:
        for (const std::string& env : d.envs) {
          for (const char* batch : {"train", "heldout"}) {
            const TrustRegionPanels panels =
                build_trust_region_panels(report.summaries, env, batch);
            if (panels.series.empty()) continue;
            TrustRegionFigure f = write_trust_region_figure(
                panels, std::string(stats::score_name(report.options.score)), dir.string());
            pending.push_back(Pending{std::move(f.figure), std::move(f.script)});
          }
        }
        break;
      case FigureKind::ablation:
        for (const AblationPanels& a : report.ablations) {
          if (a.figure != i) continue;
          AblationFigure f = write_ablation_figure(
              a, std::string(stats::score_name(report.options.score)), dir.string());
          pending.push_back(Pending{std::move(f.figure), std::move(f.script)});
        }
        break;
      case FigureKind::attribution:
        for (AttributionFigure& f : attribution_figures(report, dir.string())) {
          pending.push_back(Pending{std::move(f.figure), std::move(f.script)});
        }
        break;
      case FigureKind::paper_table:
        for (ForestPlot& f : forest_plots(report, dir.string())) {
          pending.push_back(Pending{std::move(f.figure), std::move(f.script)});
        }
        break;
    }
  }
  if (!options.run_gnuplot) {
    set.status = figures_status_not_rendered();
  } else if (!gnuplot_available()) {
    set.status = figures_status_no_gnuplot(dir.string());
  } else {
    int ok = 0, pdfs = 0;
    const bool pdf = gnuplot_pdf_available();
    for (Pending& p : pending) {
      const std::string cmd =
          "cd '" + dir.string() + "' && gnuplot '" + p.script + "' >'" + p.figure.id + ".log' 2>&1";
      p.figure.rendered = std::system(cmd.c_str()) == 0 && fs::exists(p.figure.svg_path);
      ok += p.figure.rendered;
      if (pdf && p.figure.rendered) {
        // The PDF's script is the SVG's with the terminal swapped; it is not kept. The PDF's
        // creation date is fixed (fix_pdf_date), so a regenerated figure is byte-identical.
        const std::string pdf_name = p.figure.id + ".pdf";
        const fs::path script = dir / (p.figure.id + ".pdf.gp");
        std::ostringstream svg_script;
        svg_script << std::ifstream(dir / p.script).rdbuf();
        write_file(script, pdf_script(svg_script.str(), pdf_name));
        const std::string pdf_cmd = "cd '" + dir.string() + "' && gnuplot '" + p.figure.id +
                                    ".pdf.gp' >>'" + p.figure.id + ".log' 2>&1";
        const fs::path pdf_path = dir / pdf_name;
        p.figure.pdf_rendered = std::system(pdf_cmd.c_str()) == 0 && fs::exists(pdf_path);
        if (p.figure.pdf_rendered) {
          fix_pdf_date(pdf_path);
          p.figure.pdf_path = pdf_path.string();
        }
        pdfs += p.figure.pdf_rendered;
        std::error_code ec;
        fs::remove(script, ec);
      }
      // gnuplot's messages are kept only when it said something.
      std::error_code ec;
      const fs::path log = dir / (p.figure.id + ".log");
      if (fs::file_size(log, ec) == 0 && !ec) fs::remove(log, ec);
    }
    set.status = figures_status_rendered(ok, pending.size(), dir.string(), pdf, pdfs);
  }
  for (Pending& p : pending) set.figures.push_back(std::move(p.figure));
  return set;
}

}  // namespace codelevel::report
