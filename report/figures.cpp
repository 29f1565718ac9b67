#include "report/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "report/ablation_figure.h"
#include "report/attribution_figures.h"
#include "report/forest_plot.h"
#include "report/gnuplot_text.h"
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

// The gnuplot lines of `a`: the ticks ("0", "0.2M", ... "1M") and range of x.
std::string step_axis_script(const StepAxis& a) {
  std::string tics;
  const int n = static_cast<int>(std::lround(a.upper / a.tic));
  for (int i = 0; i <= n; ++i) {
    const double x = i * a.tic;
    tics += fmt::format("{}'{}' {:g}", i ? ", " : "",
                        i ? fmt::format("{:g}{}", x, a.suffix) : std::string("0"), x);
  }
  return fmt::format("set xtics ({})\nset xrange [0:{:g}]\n", tics, a.upper);
}

// Learning curves of every row on one env (StudyReport::learning_curves).
std::optional<Pending> learning_curves(const StudyReport& r, const EnvCurves& curves,
                                       const fs::path& dir) {
  const std::string& env = curves.env;
  std::ostringstream data;
  std::vector<std::pair<std::string, std::string>> series;  // label, color
  std::size_t k = 0;
  double max_steps = 0.0;
  for (const LearningCurve& c : curves.curves) {
    data << "# " << cell_string(c.summary->cell->key) << "\n";
    for (const CurvePoint& p : c.points) {
      data << p.env_steps << ' ' << p.mean << ' ' << p.lo << ' ' << p.hi << '\n';
      max_steps = std::max(max_steps, static_cast<double>(p.env_steps));
    }
    data << "\n\n";
    series.emplace_back(c.label + fmt::format(" (n={})", c.summary->cell->finished.size()),
                        algo_color(c.algo, k++));
  }
  if (series.empty()) return std::nullopt;
  const std::string id = "learning_" + figure_file_stem(env);
  write_file(dir / (id + ".dat"), data.str());
  std::ostringstream gp;
  const StepAxis axis = step_axis(max_steps);
  const std::string x = fmt::format("($1/{:g})", axis.scale);
  gp << svg_terminal(640, 420) << "set output " << gnuplot_quote(id + ".svg") << "\n";
  gp << "set title " << gnuplot_quote(env + ": mean over agents of the per-iteration mean return")
     << " noenhanced\n";
  gp << "set xlabel 'env steps'\nset ylabel 'mean episode return'\nset grid\n"
     << step_axis_script(axis);
  gp << "set key left top noenhanced font ',11'\nset style fill transparent solid 0.2 noborder\n";
  gp << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    gp << (i ? ", \\\n     " : "") << gnuplot_quote(id + ".dat") << " index " << i << " using " << x
       << ":3:4 with filledcurves fc rgb " << gnuplot_quote(series[i].second)
       << " notitle, \\\n     " << gnuplot_quote(id + ".dat") << " index " << i << " using " << x
       << ":2 with lines lc rgb " << gnuplot_quote(series[i].second) << " lw 2 title "
       << gnuplot_quote(series[i].first);
  }
  gp << "\n";
  write_file(dir / (id + ".gp"), gp.str());
  Figure f{
      id, "Learning curves, " + env,
      fmt::format("Mean over agents of each iteration's mean episode return against env "
                  "steps (iterations where no episode finished are skipped per agent). "
                  "The band is a pointwise {:g}% {} bootstrap ({} resamples, seed {}) at about {} "
                  "points per curve: each point's interval alone, not the whole curve at once.",
                  r.options.bootstrap.confidence * 100,
                  stats::ci_method_name(r.options.bootstrap.method), r.options.bootstrap.resamples,
                  r.options.bootstrap.seed, r.options.max_curve_points),
      (dir / (id + ".svg")).string(), false};
  return Pending{f, id + ".gp"};
}

// The performance profiles of the study's aggregates (rliable's score distributions).
std::optional<Pending> performance_profile(const StudyReport& r, const fs::path& dir) {
  const StudyAggregates& a = r.aggregates;
  std::ostringstream data;
  std::vector<std::pair<std::string, std::string>> series;  // label, color
  std::size_t k = 0;
  for (const AlgoAggregate& g : a.algos) {
    if (g.profile.empty()) continue;
    data << "# " << g.algo << "\n";
    for (std::size_t i = 0; i < a.thresholds.size(); ++i) {
      data << a.thresholds[i] << ' ' << g.profile[i] << ' ' << g.profile_lo[i] << ' '
           << g.profile_hi[i] << '\n';
    }
    data << "\n\n";
    series.emplace_back(algo_display_name(g.algo) + fmt::format(" ({} agents)", g.agents),
                        algo_color(g.algo, k++));
  }
  if (series.empty()) return std::nullopt;
  const std::string id = "performance_profile";
  write_file(dir / (id + ".dat"), data.str());
  std::ostringstream gp;
  gp << svg_terminal(672, 440) << "set output " << gnuplot_quote(id + ".svg") << "\n";
  gp << "set title "
     << gnuplot_quote("Performance profiles over " + std::to_string(a.envs.size()) + " tasks")
     << " noenhanced\n";
  gp << "set encoding utf8\nset xlabel 'normalised score τ'\nset ylabel 'fraction of agents "
        "with score > τ'\nset grid\nset yrange [0:1]\nset autoscale xfix\n";
  gp << "set key right top noenhanced\nset style fill transparent solid 0.2 noborder\nplot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    gp << (i ? ", \\\n     " : "") << gnuplot_quote(id + ".dat") << " index " << i
       << " using 1:3:4 with filledcurves fc rgb " << gnuplot_quote(series[i].second)
       << " notitle, \\\n     " << gnuplot_quote(id + ".dat") << " index " << i
       << " using 1:2 with steps lc rgb " << gnuplot_quote(series[i].second) << " lw 2 title "
       << gnuplot_quote(series[i].first);
  }
  gp << "\n";
  write_file(dir / (id + ".gp"), gp.str());
  std::string norm;
  for (std::size_t t = 0; t < a.envs.size(); ++t) {
    norm += (t ? "; " : "") + a.envs[t] + ": random " + fmt_int(a.random[t]) + ", reference " +
            fmt_int(a.one[t]);
  }
  Figure f{
      id, "Performance profiles (rliable)",
      fmt::format("For each threshold tau, the mean over tasks of each task's fraction of "
                  "agents whose normalised {} score exceeds tau. The band is a pointwise {:g}% "
                  "stratified bootstrap ({} resamples, agents resampled within each task): "
                  "each threshold's interval alone, not the whole profile at once. "
                  "Normalised score = (score - random) / (reference - random) ({}).",
                  stats::score_name(r.options.score), r.options.bootstrap.confidence * 100,
                  a.profile_resamples, norm),
      (dir / (id + ".svg")).string(), false};
  return Pending{f, id + ".gp"};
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

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool gnuplot_pdf_available() {
  return gnuplot_available() &&
         std::system("gnuplot -e 'set terminal' 2>&1 | grep -qw pdfcairo") == 0;
}

std::string pdf_script(const std::string& svg_script, const std::string& pdf_name) {
  static const std::regex terminal_line(
      R"(set terminal svg size (\d+),(\d+)[^\n]*font '([^',]*),([0-9.]+)'[^\n]*)");
  static const std::regex output_line(R"(set output '[^'\n]*\.svg')");
  std::string out;
  std::sregex_iterator it(svg_script.begin(), svg_script.end(), terminal_line), end;
  std::size_t at = 0;
  for (; it != end; ++it) {
    const std::smatch& m = *it;
    out += svg_script.substr(at, m.position(0) - at);
    out += fmt::format(
        "set terminal pdfcairo size {:.3f}in,{:.3f}in enhanced font '{},{:g}' fontscale 1 "
        "linewidth 0.75",
        std::stod(m[1]) / 96.0, std::stod(m[2]) / 96.0, m[3].str(), std::stod(m[4]) * 0.75);
    at = m.position(0) + m.length(0);
  }
  out += svg_script.substr(at);
  return std::regex_replace(out, output_line, "set output " + gnuplot_quote(pdf_name));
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
    set.status = "figures: data and gnuplot scripts written, not rendered (--no-render)";
  } else if (!gnuplot_available()) {
    set.status = "figures: gnuplot not found, so no SVGs were drawn (data and .gp scripts are in " +
                 dir.string() + "; install gnuplot-nox)";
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
    set.status =
        fmt::format("figures: {}/{} rendered by gnuplot into {}", ok, pending.size(), dir.string());
    set.status += pdf ? fmt::format(" as SVG, with a PDF beside {} of them", pdfs)
                      : std::string(" as SVG (gnuplot has no pdfcairo terminal, so no PDFs)");
  }
  for (Pending& p : pending) set.figures.push_back(std::move(p.figure));
  return set;
}

}  // namespace codelevel::report
