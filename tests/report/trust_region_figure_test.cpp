// Paper Figure 2 as the report draws it (report/trust_region_figure.h): the bands over agents and
// the choice of the agents drawn as their own lines, checked by hand; then the panels and script
// of the synthetic Table 2 study, whose agents all hold the same diagnostics.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fixtures.h"
#include "report/trust_region_figure.h"

namespace codelevel::report {
namespace {

TEST(TrustRegionFigure, BandsAreTheType7QuartilesOfTheAgentsAtEachIteration) {
  // Iteration 0: 1, 2, 3, 10; iteration 10: 4, 6 (two agents have no value there).
  const std::vector<BandPoint> b =
      iteration_bands({{{0, 1.0}, {10, 4.0}}, {{0, 3.0}, {10, 6.0}}, {{0, 2.0}}, {{0, 10.0}}});
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].iteration, 0);
  EXPECT_EQ(b[0].agents, 4u);
  EXPECT_DOUBLE_EQ(b[0].median, 2.5);  // h = 1.5: 2 + 0.5 (3 - 2)
  EXPECT_DOUBLE_EQ(b[0].q1, 1.75);     // h = 0.75: 1 + 0.75 (2 - 1)
  EXPECT_DOUBLE_EQ(b[0].q3, 4.75);     // h = 2.25: 3 + 0.25 (10 - 3)
  EXPECT_EQ(b[1].iteration, 10);
  EXPECT_EQ(b[1].agents, 2u);
  EXPECT_DOUBLE_EQ(b[1].median, 5.0);
  EXPECT_DOUBLE_EQ(b[1].q1, 4.5);
  EXPECT_DOUBLE_EQ(b[1].q3, 5.5);
}

TEST(TrustRegionFigure, ShownAgentsSitAtTheScoreQuartiles) {
  // Sorted: positions 1 (10), 3 (20), 4 (30), 2 (40), 0 (50); ranks 1, 2, 3.
  EXPECT_EQ(quartile_agents({50, 10, 40, 20, 30}), (std::vector<std::size_t>{3, 4, 2}));
  // Ten agents in order: ranks round(2.25) = 2, round(4.5) = 5, round(6.75) = 7.
  EXPECT_EQ(quartile_agents({0, 1, 2, 3, 4, 5, 6, 7, 8, 9}), (std::vector<std::size_t>{2, 5, 7}));
  // Four tied agents: ranks 1, 2, 2 by position; a repeated rank is drawn once.
  EXPECT_EQ(quartile_agents({5, 5, 5, 5}), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(quartile_agents({7}), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(quartile_agents({}).empty());
}

TEST(TrustRegionFigure, SyntheticStudyPanelsAndScript) {
  auto b =
      testing::build_synthetic_report("trust_region_figure", testing::synth_study_toml(),
                                      [](testing::SyntheticStore& st) { testing::fill_synth(st); });
  const TrustRegionPanels p = build_trust_region_panels(b->report.summaries, "Hopper-v2", "train");
  ASSERT_EQ(p.series.size(), 4u);  // ppo, ppo-m, trpo, trpo-plus
  ASSERT_TRUE(p.clip_eps.has_value());
  EXPECT_DOUBLE_EQ(*p.clip_eps, 0.2);
  ASSERT_TRUE(p.trpo_max_kl.has_value());
  EXPECT_DOUBLE_EQ(*p.trpo_max_kl, 0.07);
  const TrustRegionSeries& ppo = p.series[0];
  EXPECT_EQ(ppo.algo, "ppo");
  ASSERT_EQ(ppo.agents.size(), 4u);
  // Scores are 2513 + (-60, -20, 20, 60): ranks 1, 2, 2 give replicates 1 and 2.
  ASSERT_EQ(ppo.shown.size(), 2u);
  EXPECT_EQ(ppo.agents[ppo.shown[0]]->replicate, 1);
  EXPECT_EQ(ppo.agents[ppo.shown[1]]->replicate, 2);
  // Return at iteration i: 2513 + offset + 3 (i - 7); the quartiles of the offsets are -30, 0, 30.
  ASSERT_EQ(ppo.reward.size(), 10u);
  EXPECT_DOUBLE_EQ(ppo.reward[9].median, 2513.0 + 6.0);
  EXPECT_DOUBLE_EQ(ppo.reward[9].q1, 2513.0 + 6.0 - 30.0);
  EXPECT_DOUBLE_EQ(ppo.reward[9].q3, 2513.0 + 6.0 + 30.0);
  // Diagnostics every 2 iterations, the same for every agent: mean KL 0.001 (i + 1), max KL
  // 0.01 (i + 1), max ratio 1.1 + 0.05 i.
  ASSERT_EQ(ppo.mean_kl.size(), 5u);
  EXPECT_EQ(ppo.mean_kl[4].iteration, 8);
  EXPECT_DOUBLE_EQ(ppo.mean_kl[4].median, 0.009);
  EXPECT_DOUBLE_EQ(ppo.mean_kl[4].q1, 0.009);
  EXPECT_DOUBLE_EQ(ppo.max_kl[4].q3, 0.09);
  EXPECT_DOUBLE_EQ(ppo.max_ratio[4].median, 1.5);

  const std::string dir = testing::temp_dir("trust_region_figure_out");
  const TrustRegionFigure f = write_trust_region_figure(p, "final5", dir);
  EXPECT_EQ(f.figure.id, "trust_region_Hopper-v2_train");
  const std::string gp = testing::read_text(dir + "/" + f.script);
  EXPECT_NE(gp.find("PPO (n=4)"), std::string::npos) << gp;
  EXPECT_NE(gp.find("PPO clip 1+ε = 1.2"), std::string::npos) << gp;
  EXPECT_NE(gp.find("TRPO bound δ = 0.07"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set logscale y\n"), std::string::npos) << gp;
  // The mean-KL axis reaches past the bound (0.07, above every agent's 0.009): 1.08 x 0.07.
  EXPECT_NE(gp.find("set yrange [0:0.0756]"), std::string::npos) << gp;
  EXPECT_NE(f.figure.caption.find("measured on the train batch after the policy step"),
            std::string::npos)
      << f.figure.caption;
  // The legend: one line per mark and panel, the bounds last.
  ASSERT_EQ(f.figure.legend.size(), 8u);
  EXPECT_EQ(f.figure.legend[1].find("Thin lines: 2 agents of each algorithm"), 0u);
  EXPECT_EQ(f.figure.legend[6], "Dashed: the PPO clip 1+eps = 1.2.");
  EXPECT_EQ(f.figure.legend[7].find("Dotted: the TRPO bound delta = 0.07"), 0u);
  // Per series: bands, scatter, and two blocks per shown agent; 4 x (3 + 2 x 2) blocks.
  const std::string dat = testing::read_text(dir + "/trust_region_Hopper-v2_train.dat");
  std::size_t blocks = 0;
  for (std::size_t at = 0; (at = dat.find("\n\n\n", at)) != std::string::npos; ++at) ++blocks;
  EXPECT_EQ(blocks, 28u);
}

}  // namespace
}  // namespace codelevel::report
