#include "report/trust_region_figure.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "report/gnuplot_text.h"
#include "report/run_config.h"
#include "report/text_format.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

namespace {

namespace fs = std::filesystem;

// Canvas of the figure [SVG px at 96 px/in]: a paper's text width (7 in), two rows of two panels.
constexpr int kWidth = 672;
constexpr int kHeight = 560;
// Most agents per algorithm in the max-KL-vs-mean-KL scatter (the first by replicate): 80 agents
// make a blot and a 1.5 MB SVG.
constexpr std::size_t kScatterAgents = 20;

// The diagnostics of `run` on `batch`.
const std::vector<DiagnosticPoint>& diagnostics(const AgentRun& run, const std::string& batch) {
  return batch == "heldout" ? run.heldout_diagnostics : run.train_diagnostics;
}

// Each agent's (iteration, value) pairs of one diagnostic quantity.
template <class Get>
std::vector<std::vector<std::pair<int, double>>> diagnostic_series(
    const std::vector<const AgentRun*>& agents, const std::string& batch, Get get) {
  std::vector<std::vector<std::pair<int, double>>> out;
  for (const AgentRun* a : agents) {
    auto& s = out.emplace_back();
    for (const DiagnosticPoint& p : diagnostics(*a, batch)) s.emplace_back(p.iteration, get(p));
  }
  return out;
}

// A colour with transparency `alpha` (0 transparent, 255 opaque), as gnuplot's "#AARRGGBB"
// (whose AA is transparency).
std::string translucent(const std::string& rgb, int alpha) {
  return fmt::format("#{:02x}{}", 255 - alpha, rgb.substr(1));
}

// The largest mean KL the mean-KL panel draws (a band's top, a shown agent's value or the TRPO
// bound) [nats].
double mean_kl_top(const TrustRegionPanels& panels) {
  double top = panels.trpo_max_kl.value_or(0.0);
  for (const TrustRegionSeries& s : panels.series) {
    for (const BandPoint& p : s.mean_kl) top = std::max(top, p.q3);
    for (std::size_t k : s.shown) {
      for (const DiagnosticPoint& p : diagnostics(*s.agents[k], panels.batch))
        top = std::max(top, p.mean_kl);
    }
  }
  return top > 0.0 ? top : 1.0;
}

// "1.2", "0.07": a bound as the label prints it.
std::string bound_text(double v) { return fmt::format("{:g}", v); }

}  // namespace

std::vector<BandPoint> iteration_bands(
    const std::vector<std::vector<std::pair<int, double>>>& per_agent) {
  std::map<int, std::vector<double>> at;
  for (const auto& agent : per_agent) {
    for (const auto& [iteration, value] : agent) at[iteration].push_back(value);
  }
  std::vector<BandPoint> out;
  for (auto& [iteration, values] : at) {
    std::sort(values.begin(), values.end());
    out.push_back(BandPoint{iteration, stats::quantile_sorted(values, 0.5),
                            stats::quantile_sorted(values, 0.25),
                            stats::quantile_sorted(values, 0.75), values.size()});
  }
  return out;
}

std::vector<std::size_t> quartile_agents(const std::vector<double>& scores) {
  std::vector<std::size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return scores[a] < scores[b]; });
  std::vector<std::size_t> out;
  if (order.empty()) return out;
  for (double p : {0.25, 0.5, 0.75}) {
    const auto rank = static_cast<std::size_t>(std::lround(p * (order.size() - 1)));
    if (std::find(out.begin(), out.end(), order[rank]) == out.end()) out.push_back(order[rank]);
  }
  return out;
}

TrustRegionPanels build_trust_region_panels(const std::vector<CellSummary>& summaries,
                                            const std::string& env, const std::string& batch) {
  TrustRegionPanels panels{env, batch, {}, std::nullopt, std::nullopt};
  for (const CellSummary& s : summaries) {
    const CellResults& cell = *s.cell;
    if (cell.key.env != env || !cell.key.grid.empty() || s.excluded) continue;
    TrustRegionSeries series{cell.key.algo, {}, {}, {}, {}, {}, {}, {}};
    for (std::size_t i = 0; i < s.score_runs.size(); ++i) {
      if (diagnostics(*s.score_runs[i], batch).empty()) continue;
      series.agents.push_back(s.score_runs[i]);
      series.scores.push_back(s.scores[i]);
    }
    if (series.agents.empty()) continue;
    series.shown = quartile_agents(series.scores);
    std::vector<std::vector<std::pair<int, double>>> returns;
    for (const AgentRun* a : series.agents) {
      auto& r = returns.emplace_back();
      for (std::size_t i = 0; i < a->mean_returns.size(); ++i) {
        if (a->mean_returns[i] != stats::kNoEpisodeSentinel)
          r.emplace_back(static_cast<int>(i), a->mean_returns[i]);
      }
    }
    series.reward = iteration_bands(returns);
    series.max_ratio = iteration_bands(diagnostic_series(
        series.agents, batch, [](const DiagnosticPoint& p) { return p.max_ratio; }));
    series.mean_kl = iteration_bands(diagnostic_series(
        series.agents, batch, [](const DiagnosticPoint& p) { return p.mean_kl; }));
    series.max_kl = iteration_bands(
        diagnostic_series(series.agents, batch, [](const DiagnosticPoint& p) { return p.max_kl; }));
    const AgentRun& first = *series.agents[0];
    const std::string step = config_string(first, "step");
    if (step == "ppo" && !panels.clip_eps) {
      const auto e = config_number(first, "clip_eps");
      if (e && *e < 10.0) panels.clip_eps = *e;
    }
    if (step == "trpo" && !panels.trpo_max_kl) panels.trpo_max_kl = config_number(first, "max_kl");
    panels.series.push_back(std::move(series));
  }
  return panels;
}

TrustRegionFigure write_trust_region_figure(const TrustRegionPanels& panels,
                                            const std::string& score_name, const std::string& dir) {
  const std::string id =
      "trust_region_" + figure_file_stem(panels.env) + "_" + figure_file_stem(panels.batch);
  const std::string file = gnuplot_quote(id + ".dat");
  // The data file: per series its bands, its scatter, then each shown agent's two lines; one
  // gnuplot index per block.
  struct Blocks {
    int reward = 0, diag = 0, scatter = 0;
    std::vector<std::pair<int, int>> shown;  // per shown agent: reward and diagnostics blocks
  };
  std::vector<Blocks> blocks;
  std::ostringstream data;
  int next = 0;
  auto end_block = [&] {
    data << "\n\n";
    return next++;
  };
  for (const TrustRegionSeries& s : panels.series) {
    Blocks b;
    data << "# " << s.algo << ": iteration, mean return median q1 q3\n";
    for (const BandPoint& p : s.reward)
      data << p.iteration << ' ' << p.median << ' ' << p.q1 << ' ' << p.q3 << '\n';
    b.reward = end_block();
    data << "# " << s.algo
         << ": iteration, max ratio median q1 q3, mean KL median q1 q3, max KL median q1 q3\n";
    for (std::size_t i = 0; i < s.max_ratio.size(); ++i) {
      const BandPoint &r = s.max_ratio[i], &m = s.mean_kl[i], &x = s.max_kl[i];
      data << r.iteration << ' ' << r.median << ' ' << r.q1 << ' ' << r.q3 << ' ' << m.median << ' '
           << m.q1 << ' ' << m.q3 << ' ' << x.median << ' ' << x.q1 << ' ' << x.q3 << '\n';
    }
    b.diag = end_block();
    data << "# " << s.algo << ": mean KL, max KL of the first " << kScatterAgents
         << " agents at every diagnostics iteration\n";
    for (std::size_t k = 0; k < std::min(s.agents.size(), kScatterAgents); ++k) {
      for (const DiagnosticPoint& p : diagnostics(*s.agents[k], panels.batch)) {
        if (p.mean_kl > 0 && p.max_kl > 0) data << p.mean_kl << ' ' << p.max_kl << '\n';
      }
    }
    b.scatter = end_block();
    for (std::size_t k : s.shown) {
      const AgentRun& a = *s.agents[k];
      data << "# " << s.algo << " replicate " << a.replicate << " (" << score_name << " "
           << s.scores[k] << "): iteration, mean return\n";
      for (std::size_t i = 0; i < a.mean_returns.size(); ++i) {
        if (a.mean_returns[i] != stats::kNoEpisodeSentinel)
          data << i << ' ' << a.mean_returns[i] << '\n';
      }
      const int r = end_block();
      data << "# " << s.algo << " replicate " << a.replicate
           << ": iteration, max ratio, mean KL, max KL\n";
      for (const DiagnosticPoint& p : diagnostics(a, panels.batch))
        data << p.iteration << ' ' << p.max_ratio << ' ' << p.mean_kl << ' ' << p.max_kl << '\n';
      b.shown.emplace_back(r, end_block());
    }
    blocks.push_back(b);
  }
  write_file_atomically((fs::path(dir) / (id + ".dat")).string(), data.str());

  // One panel's plot command: the shown agents' lines, then each series' band and median.
  // `median_col` is the band blocks' median column, `agent_col` the agents' blocks' column.
  auto panel = [&](bool reward, int median_col, int agent_col, const std::string& extra,
                   bool titled) {
    std::ostringstream p;
    p << "plot ";
    bool first = true;
    auto sep = [&] {
      if (!first) p << ", \\\n     ";
      first = false;
    };
    for (std::size_t k = 0; k < panels.series.size(); ++k) {
      const std::string c = algo_color(panels.series[k].algo, k);
      for (const auto& [rb, db] : blocks[k].shown) {
        sep();
        p << file << " index " << (reward ? rb : db) << " using 1:" << agent_col
          << " with lines lw 0.8 lc rgb " << gnuplot_quote(translucent(c, reward ? 110 : 150))
          << " notitle";
      }
    }
    for (std::size_t k = 0; k < panels.series.size(); ++k) {
      const TrustRegionSeries& s = panels.series[k];
      const std::string c = algo_color(s.algo, k);
      const int b = reward ? blocks[k].reward : blocks[k].diag;
      const int m = reward ? 2 : median_col;
      sep();
      p << file << " index " << b << fmt::format(" using 1:{}:{}", m + 1, m + 2)
        << " with filledcurves fc rgb " << gnuplot_quote(c) << " fs transparent solid 0.22 "
        << "noborder notitle, \\\n     " << file << " index " << b << " using 1:" << m
        << " with lines lw 2 lc rgb " << gnuplot_quote(c)
        << (titled ? " title " + gnuplot_quote(fmt::format("{} (n={})", algo_display_name(s.algo),
                                                           s.agents.size()))
                   : std::string(" notitle"));
    }
    p << extra << "\n";
    return p.str();
  };
  // Each panel's plot area in screen fractions: two columns, two rows, under the key strip.
  auto place = [](int column, int row) {
    const double left[] = {0.11, 0.62}, right[] = {0.47, 0.96};
    const double top[] = {0.825, 0.4}, bottom[] = {0.525, 0.1};
    return fmt::format(
        "set lmargin at screen {}\nset rmargin at screen {}\nset tmargin at screen {}\n"
        "set bmargin at screen {}\n",
        left[column], right[column], top[row], bottom[row]);
  };
  std::ostringstream gp;
  gp << svg_terminal(kWidth, kHeight) << "set encoding utf8\nset output "
     << gnuplot_quote(id + ".svg") << "\n";
  gp << "set multiplot title " << gnuplot_quote(panels.env + ", " + panels.batch + " batch")
     << " noenhanced font ',13'\n";
  gp << "set grid lc rgb '#dddddd'\nset tics font ',11'\nset border 3\nset tics nomirror\n"
        "unset key\nset xlabel 'iteration' offset 0,0.6\nset autoscale xfix\nset xtics 100\n";
  gp << place(0, 0)
     << "set title 'mean reward' offset 0,-0.6\nset ylabel 'mean episode return' offset 1,0\n"
     << panel(true, 2, 2, "", false);
  // Panel 2: max ratio, log scale, with the PPO clip 1 + eps.
  gp << place(1, 0)
     << "set title 'max ratio' offset 0,-0.6\nset ylabel 'max_i π_{new}/π_{old}' offset 1,0\n"
        "set logscale y\nset format y '%g'\n";
  const std::string eps_line =
      panels.clip_eps ? fmt::format(", \\\n     {} with lines dt 2 lw 1.5 lc rgb 'black' notitle",
                                    1.0 + *panels.clip_eps)
                      : std::string();
  gp << panel(false, 2, 2, eps_line, false);
  gp << "unset logscale y\nset format y '% h'\n";
  // Panel 3: mean KL, linear from 0, with the TRPO bound.
  gp << place(0, 1)
     << "set title 'mean KL' offset 0,-0.6\nset ylabel 'mean_i KL(old‖new)' offset 1,0\n"
     << fmt::format("set yrange [0:{:.6g}]\n", 1.08 * mean_kl_top(panels));
  const std::string kl_line =
      panels.trpo_max_kl
          ? fmt::format(", \\\n     {} with lines dt 3 lw 1.5 lc rgb 'black' notitle",
                        *panels.trpo_max_kl)
          : std::string();
  gp << panel(false, 5, 3, kl_line, false);
  gp << "set yrange [*:*]\n";
  // Panel 4: max KL against mean KL, log-log, every agent's points, with the bound on the mean.
  gp << place(1, 1)
     << "set title 'max KL vs mean KL' offset 0,-0.6\nset xlabel 'mean KL' offset 0,0.6\n"
        "set ylabel 'max KL' offset 1,0\nset logscale xy\nset format xy '%g'\nset autoscale x\n"
        "set xtics autofreq\n";
  if (panels.trpo_max_kl) {
    gp << "set arrow 1 from first " << bound_text(*panels.trpo_max_kl) << ", graph 0 to first "
       << bound_text(*panels.trpo_max_kl) << ", graph 1 nohead dt 3 lw 1.5 lc rgb 'black' front\n";
  }
  gp << "plot ";
  for (std::size_t k = 0; k < panels.series.size(); ++k) {
    gp << (k ? ", \\\n     " : "") << file << " index " << blocks[k].scatter
       << " using 1:2 with points pt 7 ps 0.3 lc rgb "
       << gnuplot_quote(translucent(algo_color(panels.series[k].algo, k), 110)) << " notitle";
  }
  // The x range must take in the bound, which an arrow does not.
  if (panels.trpo_max_kl) {
    gp << ", \\\n     " << file << " index " << blocks[0].scatter << " using ("
       << bound_text(*panels.trpo_max_kl) << "):2 with points ps 0 notitle";
  }
  // The key of all panels: two strips above them, the algorithms, then the bounds.
  gp << "\nunset arrow 1\nunset title\nunset xlabel\nunset ylabel\nunset logscale xy\n"
        "unset border\nunset tics\nunset grid\nset xrange [0:1]\nset yrange [0:1]\n"
        "set lmargin at screen 0.02\nset rmargin at screen 0.98\n"
        "set key center center horizontal maxrows 1 noenhanced samplen 2.5 font ',11' width 1\n"
        "set tmargin at screen 0.955\nset bmargin at screen 0.915\nplot NaN notitle";
  for (std::size_t k = 0; k < panels.series.size(); ++k) {
    const TrustRegionSeries& s = panels.series[k];
    gp << ", \\\n     keyentry with lines lw 2 lc rgb " << gnuplot_quote(algo_color(s.algo, k))
       << " title "
       << gnuplot_quote(fmt::format("{} (n={})", algo_display_name(s.algo), s.agents.size()));
  }
  gp << "\nset tmargin at screen 0.915\nset bmargin at screen 0.875\nplot NaN notitle";
  if (panels.clip_eps) {
    gp << ", \\\n     keyentry with lines dt 2 lw 1.5 lc rgb 'black' title "
       << gnuplot_quote("PPO clip 1+ε = " + bound_text(1.0 + *panels.clip_eps));
  }
  if (panels.trpo_max_kl) {
    gp << ", \\\n     keyentry with lines dt 3 lw 1.5 lc rgb 'black' title "
       << gnuplot_quote("TRPO bound δ = " + bound_text(*panels.trpo_max_kl));
  }
  gp << "\nunset multiplot\n";
  write_file_atomically((fs::path(dir) / (id + ".gp")).string(), gp.str());

  std::size_t shown = 0;
  for (const TrustRegionSeries& s : panels.series) shown = std::max(shown, s.shown.size());
  // The diagnostics interval, from the first series' first two diagnostics iterations.
  const std::vector<BandPoint>& d = panels.series.front().max_ratio;
  const std::string every =
      d.size() >= 2 ? fmt::format("every {} iterations", d[1].iteration - d[0].iteration)
                    : std::string("every diagnostics_every iterations");
  std::string bounds;
  if (panels.clip_eps)
    bounds += fmt::format(" Dashed: the PPO clip 1+eps = {}.", bound_text(1.0 + *panels.clip_eps));
  if (panels.trpo_max_kl)
    bounds += fmt::format(
        " Dotted: the TRPO bound delta = {} on the mean KL (vertical in the last panel).",
        bound_text(*panels.trpo_max_kl));
  Figure f{
      id, "Trust region (paper Figure 2), " + panels.env + ", " + panels.batch + " batch",
      fmt::format("Per algorithm, over its agents (n in the key): the median (thick line) and the "
                  "interquartile band. Thin lines are {} agents of each algorithm: those at "
                  "the 25th, 50th and 75th percentile of {} score. Top left: mean episode "
                  "return per iteration. The other panels are measured on the {} batch "
                  "after the policy step, {}. They show the "
                  "max probability ratio (log scale), the mean KL(old||new) and the max KL "
                  "against the mean KL (log-log; every diagnostics iteration of at most {} agents "
                  "per algorithm, the first by replicate).{} "
                  "The paper measured every 25 steps.",
                  shown, score_name, panels.batch, every, kScatterAgents, bounds),
      (fs::path(dir) / (id + ".svg")).string(), false};
  return TrustRegionFigure{f, id + ".gp"};
}

}  // namespace codelevel::report
