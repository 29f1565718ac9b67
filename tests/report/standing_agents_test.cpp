// Standing still (report/standing_agents.h): which episodes stand, how an agent is classified
// (end of run, onset, longest spell), and the cell's counts, groups' means, the count's sd and the
// paper's mean as a standing fraction, all against hand-computed values.
#include "report/standing_agents.h"

#include <cmath>

#include <gtest/gtest.h>

#include "fixtures.h"
#include "report/cell_summary.h"
#include "report/html_report.h"
#include "report/table_render.h"

namespace codelevel::report {
namespace {

StoredEpisode stand(int iteration) { return {iteration, 1000, 1000.0, true}; }
StoredEpisode fall(int iteration) { return {iteration, 200, 400.0, false}; }
StoredEpisode hop(int iteration) { return {iteration, 1000, 2500.0, true}; }

TEST(StandingAgents, AnEpisodeStandsOnlyAtTheTimeLimitBelowTheBound) {
  EXPECT_TRUE(episode_stands({0, 1000, 1499.0, true}, 1.5));
  EXPECT_FALSE(episode_stands({0, 1000, 1500.0, true}, 1.5));
  EXPECT_FALSE(episode_stands({0, 999, 999.0, false}, 1.5));  // fell (or was cut) before the limit
  EXPECT_FALSE(episode_stands({0, 0, 0.0, true}, 1.5));
}

// 12 iterations. Standing iterations (more than half of their episodes stand): 1; 3, 4, 6 (5 has
// no episode, so the spell goes on); 8-11. Iteration 2 is half standing, which is not more than
// half. The last 5 iterations (7-11) hold 1 hopping and 8 standing episodes: the agent ends
// standing, onset 8; the longest spell counts 4 iterations (3, 4, 6 is 3).
TEST(StandingAgents, ClassifiesAnAgentByItsLastIterationsAndFindsTheOnset) {
  AgentRun run;
  run.replicate = 3;
  run.mean_returns.assign(12, 0.0);
  run.episodes = {fall(0),  fall(0),  stand(1), stand(1), stand(2), fall(2),
                  stand(3), stand(3), stand(4), stand(4), stand(6), hop(7)};
  for (int i = 8; i < 12; ++i) run.episodes.insert(run.episodes.end(), {stand(i), stand(i)});
  const StandingAgent a = classify_standing(run, 1234.0, 1.5);
  EXPECT_EQ(a.replicate, 3);
  EXPECT_EQ(a.score, 1234.0);
  EXPECT_TRUE(a.at_end);
  ASSERT_TRUE(a.onset.has_value());
  EXPECT_EQ(*a.onset, 8);
  EXPECT_EQ(a.longest_spell, 4);

  // Half of the window standing is not "most": 4 standing, 4 hopping in iterations 7-11.
  AgentRun half;
  half.mean_returns.assign(12, 0.0);
  for (int i = 0; i < 7; ++i) half.episodes.push_back(stand(i));
  half.episodes.insert(half.episodes.end(), {hop(7), hop(8), hop(9), hop(10), stand(11), stand(11),
                                             stand(11), stand(11)});
  const StandingAgent h = classify_standing(half, 0.0, 1.5);
  EXPECT_FALSE(h.at_end);
  EXPECT_FALSE(h.onset.has_value());
  EXPECT_EQ(h.longest_spell, 7);  // iterations 0-6
}

// Exported results keep only the last episodes and every truncated one; with the iterations'
// episode counts the classification is the same as from every episode.
TEST(StandingAgents, TruncatedEpisodesAndTheIterationCountsClassifyAsEveryEpisodeDoes) {
  AgentRun full;
  full.mean_returns.assign(30, 0.0);
  full.episodes_per_iteration.assign(30, 0);
  int idx = 0;
  for (int i = 0; i < 30; ++i) {
    // Iterations 0-9 fall (5 short episodes), 10-14 stand, 15-17 stand once and fall twice (not
    // standing: 1 of 3), 18-29 stand.
    std::vector<StoredEpisode> here;
    if (i < 10) here.assign(5, fall(i));
    if ((i >= 10 && i < 15) || i >= 18) here = {stand(i), stand(i)};
    if (i >= 15 && i < 18) here = {stand(i), fall(i), fall(i)};
    for (StoredEpisode& e : here) {
      e.idx = idx++;
      full.episodes.push_back(e);
      ++full.episodes_per_iteration[static_cast<std::size_t>(i)];
    }
  }
  AgentRun exported = full;
  exported.episodes.clear();
  for (const StoredEpisode& e : full.episodes) {
    if (e.truncated || e.idx >= idx - 4) exported.episodes.push_back(e);
  }
  ASSERT_LT(exported.episodes.size(), full.episodes.size());
  AgentRun uncounted = full;
  uncounted.episodes_per_iteration.clear();
  for (const AgentRun* run : {&full, &exported, &uncounted}) {
    const StandingAgent a = classify_standing(*run, 0.0, 1.5);
    EXPECT_TRUE(a.at_end);
    ASSERT_TRUE(a.onset.has_value());
    EXPECT_EQ(*a.onset, 18);
    EXPECT_EQ(a.longest_spell, 12);
  }
  // Without the counts, the exported episodes alone would see iterations 15-17 as standing (their
  // falls are not on record), and the spell would start at 10.
  AgentRun exported_uncounted = exported;
  exported_uncounted.episodes_per_iteration.clear();
  const StandingAgent u = classify_standing(exported_uncounted, 0.0, 1.5);
  EXPECT_EQ(*u.onset, 10);
  EXPECT_EQ(u.longest_spell, 20);
}

AgentRun agent(int replicate, double score, bool standing) {
  AgentRun run;
  run.replicate = replicate;
  run.mean_returns.assign(10, score);  // final5 = score
  for (int i = 0; i < 10; ++i) run.episodes.push_back(standing ? stand(i) : hop(i));
  return run;
}

// Two agents end standing (final5 1000, 1020), two hop (3000, 3200): p = 2/4, the groups' means
// 1010 and 3100, gap 2090; count's sd 2090 sqrt(0.25 / 4) = 522.5 at n = 4 and
// 2090 sqrt(0.25 / 80) = 116.8346 at the paper's 80; the paper's 2043 is the mixture at
// p = (3100 - 2043) / 2090 = 0.505742. Wilson 95% for 2/4: 0.5 -/+ 1.959964/1.960365 *
// sqrt(0.0625 + 0.060023) = 0.5 -/+ 0.349961. The Walker2d-v2 cell is not declared: no entry.
TEST(StandingAgents, CellCountsGroupMeansAndTheCountsSpreadMatchHandValues) {
  StudyResults results;
  CellResults hopper;
  hopper.key = {"trpo", "Hopper-v2", {}};
  hopper.finished = {agent(0, 1000, true), agent(1, 3000, false), agent(2, 1020, true),
                     agent(3, 3200, false)};
  CellResults walker;
  walker.key = {"trpo", "Walker2d-v2", {}};
  walker.finished = {agent(0, 1000, true), agent(1, 1000, true)};
  results.cells = {hopper, walker};
  const std::vector<CellSummary> summaries =
      summarize_cells(results, stats::Score::final5, stats::BootstrapParams{});
  const std::vector<std::optional<stats::PaperCell>> paper = {stats::PaperCell{2043, 1948, 2136},
                                                              std::nullopt};
  const std::vector<StandingCell> cells = standing_cells(results, summaries, {{"Hopper-v2", 1.5}},
                                                         paper, stats::Score::final5, 80, 0.95);
  ASSERT_EQ(cells.size(), 1u);
  const StandingCell& c = cells[0];
  EXPECT_EQ(c.summary, 0u);
  EXPECT_EQ(c.agents.size(), 4u);
  EXPECT_EQ(c.at_end, 2);
  EXPECT_EQ(c.stood, 2);
  EXPECT_DOUBLE_EQ(*c.mean_standing, 1010.0);
  EXPECT_DOUBLE_EQ(*c.mean_moving, 3100.0);
  EXPECT_NEAR(*c.count_sd_ours, 522.5, 1e-9);
  EXPECT_NEAR(*c.count_sd_paper, 116.8346, 1e-4);
  EXPECT_NEAR(*c.paper_fraction, 0.505742, 1e-6);
  EXPECT_DOUBLE_EQ(c.fraction.value, 0.5);
  EXPECT_NEAR(c.fraction.lo, 0.5 - 0.349961, 1e-5);
  EXPECT_NEAR(c.fraction.hi, 0.5 + 0.349961, 1e-5);
  ASSERT_TRUE(c.agents[0].onset.has_value());
  EXPECT_EQ(*c.agents[0].onset, 0);
  EXPECT_FALSE(c.agents[1].onset.has_value());
}

// With one group only there is no spread from the count and no mixture.
TEST(StandingAgents, OneGroupHasNoCountSpreadAndNoMixture) {
  StudyResults results;
  CellResults hopper;
  hopper.key = {"ppo", "Hopper-v2", {}};
  hopper.finished = {agent(0, 3000, false), agent(1, 3100, false)};
  results.cells = {hopper};
  const auto summaries = summarize_cells(results, stats::Score::final5, stats::BootstrapParams{});
  const auto cells =
      standing_cells(results, summaries, {{"Hopper-v2", 1.5}}, {stats::PaperCell{2513, 2391, 2632}},
                     stats::Score::final5, 80, 0.95);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].at_end, 0);
  EXPECT_FALSE(cells[0].mean_standing.has_value());
  EXPECT_DOUBLE_EQ(*cells[0].mean_moving, 3050.0);
  EXPECT_FALSE(cells[0].count_sd_ours.has_value());
  EXPECT_FALSE(cells[0].paper_fraction.has_value());
}

// End to end from a store: the synthetic study declares standing on Hopper-v2; its trpo/Hopper-v2
// cell has two agents standing from the first iteration (episodes of 1000 steps at the time limit
// earning 1000, final5 1000 and 1110) and two hopping (3000 per episode, final5 3000 and 3200).
// p = 2/4; means 1055 and 3100, gap 2045: count's sd 2045 sqrt(0.25 / 4) = 511.25 and
// 2045 sqrt(0.25 / 80) = 114.32; the paper's 2043 as a fraction (3100 - 2043) / 2045 = 0.5169.
TEST(StandingAgents, TheReportShowsTheCellsOfTheDeclaredTask) {
  std::string toml = testing::synth_study_toml();
  toml.replace(toml.find("aggregates = "), 0, "standing = { \"Hopper-v2\" = 1.5 }\n");
  const auto b =
      testing::build_synthetic_report("standing", toml, [&](testing::SyntheticStore& st) {
        testing::fill_synth(
            st, testing::paper_mean,
            [](const std::string& a, const std::string& e) {
              return a == "trpo" && e == "Hopper-v2";
            },
            toml);
        const struct {
          double score;
          double episode_return;
        } agents[] = {{1000, 1000}, {3000, 3000}, {1110, 1000}, {3200, 3000}};
        for (int r = 0; r < 4; ++r) {
          testing::SyntheticRun run;
          run.study = "synth";
          run.cell = "trpo/Hopper-v2";
          run.algo = "trpo";
          run.env = "Hopper-v2";
          run.replicate = r;
          run.mean_returns.assign(10, agents[r].score);
          run.episodes.assign(20, agents[r].episode_return);
          run.episodes_truncated = true;
          st.add_run(run);
        }
      });
  const StudyReport& r = b->report;
  ASSERT_EQ(r.standing.size(), 4u);  // ppo, ppo-m, trpo, trpo-plus on Hopper-v2
  const StandingCell* trpo = nullptr;
  for (const StandingCell& c : r.standing) {
    EXPECT_EQ(r.summaries[c.summary].cell->key.env, "Hopper-v2");
    if (r.summaries[c.summary].cell->key.algo == "trpo")
      trpo = &c;
    else
      EXPECT_EQ(c.at_end, 0);  // fill_synth's episodes terminate (not truncated)
  }
  ASSERT_NE(trpo, nullptr);
  EXPECT_EQ(trpo->at_end, 2);
  EXPECT_EQ(trpo->stood, 2);
  EXPECT_NEAR(*trpo->count_sd_ours, 511.25, 1e-9);
  const std::string row =
      "| TRPO | Hopper-v2 | 4 | 2 (0.50 [0.15, 0.85]) | 0, 0 | 2 | 1055 | 3100 | 511 / 114 | 0.52 "
      "|";
  const std::string md = render_markdown(r);
  EXPECT_NE(md.find(row), std::string::npos) << md;
  // Above the table: the bound, then one line per column it explains.
  const std::size_t table = md.find("| Cell | Task | agents | standing at the end");
  for (const char* line :
       {"The bound is Hopper-v2 1.5 reward per step;",
        "\n- Standing at the end: most episodes of the agent's last 5 iterations stand.\n",
        "\n- Stood: agents with a spell of at least 10 standing iterations at any time.\n",
        "\n- Paper's mean as a fraction: "}) {
    EXPECT_LT(md.find(line), table) << line;
  }
  const std::string html = render_html(r, nullptr);
  EXPECT_NE(html.find("<table id=\"standing\">"), std::string::npos);
  EXPECT_NE(html.find("<td>511 / 114</td><td>0.52</td>"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
