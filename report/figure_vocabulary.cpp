#include "report/figure_vocabulary.h"

#include <fmt/format.h>

#include "report/text_format.h"

namespace codelevel::report {

void set_caption(plot::FigureSpec& figure, FigureCaption caption) {
  figure.caption = std::move(caption.caption);
  figure.legend = std::move(caption.legend);
}

namespace {

// "1.2", "0.07": a bound as the trust-region figure prints it.
std::string bound_text(double v) { return fmt::format("{:g}", v); }

}  // namespace

std::string ablation_figure_title(std::string_view algo, std::string_view env) {
  return fmt::format("Ablation (paper Figure 1), {} on {}", algo_display_name(algo), env);
}

std::string ablation_multiplot_title(std::string_view algo, std::string_view env,
                                     std::string_view lr_axis) {
  return fmt::format("{} on {}: best {} per combination", algo_display_name(algo), env, lr_axis);
}

std::string ablation_x_label(std::string_view score_name) {
  return fmt::format("{} score (episode return)", score_name);
}

std::string ablation_y_label() { return "agents"; }

std::string ablation_bars_key(std::string_view level, std::size_t agents) {
  return fmt::format("{} (n={})", level, agents);
}

std::string ablation_block_comment(std::string_view toggle, std::string_view value) {
  return fmt::format("{}={}: bin centre [score], agents", toggle, value);
}

std::string ablation_levels_item(std::string_view toggle, std::string_view on, std::string_view off,
                                 bool first) {
  return fmt::format("{}{}: on = {}, off = {}", first ? "" : "; ", toggle, on, off);
}

FigureCaption ablation_caption(std::size_t combinations, std::string_view lr_axis,
                               std::size_t agents, std::string_view score_name,
                               std::string_view levels) {
  FigureCaption c;
  c.caption = fmt::format(
      "Each combination of the other grid axes with agents ({}) takes the {} with the best mean "
      "score over its agents. Their {} agents, split by each toggle, in 20 bins of their {} "
      "score.",
      combinations, lr_axis, agents, score_name);
  c.legend = {"Blue: the optimization on; orange: off.",
              "Key: the number of agents of each colour."};
  if (!levels.empty()) c.legend.push_back(fmt::format("Levels: {}.", levels));
  return c;
}

std::string forest_block_columns() { return "y_ours ours lo hi y_paper paper lo hi"; }

std::string forest_row_tick(std::string_view label, bool differs) {
  return fmt::format("{}{}", label, differs ? " *" : "");
}

std::string forest_agents_text(std::size_t lo, std::size_t hi) {
  return lo == hi ? fmt::format("n={}", lo) : fmt::format("n={}-{}", lo, hi);
}

std::string forest_ours_key(std::size_t lo, std::size_t hi) {
  return hi == 0 ? std::string("ours") : fmt::format("ours ({})", forest_agents_text(lo, hi));
}

std::string forest_paper_key() { return "paper"; }

std::string forest_disjoint_key() { return "* disjoint"; }

std::string forest_cells_x_label(stats::Score score) {
  return fmt::format("{} score (mean episode return)", stats::score_name(score));
}

std::string forest_cells_title(std::string_view paper_table) {
  return fmt::format("Ours against the paper's {}, cell by cell", paper_table);
}

FigureCaption forest_cells_caption(stats::Score score, const stats::BootstrapParams& bootstrap,
                                   double paper_confidence, int differs, int cells) {
  FigureCaption c;
  c.caption = "Per task, one row per algorithm; each task has its own x axis.";
  c.legend = {
      fmt::format("Blue circle: our mean {} score with its {:g}% {} bootstrap CI over agents ({} "
                  "resamples).",
                  stats::score_name(score), bootstrap.confidence * 100,
                  stats::ci_method_name(bootstrap.method), bootstrap.resamples),
      fmt::format("Orange square: the paper's printed mean with its printed {:g}% CI.",
                  paper_confidence * 100),
      fmt::format(
          "A * marks the {} of {} cells whose CIs do not overlap (the results table's \"ours "
          "higher\" or \"ours lower\").",
          differs, cells)};
  return c;
}

std::string forest_metric_row_label(std::string_view metric_display, std::string_view env) {
  return fmt::format("{} {}", metric_display, env);
}

std::string forest_metrics_x_label() { return "max |contrast| (mean episode return)"; }

std::string forest_metrics_title() { return "AAI and ACLI against the paper's printed values"; }

FigureCaption forest_metrics_caption(double confidence, int differs, int compared) {
  FigureCaption c;
  c.caption =
      "Per task, AAI = max(|PPO - TRPO+|, |PPO-M - TRPO|) and ACLI = max(|PPO - PPO-M|, |TRPO+ - "
      "TRPO|).";
  c.legend = {
      fmt::format("Blue circle: ours with its {:g}% interval (the projection of its two "
                  "contrasts' Welch intervals).",
                  confidence * 100),
      "Orange square: the paper's printed value (the paper prints no interval).",
      fmt::format("A * marks the {} of {} metrics whose test of ours minus the paper's (both "
                  "sides' errors) finds a difference.",
                  differs, compared)};
  return c;
}

std::string trust_region_panel_title(TrustRegionPanel panel) {
  switch (panel) {
    case TrustRegionPanel::reward:
      return "mean reward";
    case TrustRegionPanel::max_ratio:
      return "max ratio";
    case TrustRegionPanel::mean_kl:
      return "mean KL";
    case TrustRegionPanel::kl_scatter:
      return "max KL vs mean KL";
  }
  return "";
}

std::string trust_region_y_label(TrustRegionPanel panel) {
  switch (panel) {
    case TrustRegionPanel::reward:
      return "mean episode return";
    case TrustRegionPanel::max_ratio:
      return "max_i π_{new}/π_{old}";
    case TrustRegionPanel::mean_kl:
      return "mean_i KL(old‖new)";
    case TrustRegionPanel::kl_scatter:
      return "max KL";
  }
  return "";
}

std::string trust_region_x_label(TrustRegionPanel panel) {
  return panel == TrustRegionPanel::kl_scatter ? "mean KL" : "iteration";
}

std::string trust_region_multiplot_title(std::string_view env, std::string_view batch) {
  return fmt::format("{}, {} batch", env, batch);
}

std::string trust_region_figure_title(std::string_view env, std::string_view batch) {
  return fmt::format("Trust region (paper Figure 2), {}, {} batch", env, batch);
}

std::string trust_region_reward_block(std::string_view algo) {
  return fmt::format("{}: iteration, mean return median q1 q3", algo);
}

std::string trust_region_diagnostics_block(std::string_view algo) {
  return fmt::format(
      "{}: iteration, max ratio median q1 q3, mean KL median q1 q3, max KL median q1 q3", algo);
}

std::string trust_region_scatter_block(std::string_view algo, std::size_t agents) {
  return fmt::format("{}: mean KL, max KL of the first {} agents at every diagnostics iteration",
                     algo, agents);
}

std::string trust_region_agent_returns_block(std::string_view algo, int replicate,
                                             std::string_view score_name, double score) {
  return fmt::format("{} replicate {} ({} {:g}): iteration, mean return", algo, replicate,
                     score_name, score);
}

std::string trust_region_agent_diagnostics_block(std::string_view algo, int replicate) {
  return fmt::format("{} replicate {}: iteration, max ratio, mean KL, max KL", algo, replicate);
}

std::string trust_region_algo_key(std::string_view algo, std::size_t agents) {
  return fmt::format("{} (n={})", algo_display_name(algo), agents);
}

std::string trust_region_clip_key(double clip_eps) {
  return "PPO clip 1+ε = " + bound_text(1.0 + clip_eps);
}

std::string trust_region_kl_key(double max_kl) { return "TRPO bound δ = " + bound_text(max_kl); }

FigureCaption trust_region_caption(std::size_t shown, std::string_view score_name,
                                   std::string_view batch, std::optional<int> interval,
                                   std::size_t scatter_agents, std::optional<double> clip_eps,
                                   std::optional<double> max_kl) {
  const std::string every = interval ? fmt::format("every {} iterations", *interval)
                                     : std::string("every diagnostics_every iterations");
  FigureCaption c;
  c.caption = fmt::format(
      "Per algorithm, over its agents (n in the key). The panels other than the top left are "
      "measured on the {} batch after the policy step, {}; the paper measured every 25 steps.",
      batch, every);
  c.legend = {
      "Thick line and band: the median and the interquartile band.",
      fmt::format("Thin lines: {} agents of each algorithm, those at the 25th, 50th and 75th "
                  "percentile of {} score.",
                  shown, score_name),
      "Top left: mean episode return per iteration.",
      "Top right: the max probability ratio (log scale).",
      "Bottom left: the mean KL(old||new).",
      fmt::format("Bottom right: the max KL against the mean KL (log-log; every diagnostics "
                  "iteration of at most {} agents per algorithm, the first by replicate).",
                  scatter_agents)};
  if (clip_eps) {
    c.legend.push_back(
        fmt::format("Dashed: the PPO clip 1+eps = {}.", bound_text(1.0 + *clip_eps)));
  }
  if (max_kl) {
    c.legend.push_back(
        fmt::format("Dotted: the TRPO bound delta = {} on the mean KL (vertical in the bottom "
                    "right).",
                    bound_text(*max_kl)));
  }
  return c;
}

std::string attribution_effect_axis_label(stats::Score score) {
  return fmt::format("|effect| ({} score, episode return)", stats::score_name(score));
}

std::string half_normal_block_columns() {
  return "half-normal quantile, |effect|, number (largest first; \"\" unnamed), colour";
}

std::string half_normal_panel_title(std::string_view algo, std::string_view env, int contrasts) {
  return fmt::format("{} on {}: half-normal plot of all {} contrasts", algo_display_name(algo), env,
                     contrasts);
}

std::string half_normal_x_label() { return "half-normal quantile"; }

std::string half_normal_noise_key() { return "noise: SE × quantile"; }

std::string attribution_margin_key() { return "margin (CI half-width)"; }

std::string attribution_simultaneous_margin_key() { return "simultaneous margin"; }

std::string half_normal_title(std::string_view algo, std::string_view env) {
  return fmt::format("Half-normal plot of effects, {} on {}", algo_display_name(algo), env);
}

FigureCaption half_normal_caption(int contrasts, double standard_error,
                                  stats::EffectErrorMethod method, int named,
                                  std::string_view letters) {
  return {fmt::format("The absolute values of all {} contrasts of the design against half-normal "
                      "quantiles.",
                      contrasts),
          {"Blue: effect > 0; red: < 0; grey: columns holding only interactions of three or more "
           "factors.",
           fmt::format("Dashed: SE x quantile, near which noise lies (SE {} from {}).",
                       fmt_sig3(standard_error), stats::effect_error_method_name(method)),
           "Dotted: the margin; effects above it are distinguishable from zero.",
           fmt::format("Numbered: the {} largest, named on the plot.", named),
           fmt::format("Letters: {}.", letters)}};
}

std::string pareto_block_columns() {
  return "row (1 = top), |effect|, name, colour, value label (distinguishable only)";
}

std::string pareto_panel_title(std::string_view algo, std::string_view env, int bars) {
  return fmt::format("{} on {}: the {} largest effects", algo_display_name(algo), env, bars);
}

std::string pareto_title(std::string_view algo, std::string_view env) {
  return fmt::format("Pareto chart of effects, {} on {}", algo_display_name(algo), env);
}

FigureCaption pareto_caption(int bars, std::size_t effects, std::string_view letters) {
  return {fmt::format("The {} largest of the {} main effects and two-factor interactions by "
                      "absolute value, named by their switches. Aliased 2FIs are one bar, named "
                      "by the first of the chain.",
                      bars, effects),
          {"Blue: higher score at the high level; red: lower.",
           "Dashed: the CI half-width; a bar past it is distinguishable from zero and carries its "
           "signed value.",
           fmt::format("Dotted: the simultaneous margin over all {} effects.", effects),
           fmt::format("Letters: {}.", letters)}};
}

std::string higher_order_column_label(std::string_view letters) {
  return fmt::format("3FI+ column {}", letters);
}

std::string aliased_suffix(std::size_t others) { return fmt::format(" (+{} aliased)", others); }

std::string learning_curve_key(std::string_view label, std::size_t agents) {
  return fmt::format("{} (n={})", label, agents);
}

std::string learning_panel_title(std::string_view env) {
  return fmt::format("{}: mean over agents of the per-iteration mean return", env);
}

std::string learning_x_label() { return "env steps"; }

std::string learning_y_label() { return "mean episode return"; }

std::string learning_title(std::string_view env) { return fmt::format("Learning curves, {}", env); }

FigureCaption learning_caption(const stats::BootstrapParams& bootstrap, int max_points) {
  FigureCaption c;
  c.caption =
      "Mean over agents of each iteration's mean episode return against env steps (iterations "
      "where no episode finished are skipped per agent).";
  c.legend = {
      fmt::format("Band: a pointwise {:g}% {} bootstrap ({} resamples, seed {}) at about {} "
                  "points per curve, each point's interval alone, not the whole curve at "
                  "once.",
                  bootstrap.confidence * 100, stats::ci_method_name(bootstrap.method),
                  bootstrap.resamples, bootstrap.seed, max_points)};
  return c;
}

std::string profile_key(std::string_view algo, int agents) {
  return fmt::format("{} ({} agents)", algo_display_name(algo), agents);
}

std::string profile_panel_title(std::size_t tasks) {
  return fmt::format("Performance profiles over {} tasks", tasks);
}

std::string profile_x_label() { return "normalised score τ"; }

std::string profile_y_label() { return "fraction of agents with score > τ"; }

std::string profile_normalisation_item(std::string_view env, double random, double reference,
                                       bool first) {
  return fmt::format("{}{}: random {}, reference {}", first ? "" : "; ", env, fmt_int(random),
                     fmt_int(reference));
}

std::string profile_title() { return "Performance profiles (rliable)"; }

FigureCaption profile_caption(stats::Score score, double confidence, int resamples,
                              std::string_view normalisation) {
  FigureCaption c;
  c.caption = fmt::format(
      "For each threshold tau, the mean over tasks of each task's fraction of agents whose "
      "normalised {} score exceeds tau.",
      stats::score_name(score));
  c.legend = {
      fmt::format("Band: a pointwise {:g}% stratified bootstrap ({} resamples, agents resampled "
                  "within each task), each threshold's interval alone, not the whole profile at "
                  "once.",
                  confidence * 100, resamples),
      fmt::format("Normalised score = (score - random) / (reference - random) ({}).",
                  normalisation)};
  return c;
}

std::string figures_status_not_rendered() {
  return "figures: data and gnuplot scripts written, not rendered (--no-render)";
}

std::string figures_status_no_gnuplot(std::string_view dir) {
  return fmt::format(
      "figures: gnuplot not found, so no SVGs were drawn (data and .gp scripts are in {}; "
      "install gnuplot-nox)",
      dir);
}

std::string figures_status_rendered(int rendered, std::size_t total, std::string_view dir, bool pdf,
                                    int pdfs) {
  return fmt::format("figures: {}/{} rendered by gnuplot into {}", rendered, total, dir) +
         (pdf ? fmt::format(" as SVG, with a PDF beside {} of them", pdfs)
              : std::string(" as SVG (gnuplot has no pdfcairo terminal, so no PDFs)"));
}

}  // namespace codelevel::report
