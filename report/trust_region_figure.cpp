#include "report/trust_region_figure.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <fmt/format.h>

#include "report/figure_vocabulary.h"
#include "report/gnuplot_writer.h"
#include "report/run_config.h"
#include "report/text_format.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

namespace {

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
    if (!panels.clip_eps) panels.clip_eps = ppo_clip_eps(first);
    if (!panels.trpo_max_kl) panels.trpo_max_kl = trpo_max_kl(first);
    panels.series.push_back(std::move(series));
  }
  return panels;
}

TrustRegionFigure write_trust_region_figure(const TrustRegionPanels& panels,
                                            const std::string& score_name, const std::string& dir) {
  plot::FigureSpec f;
  f.id = "trust_region_" + plot::figure_file_stem(panels.env) + "_" +
         plot::figure_file_stem(panels.batch);
  f.canvas = {kWidth, kHeight, 12};
  f.utf8 = true;
  f.multiplot = plot::Multiplot{trust_region_multiplot_title(panels.env, panels.batch), 13};
  f.panels.reserve(6);  // the panels below are filled through references
  // The data: per series its bands, its scatter, then each shown agent's two lines; one
  // block per gnuplot index.
  struct Blocks {
    std::size_t reward = 0, diag = 0, scatter = 0;
    std::vector<std::pair<std::size_t, std::size_t>> shown;  // per shown agent: reward, diagnostics
  };
  std::vector<Blocks> blocks;
  auto block = [&](std::string comment) -> plot::DataBlock& {
    return f.data.blocks.emplace_back(plot::DataBlock{{std::move(comment)}, {}});
  };
  for (const TrustRegionSeries& s : panels.series) {
    Blocks b;
    b.reward = f.data.blocks.size();
    plot::DataBlock& reward = block(trust_region_reward_block(s.algo));
    for (const BandPoint& p : s.reward) reward.rows.push_back({p.iteration, p.median, p.q1, p.q3});
    b.diag = f.data.blocks.size();
    plot::DataBlock& diag = block(trust_region_diagnostics_block(s.algo));
    for (std::size_t i = 0; i < s.max_ratio.size(); ++i) {
      const BandPoint &r = s.max_ratio[i], &m = s.mean_kl[i], &x = s.max_kl[i];
      diag.rows.push_back(
          {r.iteration, r.median, r.q1, r.q3, m.median, m.q1, m.q3, x.median, x.q1, x.q3});
    }
    b.scatter = f.data.blocks.size();
    plot::DataBlock& scatter = block(trust_region_scatter_block(s.algo, kScatterAgents));
    for (std::size_t k = 0; k < std::min(s.agents.size(), kScatterAgents); ++k) {
      for (const DiagnosticPoint& p : diagnostics(*s.agents[k], panels.batch)) {
        if (p.mean_kl > 0 && p.max_kl > 0) scatter.rows.push_back({p.mean_kl, p.max_kl});
      }
    }
    for (std::size_t k : s.shown) {
      const AgentRun& a = *s.agents[k];
      const std::size_t r = f.data.blocks.size();
      plot::DataBlock& returns =
          block(trust_region_agent_returns_block(s.algo, a.replicate, score_name, s.scores[k]));
      for (std::size_t i = 0; i < a.mean_returns.size(); ++i) {
        if (a.mean_returns[i] != stats::kNoEpisodeSentinel)
          returns.rows.push_back({static_cast<long long>(i), a.mean_returns[i]});
      }
      b.shown.emplace_back(r, f.data.blocks.size());
      plot::DataBlock& diags = block(trust_region_agent_diagnostics_block(s.algo, a.replicate));
      for (const DiagnosticPoint& p : diagnostics(a, panels.batch))
        diags.rows.push_back({p.iteration, p.max_ratio, p.mean_kl, p.max_kl});
    }
    blocks.push_back(b);
  }

  // One panel's series: the shown agents' lines, then each series' band and median.
  // `median_col` is the band blocks' median column, `agent_col` the agents' blocks' column.
  auto panel_series = [&](bool reward, int median_col, int agent_col) {
    std::vector<plot::Series> out;
    for (std::size_t k = 0; k < panels.series.size(); ++k) {
      const std::string c = plot::algo_color(panels.series[k].algo, k);
      for (const auto& [rb, db] : blocks[k].shown) {
        plot::Series line;
        line.block = reward ? rb : db;
        line.columns = plot::columns({1, agent_col});
        line.style.width = 0.8;
        line.style.colour = translucent(c, reward ? 110 : 150);
        out.push_back(line);
      }
    }
    for (std::size_t k = 0; k < panels.series.size(); ++k) {
      const std::string c = plot::algo_color(panels.series[k].algo, k);
      const std::size_t b = reward ? blocks[k].reward : blocks[k].diag;
      const int m = reward ? 2 : median_col;
      plot::Series band;
      band.block = b;
      band.columns = plot::columns({1, m + 1, m + 2});
      band.kind = plot::Kind::band;
      band.style.colour = c;
      band.fill_density = 0.22;
      out.push_back(band);
      plot::Series median;
      median.block = b;
      median.columns = plot::columns({1, m});
      median.style.width = 2;
      median.style.colour = c;
      out.push_back(median);
    }
    return out;
  };
  // A black line of dash type `dash`, 1.5 wide.
  auto bound_style = [](int dash) {
    plot::LineStyle s;
    s.dash = dash;
    s.width = 1.5;
    s.colour = "black";
    return s;
  };
  // A horizontal line at `y` in dash type `dash`.
  auto bound_series = [&](double y, int dash) {
    plot::Series s;
    s.source = plot::Source::function;
    s.coefficient = plot::shortest(y);
    s.style = bound_style(dash);
    return s;
  };
  // Each panel's plot area in screen fractions: two columns, two rows, under the key strip.
  auto place = [](int column, int row) {
    const double left[] = {0.11, 0.62}, right[] = {0.47, 0.96};
    const double top[] = {0.825, 0.4}, bottom[] = {0.525, 0.1};
    return plot::Margins{plot::shortest(left[column]), plot::shortest(right[column]),
                         plot::shortest(top[row]), plot::shortest(bottom[row])};
  };
  const plot::Offset title_offset{0, -0.6}, xlabel_offset{0, 0.6}, ylabel_offset{1, 0};
  auto title = [&](TrustRegionPanel p) {
    return plot::Title{trust_region_panel_title(p), true, title_offset};
  };
  auto ylabel = [&](TrustRegionPanel p) {
    return plot::AxisLabel{plot::Axis::y, trust_region_y_label(p), true, ylabel_offset};
  };
  auto xlabel = [&](TrustRegionPanel p) {
    return plot::AxisLabel{plot::Axis::x, trust_region_x_label(p), true, xlabel_offset};
  };
  plot::TickStyle tic_font;
  tic_font.font_px = 11;
  plot::TickStyle nomirror;
  nomirror.nomirror = true;
  // Panel 1: mean reward.
  plot::Panel& reward = f.panels.emplace_back();
  reward.settings = {plot::Grid{std::nullopt, "#dddddd"},
                     tic_font,
                     plot::OpenBorder{},
                     nomirror,
                     plot::Hide{plot::Element::key},
                     xlabel(TrustRegionPanel::reward),
                     plot::Autoscale{plot::Axis::x, true},
                     plot::Ticks{plot::Axis::x, plot::num(100)},
                     place(0, 0),
                     title(TrustRegionPanel::reward),
                     ylabel(TrustRegionPanel::reward)};
  reward.series = panel_series(true, 2, 2);
  // Panel 2: max ratio, log scale, with the PPO clip 1 + eps.
  plot::Panel& ratio = f.panels.emplace_back();
  ratio.settings = {place(1, 0), title(TrustRegionPanel::max_ratio),
                    ylabel(TrustRegionPanel::max_ratio), plot::LogScale{plot::Axis::y},
                    plot::TickFormat{plot::Axis::y, "%g"}};
  ratio.series = panel_series(false, 2, 2);
  if (panels.clip_eps) ratio.series.push_back(bound_series(1.0 + *panels.clip_eps, 2));
  ratio.after = {plot::LogScale{plot::Axis::y, false}, plot::TickFormat{plot::Axis::y, "% h"}};
  // Panel 3: mean KL, linear from 0, with the TRPO bound.
  plot::Panel& mean_kl = f.panels.emplace_back();
  mean_kl.settings = {
      place(0, 1), title(TrustRegionPanel::mean_kl), ylabel(TrustRegionPanel::mean_kl),
      plot::Range{plot::Axis::y, plot::num(0), plot::num(1.08 * mean_kl_top(panels))}};
  mean_kl.series = panel_series(false, 5, 3);
  if (panels.trpo_max_kl) mean_kl.series.push_back(bound_series(*panels.trpo_max_kl, 3));
  mean_kl.after = {plot::Range{plot::Axis::y}};
  // Panel 4: max KL against mean KL, log-log, every agent's points, with the bound on the mean.
  plot::Panel& kl = f.panels.emplace_back();
  kl.settings = {place(1, 1),
                 title(TrustRegionPanel::kl_scatter),
                 xlabel(TrustRegionPanel::kl_scatter),
                 ylabel(TrustRegionPanel::kl_scatter),
                 plot::LogScale{plot::Axis::xy},
                 plot::TickFormat{plot::Axis::xy, "%g"},
                 plot::Autoscale{plot::Axis::x},
                 plot::Ticks{plot::Axis::x, plot::AutoTicks{}}};
  if (panels.trpo_max_kl) {
    kl.settings.push_back(
        plot::VerticalLine{1, plot::num(*panels.trpo_max_kl), bound_style(3), true});
  }
  for (std::size_t k = 0; k < panels.series.size(); ++k) {
    plot::Series points;
    points.block = blocks[k].scatter;
    points.columns = plot::columns({1, 2});
    points.kind = plot::Kind::points;
    points.style.point_type = 7;
    points.style.point_size = 0.3;
    points.style.colour = translucent(plot::algo_color(panels.series[k].algo, k), 110);
    kl.series.push_back(points);
  }
  // The x range must take in the bound, which a vertical line does not.
  if (panels.trpo_max_kl) {
    plot::Series bound;
    bound.block = blocks[0].scatter;
    bound.columns = {plot::Column{1, std::nullopt, std::nullopt, plot::num(*panels.trpo_max_kl)},
                     plot::Column{2}};
    bound.kind = plot::Kind::points;
    bound.style.point_size = 0;
    kl.series.push_back(bound);
  }
  // The key of all panels: two strips above them, the algorithms, then the bounds.
  plot::Key key;
  key.h = plot::HAlign::center;
  key.v = plot::VAlign::center;
  key.horizontal = true;
  key.max_rows = 1;
  key.sample_length = 2.5;
  key.font_px = 11;
  key.width = 1;
  plot::Panel& algos = f.panels.emplace_back();
  algos.settings = {plot::Hide{plot::Element::vertical_line, 1},
                    plot::Hide{plot::Element::title},
                    plot::Hide{plot::Element::xlabel},
                    plot::Hide{plot::Element::ylabel},
                    plot::LogScale{plot::Axis::xy, false},
                    plot::Hide{plot::Element::border},
                    plot::Hide{plot::Element::tics},
                    plot::Hide{plot::Element::grid},
                    plot::Range{plot::Axis::x, plot::num(0), plot::num(1)},
                    plot::Range{plot::Axis::y, plot::num(0), plot::num(1)},
                    plot::Margins{plot::num(0.02), plot::num(0.98)},
                    key,
                    plot::Margins{std::nullopt, std::nullopt, plot::num(0.955), plot::num(0.915)}};
  plot::Series none;
  none.source = plot::Source::nothing;
  algos.series.push_back(none);
  for (std::size_t k = 0; k < panels.series.size(); ++k) {
    const TrustRegionSeries& s = panels.series[k];
    plot::Series entry;
    entry.source = plot::Source::key_only;
    entry.style.width = 2;
    entry.style.colour = plot::algo_color(s.algo, k);
    entry.title = trust_region_algo_key(s.algo, s.agents.size());
    algos.series.push_back(entry);
  }
  plot::Panel& bounds_key = f.panels.emplace_back();
  bounds_key.settings = {
      plot::Margins{std::nullopt, std::nullopt, plot::num(0.915), plot::num(0.875)}};
  bounds_key.series.push_back(none);
  auto bound_entry = [&](int dash, std::string text) {
    plot::Series entry;
    entry.source = plot::Source::key_only;
    entry.style = bound_style(dash);
    entry.title = std::move(text);
    bounds_key.series.push_back(entry);
  };
  if (panels.clip_eps) bound_entry(2, trust_region_clip_key(*panels.clip_eps));
  if (panels.trpo_max_kl) bound_entry(3, trust_region_kl_key(*panels.trpo_max_kl));
  const std::string script = write_gnuplot_figure(f, dir);

  std::size_t shown = 0;
  for (const TrustRegionSeries& s : panels.series) shown = std::max(shown, s.shown.size());
  // The diagnostics interval, from the first series' first two diagnostics iterations.
  const std::vector<BandPoint>& d = panels.series.front().max_ratio;
  const std::optional<int> interval =
      d.size() >= 2 ? std::optional<int>(d[1].iteration - d[0].iteration) : std::nullopt;
  f.title = trust_region_figure_title(panels.env, panels.batch);
  set_caption(f, trust_region_caption(shown, score_name, panels.batch, interval, kScatterAgents,
                                      panels.clip_eps, panels.trpo_max_kl));
  return TrustRegionFigure{figure_of(f, dir), script};
}

}  // namespace codelevel::report
