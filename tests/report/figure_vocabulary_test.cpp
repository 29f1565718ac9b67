// Oracle checks of the figure vocabulary (report/figure_vocabulary.h): the words for typed
// inputs, written out by hand.
#include "report/figure_vocabulary.h"

#include <gtest/gtest.h>

namespace codelevel::report {
namespace {

TEST(FigureVocabulary, AblationTitlesNameTheAlgorithmAndTask) {
  EXPECT_EQ(ablation_figure_title("ppo", "Hopper-v2"),
            "Ablation (paper Figure 1), PPO on Hopper-v2");
  EXPECT_EQ(ablation_multiplot_title("ppo", "Hopper-v2", "lr"),
            "PPO on Hopper-v2: best lr per combination");
  EXPECT_EQ(ablation_bars_key("on", 12), "on (n=12)");
}

TEST(FigureVocabulary, StatusLineCountsRenderedFiguresAndPdfs) {
  EXPECT_EQ(figures_status_rendered(3, 4, "out/fig", true, 2),
            "figures: 3/4 rendered by gnuplot into out/fig as SVG, with a PDF beside 2 of them");
  EXPECT_EQ(figures_status_rendered(4, 4, "d", false, 0),
            "figures: 4/4 rendered by gnuplot into d as SVG (gnuplot has no pdfcairo terminal, so "
            "no PDFs)");
}

TEST(FigureVocabulary, AblationCaptionAppendsLevelsOnlyWhenGiven) {
  const FigureCaption base = ablation_caption(3, "lr", 24, "final", "");
  EXPECT_EQ(base.caption,
            "Each combination of the other grid axes with agents (3) takes the lr with the best "
            "mean score over its agents. Their 24 agents, split by each toggle, in 20 bins of "
            "their final score.");
  EXPECT_EQ(base.legend, (std::vector<std::string>{"Blue: the optimization on; orange: off.",
                                                   "Key: the number of agents of each colour."}));
  const std::string levels = ablation_levels_item("clip", "0.2", "1e9", true) +
                             ablation_levels_item("norm", "yes", "no", false);
  EXPECT_EQ(levels, "clip: on = 0.2, off = 1e9; norm: on = yes, off = no");
  const FigureCaption with = ablation_caption(3, "lr", 24, "final", levels);
  EXPECT_EQ(with.caption, base.caption);
  ASSERT_EQ(with.legend.size(), 3u);
  EXPECT_EQ(with.legend[2], "Levels: clip: on = 0.2, off = 1e9; norm: on = yes, off = no.");
}

TEST(FigureVocabulary, AttributionCaptionsSayEachMarkOnItsOwnLine) {
  const FigureCaption h = half_normal_caption(
      127, 42.5, stats::EffectErrorMethod::higher_order_contrasts, 10, "A = clip");
  EXPECT_EQ(
      h.caption,
      "The absolute values of all 127 contrasts of the design against half-normal quantiles.");
  ASSERT_EQ(h.legend.size(), 5u);
  EXPECT_EQ(h.legend[1].find("Dashed: SE x quantile, near which noise lies (SE 42.5 from "), 0u)
      << h.legend[1];
  EXPECT_EQ(h.legend[3], "Numbered: the 10 largest, named on the plot.");
  EXPECT_EQ(h.legend[4], "Letters: A = clip.");
  const FigureCaption p = pareto_caption(20, 55, "A = clip");
  EXPECT_EQ(p.caption.find("The 20 largest of the 55 main effects"), 0u) << p.caption;
  ASSERT_EQ(p.legend.size(), 4u);
  EXPECT_EQ(p.legend[2], "Dotted: the simultaneous margin over all 55 effects.");
}

}  // namespace
}  // namespace codelevel::report
