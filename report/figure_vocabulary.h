// The English of the report's figures: titles, captions, axis labels, key texts and the comments
// of their data files. The third part of the report's vocabulary, beside report/vocabulary.h (the
// words of the analysis' notes, reasons, verdicts and labels) and report/section_vocabulary.h (the
// sections' prose). Each function takes numbers, enums and ids and returns text; the figure code
// (report/*_figure*.cpp, report/forest_plot.cpp, report/figures.cpp) keeps only the layout.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "report/figure_spec.h"
#include "stats/bootstrap.h"
#include "stats/factorial_effects.h"
#include "stats/scores.h"

namespace codelevel::report {

// A figure's caption and its legend lines.
struct FigureCaption {
  std::string caption;              // what is plotted
  std::vector<std::string> legend;  // one line per mark or panel
};

// Sets `figure`'s caption and legend from `caption`.
void set_caption(plot::FigureSpec& figure, FigureCaption caption);

// --- Ablation histograms (paper Figure 1) ---

// The ablation figure's title: "Ablation (paper Figure 1), PPO on Hopper-v2".
std::string ablation_figure_title(std::string_view algo, std::string_view env);

// The heading over all panels: "PPO on Hopper-v2: best lr per combination".
std::string ablation_multiplot_title(std::string_view algo, std::string_view env,
                                     std::string_view lr_axis);

// The shared x-axis label, the score named by `score_name`: "final score (episode return)".
std::string ablation_x_label(std::string_view score_name);

// The shared y-axis label (agents per bin).
std::string ablation_y_label();

// The key text of one toggle level's bars: "on (n=12)".
std::string ablation_bars_key(std::string_view level, std::size_t agents);

// The comment above one level's data block: "clip=on: bin centre [score], agents".
std::string ablation_block_comment(std::string_view toggle, std::string_view value);

// One toggle's non-boolean levels for the caption: "clip: on = 0.2, off = 1e9", prefixed by
// "; " unless `first`.
std::string ablation_levels_item(std::string_view toggle, std::string_view on, std::string_view off,
                                 bool first);

// The ablation figure's caption and legend; `levels` is the joined ablation_levels_item text or
// empty.
FigureCaption ablation_caption(std::size_t combinations, std::string_view lr_axis,
                               std::size_t agents, std::string_view score_name,
                               std::string_view levels);

// --- Forest plots (ours against the paper's printed values) ---

// The column names in the comment of a forest plot's data block.
std::string forest_block_columns();

// A row's y-tick text: its label, with " *" when its CIs are disjoint.
std::string forest_row_tick(std::string_view label, bool differs);

// The agent counts of the plotted cells: "n=80", or "n=48-80" when they differ.
std::string forest_agents_text(std::size_t lo, std::size_t hi);

// Our series' key text: "ours (n=80)", or "ours" when `hi` is 0 (no counts).
std::string forest_ours_key(std::size_t lo, std::size_t hi);

// The paper's series' key text.
std::string forest_paper_key();

// The key text explaining the "*" mark.
std::string forest_disjoint_key();

// The cells plot's x-axis label: "final score (mean episode return)".
std::string forest_cells_x_label(stats::Score score);

// The cells plot's title, naming the paper's table: "Ours against the paper's Table 1, ...".
std::string forest_cells_title(std::string_view paper_table);

// The cells plot's caption and legend; `paper_confidence` is a fraction (0.95), `differs` of
// `cells` rows have disjoint CIs.
FigureCaption forest_cells_caption(stats::Score score, const stats::BootstrapParams& bootstrap,
                                   double paper_confidence, int differs, int cells);

// A metrics plot row's label: "AAI Hopper-v2", the metric's display name and the task.
std::string forest_metric_row_label(std::string_view metric_display, std::string_view env);

// The metrics plot's x-axis label.
std::string forest_metrics_x_label();

// The metrics plot's title.
std::string forest_metrics_title();

// The metrics plot's caption and legend; `confidence` is a fraction, `differs` of `compared`
// metrics differ.
FigureCaption forest_metrics_caption(double confidence, int differs, int compared);

// --- Trust regions (paper Figure 2) ---

// One of the trust-region figure's four plot panels.
enum class TrustRegionPanel {
  reward,     // mean episode return per iteration
  max_ratio,  // max probability ratio per diagnostics iteration
  mean_kl,    // mean KL(old||new) per diagnostics iteration
  kl_scatter  // max KL against mean KL
};

// The panel's title ("mean reward", "max ratio", ...).
std::string trust_region_panel_title(TrustRegionPanel panel);

// The panel's y-axis label, gnuplot enhanced text ("max_i π_{new}/π_{old}").
std::string trust_region_y_label(TrustRegionPanel panel);

// The panel's x-axis label: "mean KL" for the scatter, else "iteration".
std::string trust_region_x_label(TrustRegionPanel panel);

// The heading over all panels: "Hopper-v2, train batch".
std::string trust_region_multiplot_title(std::string_view env, std::string_view batch);

// The figure's title: "Trust region (paper Figure 2), Hopper-v2, train batch".
std::string trust_region_figure_title(std::string_view env, std::string_view batch);

// The comment of an algorithm's reward band block.
std::string trust_region_reward_block(std::string_view algo);

// The comment of an algorithm's diagnostics band block.
std::string trust_region_diagnostics_block(std::string_view algo);

// The comment of an algorithm's scatter block, of its first `agents` agents.
std::string trust_region_scatter_block(std::string_view algo, std::size_t agents);

// The comment of a shown agent's return block, with its `score_name` score [return].
std::string trust_region_agent_returns_block(std::string_view algo, int replicate,
                                             std::string_view score_name, double score);

// The comment of a shown agent's diagnostics block.
std::string trust_region_agent_diagnostics_block(std::string_view algo, int replicate);

// An algorithm's key text: "PPO (n=12)".
std::string trust_region_algo_key(std::string_view algo, std::size_t agents);

// The PPO clip's key text, for clip eps `clip_eps` [1]: "PPO clip 1+ε = 1.2".
std::string trust_region_clip_key(double clip_eps);

// The TRPO bound's key text, for max KL `max_kl` [nats]: "TRPO bound δ = 0.07".
std::string trust_region_kl_key(double max_kl);

// The trust-region caption. `shown` agents per algorithm drawn thin, `interval` the
// diagnostics interval [iterations] when known, `scatter_agents` per algorithm in the scatter.
FigureCaption trust_region_caption(std::size_t shown, std::string_view score_name,
                                   std::string_view batch, std::optional<int> interval,
                                   std::size_t scatter_agents, std::optional<double> clip_eps,
                                   std::optional<double> max_kl);

// --- Attribution figures (half-normal plot and Pareto chart of effects) ---

// The |effect| axis label in `score` units: "|effect| (final score, episode return)".
std::string attribution_effect_axis_label(stats::Score score);

// The column names in the comment of the half-normal plot's data block.
std::string half_normal_block_columns();

// The half-normal panel's title: "PPO on Hopper-v2: half-normal plot of all 31 contrasts".
std::string half_normal_panel_title(std::string_view algo, std::string_view env, int contrasts);

// The half-normal plot's x-axis label.
std::string half_normal_x_label();

// The key text of the noise line.
std::string half_normal_noise_key();

// The key text of the CI half-width margin (both attribution figures).
std::string attribution_margin_key();

// The key text of the simultaneous margin (the Pareto chart).
std::string attribution_simultaneous_margin_key();

// The half-normal plot's title: "Half-normal plot of effects, PPO on Hopper-v2".
std::string half_normal_title(std::string_view algo, std::string_view env);

// The half-normal plot's caption: `contrasts` plotted, standard error `standard_error`
// [return] estimated by `method`, `named` numbered, `letters` the factor legend.
FigureCaption half_normal_caption(int contrasts, double standard_error,
                                  stats::EffectErrorMethod method, int named,
                                  std::string_view letters);

// The column names in the comment of the Pareto chart's data block.
std::string pareto_block_columns();

// The Pareto panel's title: "PPO on Hopper-v2: the 20 largest effects".
std::string pareto_panel_title(std::string_view algo, std::string_view env, int bars);

// The Pareto chart's title: "Pareto chart of effects, PPO on Hopper-v2".
std::string pareto_title(std::string_view algo, std::string_view env);

// The Pareto chart's caption: `bars` of `effects` shown, `letters` the factor legend.
FigureCaption pareto_caption(int bars, std::size_t effects, std::string_view letters);

// The label of a contrast holding only 3FI and longer: "3FI+ column ABC".
std::string higher_order_column_label(std::string_view letters);

// The suffix naming `others` more effects aliased with a named one: " (+2 aliased)".
std::string aliased_suffix(std::size_t others);

// --- Learning curves ---

// A curve's key text: its row label and agents, "PPO (n=12)".
std::string learning_curve_key(std::string_view label, std::size_t agents);

// The learning-curve panel's title for task `env`.
std::string learning_panel_title(std::string_view env);

// The learning curves' x-axis label.
std::string learning_x_label();

// The learning curves' y-axis label.
std::string learning_y_label();

// The learning-curve figure's title: "Learning curves, Hopper-v2".
std::string learning_title(std::string_view env);

// The learning-curve caption and legend: the bands' bootstrap and about `max_points` points per
// curve.
FigureCaption learning_caption(const stats::BootstrapParams& bootstrap, int max_points);

// --- Performance profiles (rliable) ---

// An algorithm's key text: "PPO (48 agents)".
std::string profile_key(std::string_view algo, int agents);

// The profile panel's title: "Performance profiles over 3 tasks".
std::string profile_panel_title(std::size_t tasks);

// The profiles' x-axis label (UTF-8 τ).
std::string profile_x_label();

// The profiles' y-axis label (UTF-8 τ).
std::string profile_y_label();

// One task's normalisation for the caption, its random and reference scores [return]:
// "Hopper-v2: random 18, reference 3000", prefixed by "; " unless `first`.
std::string profile_normalisation_item(std::string_view env, double random, double reference,
                                       bool first);

// The profile figure's title.
std::string profile_title();

// The profile caption and legend: `score`'s profiles with `confidence` (a fraction) bands of
// `resamples` replicates; `normalisation` the joined profile_normalisation_item text.
FigureCaption profile_caption(stats::Score score, double confidence, int resamples,
                              std::string_view normalisation);

// --- The figure-status line ---

// The status when rendering was switched off (--no-render).
std::string figures_status_not_rendered();

// The status when gnuplot is missing; `dir` holds the data and scripts.
std::string figures_status_no_gnuplot(std::string_view dir);

// The status after rendering: `rendered` of `total` SVGs into `dir`, and `pdfs` PDFs beside
// them when gnuplot has pdfcairo (`pdf`).
std::string figures_status_rendered(int rendered, std::size_t total, std::string_view dir, bool pdf,
                                    int pdfs);

}  // namespace codelevel::report
