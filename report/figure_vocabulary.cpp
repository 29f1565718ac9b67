#include "report/figure_vocabulary.h"

#include <fmt/format.h>

#include "report/text_format.h"

namespace codelevel::report {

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

std::string ablation_caption(std::size_t combinations, std::string_view lr_axis, std::size_t agents,
                             std::string_view score_name, std::string_view levels) {
  return fmt::format(
      "Combinations of the other grid axes with agents: {}. Each takes the {} "
      "with the best mean score over its agents. Their {} agents, split by each "
      "toggle, in 20 bins of their {} score. Blue: the optimization on; "
      "orange: off; n per colour in each key.{}",
      combinations, lr_axis, agents, score_name,
      levels.empty() ? std::string() : fmt::format(" Levels: {}.", levels));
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

std::string forest_cells_caption(stats::Score score, const stats::BootstrapParams& bootstrap,
                                 double paper_confidence, int differs, int cells) {
  return fmt::format(
      "Per task, one row per algorithm: our mean {} score (blue circle) with its "
      "{:g}% {} bootstrap CI over agents ({} resamples), and the paper's printed "
      "mean (orange square) with its printed {:g}% CI. * marks the {} of {} cells "
      "whose CIs do not overlap (the results table's \"ours higher\" or \"ours "
      "lower\"). Each task has its own x axis.",
      stats::score_name(score), bootstrap.confidence * 100, stats::ci_method_name(bootstrap.method),
      bootstrap.resamples, paper_confidence * 100, differs, cells);
}

std::string forest_metric_row_label(std::string_view metric_display, std::string_view env) {
  return fmt::format("{} {}", metric_display, env);
}

std::string forest_metrics_x_label() { return "max |contrast| (mean episode return)"; }

std::string forest_metrics_title() { return "AAI and ACLI against the paper's printed values"; }

std::string forest_metrics_caption(double confidence, int differs, int compared) {
  return fmt::format(
      "Per task, AAI = max(|PPO - TRPO+|, |PPO-M - TRPO|) and ACLI = max(|PPO - "
      "PPO-M|, |TRPO+ - TRPO|): ours (blue circle) with its {:g}% interval (the "
      "projection of its two contrasts' Welch intervals) and the paper's printed "
      "value (orange square; the paper prints no interval). * marks the {} of {} "
      "metrics whose test of ours minus the paper's (both sides' errors) finds a "
      "difference.",
      confidence * 100, differs, compared);
}

}  // namespace codelevel::report
