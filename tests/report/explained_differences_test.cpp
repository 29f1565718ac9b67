// The section "Differences from the paper and what was tested": the synthetic table's cells whose
// CI excludes the paper's, the studies in the same store that declare they explain them, and the
// computed verdicts, against values computed by hand.
//
// The table (study "synth", paper Table 2): trpo/Walker2d-v2 has 8 agents with final5 scores
// A = 3231, 3271, 3311, 3351 (replicates 0-3) and B = 3431, 3471, 3511, 3551 (4-7): mean 3391,
// paper 2791 [2709, 2873], ours higher by +600 (+21.5%). trpo/Hopper-v2 is at 1543 +- 60 against
// the paper's 2043 [1948, 2136] (ours lower, -500, -24.5%); every other cell sits at the paper's
// mean (CIs overlap). Welch t-tests (unbiased variances; A: 8000/3, the 8: 96000/7):
//   A vs B: diff -200, t = -5.477, df = 6, p = 0.00155
//   3181, 3221, 3261, 3301 (mean 3241) vs the 8: diff -150 (-4.4%), t = -3.074, df = 9.981,
//     p = 0.0118
//   3341, 3381, 3421, 3461 (mean 3401) vs the 8: diff +10 (+0.3%), t = 0.2049, df = 9.981,
//     p = 0.842
// (Welch-Satterthwaite df; p = I_{df/(df+t^2)}(df/2, 1/2), the regularised incomplete beta.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "fixtures.h"
#include "report/html_report.h"
#include "report/table_render.h"
#include "report/vocabulary.h"
#include "stats/power.h"

namespace codelevel::report {
namespace {

using testing::add_agent;
using testing::build_synthetic_report;
using testing::fill_synth;
using testing::paper_mean;
using testing::synth_study_toml;
using testing::synthetic_run_id;
using testing::SyntheticRun;
using testing::SyntheticStore;

const std::string kTableCell = "trpo/Walker2d-v2";

// A list item's words and its nested items' and paragraphs', one line each, nested two spaces
// deeper.
std::string outline(const doc::ListItem& item, const std::string& indent = "") {
  std::string out = indent + item.text.plain() + "\n";
  for (const doc::ListItem& child : item.items) out += outline(child, indent + "  ");
  for (const doc::Paragraph& p : item.paragraphs) out += indent + "  " + p.text.plain() + "\n";
  return out;
}

// Whether `text` holds `part` (the text in the failure message if not).
::testing::AssertionResult holds(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no \"" << part << "\" in:\n" << text;
}

// A two-cell explain study of synth's trpo/Walker2d-v2 on grid key `key` (true, false).
std::string explain_toml(const std::string& name, const std::string& key,
                         const std::string& candidate) {
  return "name = \"" + name + R"("
score = "final5"
agents = 4
steps = 20480
envs = ["Walker2d-v2"]
algos = ["trpo"]
[[grid]]
key = ")" +
         key + R"("
values = [true, false]
[report]
explains = { study = "synth", cell = "trpo/Walker2d-v2", candidate = ")" +
         candidate + "\" }\n";
}

// The synthetic table: trpo/Walker2d-v2 at A and B (8 agents), trpo/Hopper-v2 500 below the paper.
void fill_table(SyntheticStore& st) {
  fill_synth(st, [](const std::string& algo, const std::string& env) {
    if (algo == "trpo") return env == "Walker2d-v2" ? 3291.0 : paper_mean(algo, env) - 500.0;
    return paper_mean(algo, env);
  });
  for (int r = 0; r < 4; ++r) {
    const double v = 3431.0 + 40.0 * r;
    add_agent(st, "trpo", "Walker2d-v2", 4 + r, {v, v, v, v, v});
  }
}

// Registers `name` (definition `toml`): its `key`=true cell is the table cell's replicates 0-3
// (shared runs), its `key`=false cell four agents of its own with these final5 scores.
void add_explain(SyntheticStore& st, const std::string& name, const std::string& key,
                 const std::string& candidate, const std::vector<double>& scores) {
  st.add_study(name, explain_toml(name, key, candidate));
  for (int r = 0; r < 4; ++r) {
    st.add_study_run(name, synthetic_run_id("synth", kTableCell, r),
                     kTableCell + "/" + key + "=true", r);
    SyntheticRun run;
    run.study = name;
    run.cell = kTableCell + "/" + key + "=false";
    run.algo = "trpo";
    run.env = "Walker2d-v2";
    run.replicate = r;
    run.mean_returns.assign(5, scores[static_cast<std::size_t>(r)]);
    for (int e = 0; e < 20; ++e) run.episodes.push_back(scores[static_cast<std::size_t>(r)]);
    st.add_study_run(name, st.add_run(run), run.cell, r);
  }
}

// The Markdown section "Differences from the paper and what was tested" of `r` ("" if none).
std::string section(const StudyReport& r) {
  const std::string md = render_markdown(r);
  const std::size_t start = md.find("\n## Differences from the paper");
  if (start == std::string::npos) return "";
  return md.substr(start, md.find("\n## ", start + 1) - start);
}

// The differing cell `cell` of the report, or nullptr.
const ExplainedDifference* difference(const StudyReport& r, const std::string& cell) {
  for (const ExplainedDifference& d : r.explained.cells) {
    if (cell_string(d.ours.cell->key) == cell) return &d;
  }
  return nullptr;
}

TEST(ExplainedDifferences, ALinkedCellThatMovesTheScoreExplainsTheDifference) {
  const auto b =
      build_synthetic_report("explain-moved", synth_study_toml(), [](SyntheticStore& st) {
        fill_table(st);
        add_explain(st, "explain-a", "push_terminal_observation", "candidate A",
                    {3181, 3221, 3261, 3301});
      });
  const StudyReport& r = b->report;
  ASSERT_EQ(r.explained.cells.size(), 2u);  // trpo/Walker2d-v2 and trpo/Hopper-v2 only
  const ExplainedDifference* d = difference(r, kTableCell);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->vs_paper.verdict, Verdict::higher);
  EXPECT_NEAR(d->vs_paper.diff, 600.0, 1e-9);
  ASSERT_EQ(d->studies.size(), 1u);
  const ExplainStudy& s = d->studies[0];
  EXPECT_EQ(s.name, "explain-a");
  EXPECT_TRUE(s.registered);
  ASSERT_EQ(s.cells.size(), 2u);

  const ExplainCell& shared = s.cells[0];
  EXPECT_EQ(shared.shared_runs, 4u);
  EXPECT_EQ(shared.baseline_agents, 4u);
  EXPECT_NEAR(shared.baseline_mean, 3491.0, 1e-9);
  ASSERT_TRUE(shared.welch);
  EXPECT_NEAR(shared.welch->t, -5.477226, 1e-5);
  EXPECT_NEAR(shared.welch->df, 6.0, 1e-9);
  EXPECT_NEAR(shared.welch->p_value, 0.0015474, 1e-6);
  EXPECT_FALSE(shared.moved);  // p < 0.05, but the table's own configuration
  // Both arms s^2 = 8000/3 over 4 agents: se = sqrt(2 * 8000/12) = 36.515, df 6; the noncentral
  // t's delta with power 0.8 at t_{0.975,6} = 2.4469 is 3.36689 (mpmath numerical integration,
  // as tests/stats/power_test.cpp), so 3.36689 * 36.515 = 122.94 (the shifted t gave 122.4).
  EXPECT_NEAR(shared.min_detectable, 122.9416, 1e-3);

  const ExplainCell& variant = s.cells[1];
  EXPECT_EQ(variant.shared_runs, 0u);
  EXPECT_EQ(variant.baseline_agents, 8u);
  EXPECT_NEAR(variant.baseline_mean, 3391.0, 1e-9);
  EXPECT_NEAR(variant.diff, -150.0, 1e-9);
  ASSERT_TRUE(variant.welch);
  EXPECT_NEAR(variant.welch->t, -3.074085, 1e-5);
  EXPECT_NEAR(variant.welch->df, 9.980989, 1e-5);
  EXPECT_NEAR(variant.welch->p_value, 0.0117838, 1e-6);
  EXPECT_TRUE(variant.moved);
  // se^2 = 8000/12 + 96000/56 = 2380.95 (se 48.795), df 9.981;
  // (t_{0.975} + t_{0.8}) se = (2.2285 + 0.8792) * 48.795 = 151.6.
  EXPECT_NEAR(variant.min_detectable, 151.6, 0.2);
  ASSERT_TRUE(variant.vs_paper);
  EXPECT_EQ(variant.vs_paper->verdict, Verdict::higher);
  EXPECT_NEAR(variant.vs_paper->diff, 450.0, 1e-9);

  const ExplainedConclusion moved = conclude_explained(*d);
  EXPECT_EQ(moved.cell, "trpo/Walker2d-v2");
  EXPECT_EQ(moved.toward, std::vector<std::string>{"candidate A"});
  EXPECT_TRUE(moved.still.empty());
  EXPECT_TRUE(moved.away.empty());
  EXPECT_FALSE(moved.underpowered);
  EXPECT_EQ(moved.agents_needed, -1);
  EXPECT_EQ(outline(explained_conclusion(*d)),
            "trpo/Walker2d-v2: moved toward the paper's value (Welch p < 0.05).\n"
            "  Moved toward it by changing:\n"
            "    candidate A\n");
  const std::string md = render_markdown(r);
  EXPECT_TRUE(holds(md, "\n## Differences from the paper and what was tested\n"));
  EXPECT_TRUE(holds(md, "paper 2791 [2709, 2873]: ours higher, +600 (+21.5%)\n"));
  EXPECT_TRUE(holds(md, "  - explain-a, testing candidate A\n"));
  EXPECT_TRUE(holds(md,
                    ". Against the paper's CI: ours higher, +500 (+17.9%). Shares 4 of its 4 "
                    "runs with the table's cell (its configuration). Against the table cell's "
                    "other agents, 3491 (n=4): -200 (-5.7%), Welch t-test p = 0.00155 (detects "
                    "123 with 80% power).\n"));
  EXPECT_TRUE(holds(md, "    - trpo/Walker2d-v2/push_terminal_observation=false: 3241 ["));
  EXPECT_TRUE(holds(md,
                    ". Against the paper's CI: ours higher, +450 (+16.1%). Against the table's "
                    "cell, 3391 (n=8): -150 (-4.4%), Welch t-test p = 0.0118 (detects 152 with "
                    "80% power): moved the score.\n"));
  EXPECT_TRUE(holds(md,
                    "  - **trpo/Walker2d-v2: moved toward the paper's value (Welch p < 0.05).**\n"
                    "    - Moved toward it by changing:\n"
                    "      - candidate A\n"));
  EXPECT_TRUE(holds(render_html(r, nullptr), "<b>trpo/Walker2d-v2: moved toward the paper"));
}

TEST(ExplainedDifferences, ADifferingCellWithoutALinkedStudyHasNoCandidate) {
  const auto b = build_synthetic_report("explain-none", synth_study_toml(), fill_table);
  const ExplainedDifference* d = difference(b->report, "trpo/Hopper-v2");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->vs_paper.verdict, Verdict::lower);
  EXPECT_TRUE(d->studies.empty());
  EXPECT_EQ(outline(explained_conclusion(*d)), "trpo/Hopper-v2: no candidate tested yet.\n");
  const std::string md = section(b->report);
  EXPECT_TRUE(holds(md, "paper 2043 [1948, 2136]: ours lower, -500 (-24.5%)\n"));
  // Cells whose CI overlaps the paper's get no entry.
  EXPECT_FALSE(holds(md, "- ppo/Walker2d-v2:"));
  EXPECT_FALSE(holds(md, "- trpo-plus/Hopper-v2:"));
}

// With the "scores" aggregate the closing line also gives the same agents' verdicts under the
// other score definitions: trpo/Hopper-v2's max (1543 + offset + 6) and last100 (episode returns
// 1543..1562, mean 1552.5) are both below the paper's CI too.
TEST(ExplainedDifferences, TheClosingLineGivesTheOtherScoreDefinitions) {
  std::string toml = synth_study_toml();
  const std::string from = "aggregates = [\"aai\", \"acli\", \"rliable\"]";
  ASSERT_NE(toml.find(from), std::string::npos);
  toml.replace(toml.find(from), from.size(),
               "aggregates = [\"aai\", \"acli\", \"rliable\", \"scores\"]");
  const auto b = build_synthetic_report("explain-scores", toml, fill_table);
  const ExplainedDifference* d = difference(b->report, "trpo/Hopper-v2");
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->other_scores.size(), 2u);
  EXPECT_EQ(d->other_scores[0].first, stats::Score::max);
  EXPECT_EQ(d->other_scores[1].second, Verdict::lower);
  EXPECT_EQ(outline(explained_conclusion(*d)),
            "trpo/Hopper-v2: no candidate tested yet.\n"
            "  The same agents under the other score definitions: max ours lower, last100 ours "
            "lower.\n");
}

TEST(ExplainedDifferences, CandidatesThatDoNotMoveTheScoreLeaveItUnexplained) {
  const auto b =
      build_synthetic_report("explain-unexplained", synth_study_toml(), [](SyntheticStore& st) {
        fill_table(st);
        add_explain(st, "explain-b", "welford_first_sample_quirk", "candidate B",
                    {3341, 3381, 3421, 3461});
        st.add_study("explain-c", explain_toml("explain-c", "reward_scaling", "candidate C"));
      });
  const ExplainedDifference* d = difference(b->report, kTableCell);
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->studies.size(), 2u);
  const ExplainCell& variant = d->studies[0].cells.at(1);
  EXPECT_NEAR(variant.diff, 10.0, 1e-9);
  ASSERT_TRUE(variant.welch);
  EXPECT_NEAR(variant.welch->t, 0.204939, 1e-5);
  EXPECT_NEAR(variant.welch->p_value, 0.841739, 1e-5);
  EXPECT_FALSE(variant.moved);
  // explain-c is registered without runs: every cell is listed, not yet run.
  EXPECT_EQ(d->studies[1].name, "explain-c");
  ASSERT_EQ(d->studies[1].cells.size(), 2u);
  EXPECT_EQ(explain_cell_text(d->studies[1].cells[1]),
            "trpo/Walker2d-v2/reward_scaling=false: not yet run.");
  EXPECT_EQ(outline(explained_conclusion(*d)),
            "trpo/Walker2d-v2: unexplained by the tested candidates.\n"
            "  Tested without effect (no Welch p < 0.05):\n"
            "    candidate B\n"
            "    With 80% power its comparisons detect differences of at least 152. The difference "
            "to the paper is +600.\n"
            "  Not yet run:\n"
            "    candidate C\n");
  EXPECT_TRUE(holds(render_markdown(b->report),
                    "Against the table's cell, 3391 (n=8): +10 (+0.3%), Welch t-test p = 0.842 "
                    "(detects 152 with 80% power).\n"));
}

// A study whose only axis toggles a switch that cannot act on the table cell's configuration
// (report/inert_switches.h: the first-sample quirk without reward scaling by returns) compares
// seeds, not its candidate: it is listed as such and counts as no test; the return reset, inert
// there too and without a study, is named as not tested.
TEST(ExplainedDifferences, AStudyOfASwitchThatCannotActComparesSeedsOnly) {
  // The table cell's configuration, and the study's quirk=false cell's: the same but the quirk.
  const std::string config =
      "step = \"trpo\"\nreward_scaling = \"none\"\nobservation_normalization = true\n";
  const std::string variant = kTableCell + "/welford_first_sample_quirk=false";
  auto fill = [&](const std::string& table_config, const std::string& variant_config) {
    return [=](SyntheticStore& st) {
      fill_table(st);
      add_explain(st, "explain-b", "welford_first_sample_quirk", "candidate B",
                  {3341, 3381, 3421, 3461});
      st.set_config(kTableCell, table_config);
      st.set_config(variant, variant_config);
    };
  };
  const auto b = build_synthetic_report("explain-inert", synth_study_toml(),
                                        fill(config + "welford_first_sample_quirk = true\n",
                                             config + "welford_first_sample_quirk = false\n"));
  const ExplainedDifference* d = difference(b->report, kTableCell);
  ASSERT_NE(d, nullptr);
  // The reward clipping and the switches the TRPO step never reads (gradient clipping, ratio
  // clip, policy optimizer) are inert too, but no paper candidate: not named. Catalog order.
  ASSERT_EQ(d->inert.size(), 6u);
  EXPECT_EQ(d->inert[0].key, "reward_clipping");
  EXPECT_EQ(d->inert[1].key, "gradient_clipping");
  EXPECT_EQ(d->inert[2].key, "clip_eps");
  EXPECT_EQ(d->inert[3].key, "policy_optimizer");
  EXPECT_EQ(d->inert[4].key, "reward_return_reset");
  EXPECT_EQ(d->inert[5].key, "welford_first_sample_quirk");
  ASSERT_EQ(d->studies.size(), 1u);
  const std::string why = "it acts only with reward_scaling = \"returns\"; this cell runs \"none\"";
  ASSERT_TRUE(d->studies[0].seeds_only);
  EXPECT_EQ(*d->studies[0].seeds_only, why);
  EXPECT_EQ(explain_study_text(d->studies[0]),
            "explain-b, testing candidate B. It cannot act on this cell (" + why +
                "), so its cells differ in seeds only and it is no test of the candidate.");
  const ExplainedConclusion none = conclude_explained(*d);
  ASSERT_EQ(none.inert.size(), 2u);
  EXPECT_EQ(none.inert[0].candidate, "candidate B");
  EXPECT_EQ(none.inert[0].study, "explain-b");
  EXPECT_EQ(none.inert[0].why, why);
  EXPECT_EQ(none.inert[1].study, "");  // an inert paper candidate without a study
  EXPECT_TRUE(none.toward.empty() && none.still.empty() && none.not_run.empty());
  EXPECT_EQ(outline(explained_conclusion(*d)),
            "trpo/Walker2d-v2: no candidate tested yet.\n"
            "  Cannot act on this cell's configuration:\n"
            "    candidate B (its study explain-b compares seeds only: " +
                why + ")\n    the reward-scaling return reset (not tested: " + why + ")\n");
  // Scaling by returns, where the quirk acts: the same study is a test again.
  const std::string returns = "step = \"trpo\"\nreward_scaling = \"returns\"\n";
  const auto acts = build_synthetic_report("explain-acts", synth_study_toml(),
                                           fill(returns + "welford_first_sample_quirk = true\n",
                                                returns + "welford_first_sample_quirk = false\n"));
  const ExplainedDifference* e = difference(acts->report, kTableCell);
  ASSERT_NE(e, nullptr);
  ASSERT_EQ(e->inert.size(), 3u);  // only what the TRPO step never reads
  EXPECT_EQ(e->inert[0].key, "gradient_clipping");
  EXPECT_EQ(e->inert[1].key, "clip_eps");
  EXPECT_EQ(e->inert[2].key, "policy_optimizer");
  EXPECT_FALSE(e->studies.at(0).seeds_only);
  EXPECT_TRUE(holds(outline(explained_conclusion(*e)), "unexplained by the tested candidates"));
  // A cell that also differs in a key that acts (here the budget) is a test, not seeds only.
  const auto budget = build_synthetic_report(
      "explain-budget", synth_study_toml(),
      fill(config + "welford_first_sample_quirk = true\niterations = 10\n",
           config + "welford_first_sample_quirk = false\niterations = 12\n"));
  EXPECT_FALSE(difference(budget->report, kTableCell)->studies.at(0).seeds_only);
}

// A candidate whose agents spread so widely that its comparison could not detect an effect the
// size of the table's difference to the paper is said to be underpowered, not just "unexplained".
TEST(ExplainedDifferences, AnUnderpoweredCandidateIsSaidToBeUnderpowered) {
  const auto b = build_synthetic_report("explain-wide", synth_study_toml(), [](SyntheticStore& st) {
    fill_table(st);
    add_explain(st, "explain-w", "welford_first_sample_quirk", "candidate W",
                {2400, 3000, 3800, 4400});
  });
  const ExplainedDifference* d = difference(b->report, kTableCell);
  ASSERT_NE(d, nullptr);
  const ExplainCell& variant = d->studies.at(0).cells.at(1);
  EXPECT_FALSE(variant.moved);
  // s^2 = 2.32e6 / 3 over 4 agents beside the table's 8: se 441.6, df about 3.05, so
  // (t_{0.975} + t_{0.8}) se is above 1500, far beyond the +600 to the paper.
  EXPECT_GT(variant.min_detectable, 1500.0);
  const std::string line = outline(explained_conclusion(*d));
  EXPECT_TRUE(holds(line,
                    "unexplained by the tested candidates.\n"
                    "  Tested without effect (no Welch p < 0.05):\n"
                    "    candidate W\n"
                    "    With 80% power its comparisons detect differences of at least "))
      << line;
  // Pooled over the table's 8 final5 scores (3231..3351 and 3431..3551, ss 96000) and the
  // candidate's 4 (ss 2.32e6): sd sqrt(2.416e6 / 10) = 491.5. Against the table's arm (se2
  // 117.1^2 / 8), 8 agents detect 600 ((2.37 + 0.90) x 178.6 = 584), 7 do not (3.30 x 190.3 =
  // 628).
  EXPECT_TRUE(
      holds(line,
            ". None is powered for an effect the size of the difference to the paper "
            "(+600). At the pooled sd 492 of the table's and the candidates' agents, a "
            "candidate arm would need about 8 agents against the table cell's 8 to be powered "
            "for it.\n"))
      << line;
}

TEST(ExplainedDifferences, ATableCellTooSpreadForAnyCandidateSaysBothArmsMustGrow) {
  // The table's cell: 3331, 3371, 3411, 3451 and 3391 -+ 1100, -+ 550 (mean 3391, +600 to the
  // paper; ss 3.033e6, sd 658.2, se 232.7). Even an exact candidate detects only (t_{0.975,7} +
  // t_{0.8,7}) se = (2.365 + 0.896) x 232.7 = 759 > 600. The candidate: 3091, 3291, 3491, 3691
  // (ss 2e5, p = 1). Pooled sd sqrt(3.233e6 / 10) = 568.6.
  const auto b =
      build_synthetic_report("explain-spread", synth_study_toml(), [](SyntheticStore& st) {
        fill_synth(st, [](const std::string& algo, const std::string& env) {
          return algo == "trpo" && env == "Walker2d-v2" ? 3391.0 : paper_mean(algo, env);
        });
        const double spread[4] = {-1100, -550, 550, 1100};
        for (int r = 0; r < 4; ++r) {
          add_agent(st, "trpo", "Walker2d-v2", 4 + r, std::vector<double>(5, 3391.0 + spread[r]));
        }
        add_explain(st, "explain-s", "welford_first_sample_quirk", "candidate S",
                    {3091, 3291, 3491, 3691});
      });
  const ExplainedDifference* d = difference(b->report, kTableCell);
  ASSERT_NE(d, nullptr);
  const std::string line = outline(explained_conclusion(*d));
  const int each = stats::equal_arms_to_detect(600.0, std::sqrt(3.233e6 / 10.0), 0.05, 0.8);
  EXPECT_GT(each, 8);
  EXPECT_TRUE(holds(line,
                    "(+600). At the pooled sd 569 of the table's and the candidates' agents, no "
                    "candidate arm would be powered for it against the table cell's 8 agents alone "
                    "(their standard error is too large). The table's cell and a candidate would "
                    "need about " +
                        std::to_string(each) + " agents each.\n"))
      << line;
}

TEST(ExplainedDifferences, ADeclaredCellStaysListedOnceItsCiOverlapsThePaper) {
  // Every cell at the paper's mean (trpo/Walker2d-v2: 2731, 2771, 2811, 2851, mean 2791); the
  // candidate's 2691, 2791, 2891, 2991 (mean 2841) does not move it (p far above 0.05).
  const auto b = build_synthetic_report("explain-now", synth_study_toml(), [](SyntheticStore& st) {
    fill_synth(st);
    add_explain(st, "explain-n", "welford_first_sample_quirk", "candidate N",
                {2691, 2791, 2891, 2991});
  });
  ASSERT_EQ(b->report.explained.cells.size(), 1u);
  const ExplainedDifference& d = b->report.explained.cells[0];
  EXPECT_EQ(d.vs_paper.verdict, Verdict::overlap);
  EXPECT_FALSE(d.studies.at(0).cells.at(1).moved);
  EXPECT_EQ(outline(explained_conclusion(d)),
            "trpo/Walker2d-v2: CIs overlap now (+0), so no difference is left to explain.\n"
            "  Tested without moving the score toward it (no Welch p < 0.05):\n"
            "    candidate N\n");
  EXPECT_TRUE(holds(section(b->report), "- trpo/Walker2d-v2: ours 2791")) << section(b->report);

  // With the regression check's Welch test against the paper's mean and CI: overlapping CIs
  // whose means the test does not separate leave nothing to explain; a separating test keeps the
  // difference open, and the line goes on as for a differing cell.
  ExplainedDifference e = d;
  stats::WelchPower w;
  w.diff = 272.0;
  w.ci_lo = 30.0;
  w.ci_hi = 514.0;
  w.p_value = 0.3;
  e.vs_paper_test = w;
  EXPECT_TRUE(holds(outline(explained_conclusion(e)),
                    "trpo/Walker2d-v2: CIs overlap now (+0), so no difference is left to explain.\n"
                    "  A Welch test against the paper's mean and CI does not separate them (p = "
                    "0.3).\n"
                    "  Tested without moving"));
  e.vs_paper_test->p_value = 0.029;
  EXPECT_TRUE(holds(outline(explained_conclusion(e)),
                    "trpo/Walker2d-v2: unexplained by the tested candidates.\n"
                    "  CIs overlap now, but a Welch test against the paper's mean and CI still "
                    "separates them (+272 [+30, +514], p = 0.029).\n"
                    "  Tested without effect (no Welch p < 0.05):\n"
                    "    candidate N\n"
                    "    With 80% power"));
  // Under the check's Holm correction over 12 cells the adjusted p decides: 0.29 leaves nothing
  // to explain and says the raw test separated them only before the correction; 0.012 keeps it
  // open.
  e.vs_paper_family = 12;
  e.vs_paper_adjusted_p = 0.29;
  EXPECT_TRUE(holds(outline(explained_conclusion(e)),
                    "trpo/Walker2d-v2: CIs overlap now (+0), so no difference is left to explain.\n"
                    "  A Welch test against the paper's mean and CI separates them only before the "
                    "correction for the 12 cells checked (p = 0.029, Holm-adjusted over the 12 "
                    "cells checked p = 0.29).\n"
                    "  Tested without moving"));
  e.vs_paper_test->p_value = 0.001;
  e.vs_paper_adjusted_p = 0.012;
  EXPECT_TRUE(holds(outline(explained_conclusion(e)),
                    "trpo/Walker2d-v2: unexplained by the tested candidates.\n"
                    "  CIs overlap now, but a Welch test against the paper's mean and CI still "
                    "separates them (+272 [+30, +514], p = 0.001, Holm-adjusted over the 12 cells "
                    "checked p = 0.012).\n"));
}

TEST(ExplainedDifferences, MovingTheScoreAwayFromThePaperDoesNotExplainIt) {
  // 3481, 3521, 3561, 3601 (mean 3541) vs the 8: +150, t = +3.074, p = 0.0118, away from 2791.
  const auto b = build_synthetic_report("explain-away", synth_study_toml(), [](SyntheticStore& st) {
    fill_table(st);
    add_explain(st, "explain-f", "reward_scaling", "candidate F", {3481, 3521, 3561, 3601});
  });
  const ExplainedDifference* d = difference(b->report, kTableCell);
  ASSERT_NE(d, nullptr);
  const ExplainCell& variant = d->studies.at(0).cells.at(1);
  EXPECT_NEAR(variant.diff, 150.0, 1e-9);
  EXPECT_NEAR(variant.welch->p_value, 0.0117838, 1e-6);
  EXPECT_TRUE(variant.moved);
  EXPECT_EQ(outline(explained_conclusion(*d)),
            "trpo/Walker2d-v2: unexplained by the tested candidates.\n"
            "  Moved away from the paper's value (Welch p < 0.05) by changing:\n"
            "    candidate F\n");
}

TEST(ExplainedDifferences, ADeclarationNamingACellTheTableLacksIsANote) {
  const auto b =
      build_synthetic_report("explain-nocell", synth_study_toml(), [](SyntheticStore& st) {
        fill_table(st);
        std::string toml = explain_toml("explain-d", "reward_scaling", "candidate D");
        toml.replace(toml.find("cell = \"trpo/Walker2d-v2\""), 25, "cell = \"trpo/Walker2d-v3\"");
        st.add_study("explain-d", toml);
      });
  std::vector<std::string> notes;
  for (const Note& n : b->report.notes) {
    if (const auto* m = std::get_if<ExplainsMissingCellNote>(&n)) {
      EXPECT_EQ(m->study, "explain-d");
      EXPECT_EQ(m->cell, "trpo/Walker2d-v3");
    }
    notes.push_back(note_text(n));
  }
  EXPECT_NE(std::find(notes.begin(), notes.end(),
                      "Study explain-d declares that it explains cell trpo/Walker2d-v3 of this "
                      "study, which has no such cell."),
            notes.end());
  EXPECT_TRUE(difference(b->report, kTableCell)->studies.empty());
}

TEST(ExplainedDifferences, ABadDeclarationInTheStoreIsAOneLineError) {
  try {
    build_synthetic_report("explain-bad", synth_study_toml(), [](SyntheticStore& st) {
      fill_table(st);
      std::string toml = explain_toml("explain-e", "reward_scaling", "candidate E");
      toml.replace(toml.find("candidate = "), 9, "candidat");
      st.add_study("explain-e", toml);
    });
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(holds(what, "studies[explain-e]"));
    EXPECT_TRUE(holds(what, "[report] explains: unknown key 'candidat'"));
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace codelevel::report
