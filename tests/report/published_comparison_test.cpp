// Other implementations' published numbers beside our agents (report/published_comparison.h),
// against values worked out by hand from the synthetic store (every agent of a cell: max = the
// cell's target + its offset + 6, last100 = target + 9.5) and the suite's file of sources.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "fixtures.h"
#include "report/html_report.h"
#include "report/study_report.h"
#include "report/table_render.h"

namespace codelevel::report {
namespace {

// The synthetic study whose report declares two sources: Tianshou's (score max; PPO and TRPO)
// and openrlbenchmark's baselines PPO2 (score last100; PPO).
std::string published_toml() {
  std::string t = testing::synth_study_toml();
  const std::string from = "aggregates = [\"aai\", \"acli\", \"rliable\"]\n";
  t.replace(t.find(from), from.size(),
            from + "published = [\"tianshou-ppo-trpo-v3\", \"openrlbenchmark-baselines-ppo2\"]\n");
  return t;
}

TEST(PublishedComparison, TheirNumbersBesideOursUnderTheNearestScore) {
  const std::string toml = published_toml();
  const auto b =
      testing::build_synthetic_report("published", toml, [&](testing::SyntheticStore& st) {
        testing::fill_synth(st, testing::paper_mean, nullptr, toml);
      });
  const StudyReport& r = b->report;
  // Tianshou: PPO and TRPO on the study's two tasks (its Humanoid-v2 numbers have no cell here);
  // baselines PPO2: PPO on both.
  ASSERT_EQ(r.published.size(), 6u);
  const PublishedRow& ppo_walker_max = r.published[0];
  EXPECT_EQ(ppo_walker_max.source, 0u);
  EXPECT_EQ(ppo_walker_max.algo, "ppo");
  EXPECT_EQ(ppo_walker_max.env, "Walker2d-v2");
  EXPECT_DOUBLE_EQ(ppo_walker_max.theirs.mean, 3589);
  EXPECT_DOUBLE_EQ(*ppo_walker_max.ours.mean, 3292 + 6);   // max = the paper's mean + 6
  EXPECT_EQ(ppo_walker_max.place, PublishedPlace::above);  // our agents' max: 3238..3358
  EXPECT_EQ(r.published[2].algo, "trpo");
  EXPECT_EQ(r.published[2].env, "Walker2d-v2");
  EXPECT_DOUBLE_EQ(*r.published[2].ours.mean, 2791 + 6);
  // TRPO Hopper-v2: Tianshou's 2046 against our max 2049, agents 1989..2109.
  EXPECT_EQ(r.published[3].env, "Hopper-v2");
  EXPECT_EQ(r.published[3].place, PublishedPlace::inside);
  // Baselines PPO2 under last100 (every agent's last 100 episodes average the target + 9.5, so
  // the CI is that one value): above on Walker2d-v2, below on Hopper-v2.
  EXPECT_EQ(r.published[4].source, 1u);
  EXPECT_DOUBLE_EQ(*r.published[4].ours.mean, 3292 + 9.5);
  EXPECT_EQ(r.published[4].place, PublishedPlace::above);
  EXPECT_DOUBLE_EQ(*r.published[5].ours.mean, 2513 + 9.5);
  EXPECT_EQ(r.published[5].place, PublishedPlace::below);

  const std::string md = render_markdown(r);
  EXPECT_NE(md.find("\n## Other implementations' published numbers\n"), std::string::npos) << md;
  // 3356.49 - 3301.5 = +55 (+1.7%); 2158.65 - 2522.5 = -364 (-14.4%).
  EXPECT_NE(md.find("| openrlbenchmark-baselines-ppo2 | openai/baselines PPO2 | PPO Walker2d-v2 | "
                    "v2 tasks, 3 seeds, 1000000 env steps | mean return of the last 100 training "
                    "episodes (ours: last100) | 3356 ± 323 (3) | 3302 [3302, 3302] (n=4) | "
                    "+55 (+1.7%), above our CI |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 2159 ± 302 (3) | 2523 [2523, 2523] (n=4) | -364 (-14.4%), below our CI |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("\nOther implementations' published means against our CIs (nearest score "
                    "definition): 1 of 6 in our CI, 4 above, 1 below.\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- tianshou-ppo-trpo-v3: Tianshou PPO and TRPO; thu-ml/tianshou"),
            std::string::npos)
      << md;
  const std::string html = render_html(r, nullptr);
  EXPECT_NE(html.find("<table id=\"published\">"), std::string::npos);
  EXPECT_NE(html.find("<ul id=\"published-sources\">"), std::string::npos);
}

TEST(PublishedComparison, NoSectionWithoutTheDeclaration) {
  const auto b =
      testing::build_synthetic_report("unpublished", testing::synth_study_toml(),
                                      [](testing::SyntheticStore& st) { testing::fill_synth(st); });
  EXPECT_TRUE(b->report.published.empty());
  EXPECT_EQ(render_markdown(b->report).find("published numbers"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
