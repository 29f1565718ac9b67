// The attribution section of reports of design studies: effects of a synthetic store with known
// main effects and interactions, and missing design points (a tiny design study swept and reported
// end to end through the command: tests/apps/attribution_report_cli_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "design_study.h"
#include "fixtures.h"
#include "report/html_report.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::design_study_toml;
using testing::SyntheticStore;

// Two agents per point, final5 = 1000 + 200 A - 80 B + 50 AB +- 10: effects A = +400, B = -160,
// AB = CD = +100, the rest 0; the +-10 give a within-point variance of 200, so
// SE = (2/8) sqrt(200 * 8 / 2) = 7.07 on 8 df.
// `response` replaces that mean response where given: the levels (+-1) of every factor, in
// letter order.
using Response = std::function<double(const std::vector<int>& levels)>;
void fill_design(SyntheticStore& store, const std::string& toml, bool skip_last,
                 bool fail_last = false, const Response& response = nullptr) {
  store.add_study("dsn", toml);
  const results::Study s = results::parse_study(toml, "dsn.toml");
  const auto points = results::design_points(*s.design);
  for (std::size_t r = 0; r < points.size(); ++r) {
    if (skip_last && r + 1 == points.size()) continue;
    std::vector<int> levels;
    for (int f = 0; f < s.design->design.factors; ++f) {
      levels.push_back(s.design->design.level(static_cast<int>(r), f));
    }
    const int a = levels[0], b = levels[1];
    std::string cell = "ppo/Hopper-v2";
    for (const auto& [k, v] : points[r]) cell += "/" + k + "=" + v;
    for (int rep = 0; rep < 2; ++rep) {
      testing::SyntheticRun run;
      run.study = "dsn";
      run.cell = cell;
      run.algo = "ppo";
      run.env = "Hopper-v2";
      run.replicate = rep;
      const double mean =
          response ? response(levels) : 1000.0 + 200.0 * a - 80.0 * b + 50.0 * a * b;
      const double y = mean + (rep == 0 ? -10.0 : 10.0);
      run.mean_returns.assign(6, y);
      if (fail_last && r + 1 == points.size()) {
        run.status = "failed";
        run.failure_reason = "non-finite policy loss at iteration 3";
      }
      store.add_run(run);
    }
  }
}

// The results of a synthetic store of the design study (filled by fill_design) and their report.
struct DesignReport {
  StudyResults results;
  StudyReport report;
};

// Writes the study and its store into a new temp dir `name` and builds the report.
DesignReport design_report(const std::string& name, bool skip_last, bool fail_last,
                           const Response& response = nullptr, const std::string& study_toml = "") {
  const std::string dir = testing::temp_dir(name);
  const std::string toml = study_toml.empty() ? design_study_toml(2, 12288, "") : study_toml;
  testing::write_text(dir + "/dsn.toml", toml);
  {
    SyntheticStore store(dir + "/r.db");
    fill_design(store, toml, skip_last, fail_last, response);
  }
  DesignReport d{load_study_results(dir + "/r.db", dir + "/dsn.toml"), {}};
  d.report = build_report(d.results, ReportOptions{});
  return d;
}

TEST(AttributionReport, EffectsOfASyntheticDesignStudy) {
  const DesignReport d = design_report("attr", false, false);
  const StudyReport& rep = d.report;
  ASSERT_TRUE(rep.attribution);
  ASSERT_EQ(rep.attribution->tasks.size(), 1u);
  const AttributionTask& t = rep.attribution->tasks[0];
  ASSERT_TRUE(t.effects);
  const stats::FactorialEffects& fx = *t.effects;
  EXPECT_EQ(fx.method, stats::EffectErrorMethod::replicates);
  EXPECT_DOUBLE_EQ(fx.df, 8.0);
  EXPECT_NEAR(fx.standard_error, 0.25 * std::sqrt(800.0), 1e-9);
  ASSERT_EQ(fx.effects.size(), 7u);
  EXPECT_NEAR(fx.effects[0].estimate, 400.0, 1e-9);
  EXPECT_EQ(fx.effects[0].alias.effects[0], 1u);  // A
  EXPECT_NEAR(fx.effects[1].estimate, -160.0, 1e-9);
  EXPECT_NEAR(fx.effects[2].estimate, 100.0, 1e-9);
  EXPECT_EQ(stats::alias_text(fx.effects[2].alias), "AB = CD");
  EXPECT_TRUE(fx.effects[2].distinguishable);
  EXPECT_FALSE(fx.effects[3].distinguishable);
  EXPECT_NEAR(fx.effects[3].estimate, 0.0, 1e-9);

  const std::string md = render_markdown(rep);
  EXPECT_NE(md.find("## Attribution: fractional-factorial effects"), std::string::npos);
  EXPECT_NE(md.find("resolution IV; generators D = ABC"), std::string::npos) << md;
  EXPECT_NE(md.find("PPO's ratio clip (clip_eps 1e+32 -> 0.2) has main effect +400.0 "
                    "[+383.7, +416.3] (distinguishable from zero); it ranks 1 of 4"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 3 | clip_eps × value_clipping | AB | +100.0 [+83.7, +116.3] | yes (also "
                    "simultaneously) | CD (reward_scaling × activation) |"),
            std::string::npos)
      << md;
  // AB as mean scores: (A-, B-) 1000 - 200 + 80 + 50 = 930, (A-, B+) 670, (A+, B-) 1230,
  // (A+, B+) 1170; 8 points, 2 per combination; no second row, since the pair holds the clip.
  EXPECT_NE(md.find("| AB clip_eps × value_clipping (= CD (reward_scaling × activation)) | +100.0 "
                    "[+83.7, +116.3] | 8 (2 per cell) | 930.0 | 670.0 | 1230.0 | 1170.0 |\n\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find(", clip_eps = 0.2 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("Interactions with clip_eps"), std::string::npos) << md;
  EXPECT_NE(md.find("the agents' variance within each design point (2 to 2 agents per point"),
            std::string::npos);
  EXPECT_NE(md.find("Aliases up to two-factor interactions (each chain is one estimate; longer "
                    "interactions omitted):\n\n- AB = CD\n- AC = BD\n- AD = BC\n"),
            std::string::npos)
      << md;
  // The distinguishable effects as a list, split by the simultaneous margin.
  EXPECT_NE(
      md.find("Distinguishable from zero (CI excludes 0):\n\n- Beyond the simultaneous margin "
              "(all 7 CIs together at 95%):\n  - A clip_eps +400.0\n  - B value_clipping "
              "-160.0\n  - AB clip_eps × value_clipping +100.0\n\nAt 95% per CI, about 0.4 "
              "of 7 null effects would be distinguishable by chance.\n"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| PPO run 2 (+--+) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Cell | Hopper-v2 |"), std::string::npos);
  // Within each level of the clip (A): value_clipping's effect is 2 (-80 + 50) = -60 with the
  // clip and 2 (-80 - 50) = -260 without; each half is a 2^(3-1) design (D = BC) of 4 points with
  // 2 agents, SE = (2/4) sqrt(200 * 4 / 2) = 10 on 4 df, margin t(0.975, 4) * 10 = 27.8.
  ASSERT_EQ(t.given_clip.size(), 2u);
  EXPECT_EQ(t.given_clip[0].half.level, 1);
  EXPECT_NEAR(t.given_clip[0].effects.standard_error, 10.0, 1e-9);
  EXPECT_NEAR(t.given_clip[0].main[0].estimate, -60.0, 1e-9);
  EXPECT_NEAR(t.given_clip[1].main[0].estimate, -260.0, 1e-9);
  EXPECT_NEAR(t.given_clip[1].main[0].lo, -260.0 - 27.764, 1e-3);
  EXPECT_NE(md.find("Within each level of PPO's ratio clip, the 4 design points form a 2^(3-1) "
                    "fractional factorial of resolution III over the other 3 factors "
                    "(clip_eps = 0.2; clip_eps = 1e+32). Their defining relation, in the letters "
                    "above, is I = BCD."),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find(
          "| 1 | B value_clipping | -60 [-88, -32] | yes (also simultaneously) | -260 [-288, -232] "
          "| yes (also simultaneously) | "
          "+100.0 [+83.7, +116.3] |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("With clip_eps = 1e+32, the factors whose main effect is distinguishable from "
                    "zero, by |effect|:\n\n- value_clipping -260 [-288, -232]\n\nIn the "
                    "clip_eps = 1e+32 half, 95% CIs from the agents' variance within each design "
                    "point (2 to 2 agents per point; pooled, 4 df).\n\n- Standard error per "
                    "effect: 10; CI half-width (margin): 28.\n"),
            std::string::npos)
      << md;
  const std::string csv = render_attribution_csv(*rep.attribution);
  EXPECT_NE(csv.find("ppo,Hopper-v2,final5,AB,clip_eps × value_clipping,CD,100,"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\nppo,Hopper-v2,final5,B,value_clipping,CD,-260,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",replicates,0.95,clip_eps=1e+32\n"), std::string::npos) << csv;
  EXPECT_EQ(csv.find(",-0,"), std::string::npos) << csv;
}

TEST(AttributionReport, EffectCisFollowTheReportsConfidence) {
  const std::string dir = testing::temp_dir("attr-confidence");
  const std::string toml = design_study_toml(2, 12288, "");
  testing::write_text(dir + "/dsn.toml", toml);
  {
    SyntheticStore store(dir + "/r.db");
    fill_design(store, toml, false, false, nullptr);
  }
  const StudyResults results = load_study_results(dir + "/r.db", dir + "/dsn.toml");
  ReportOptions options;
  options.bootstrap.confidence = 0.90;
  const StudyReport rep = build_report(results, options);
  ASSERT_TRUE(rep.attribution && rep.attribution->tasks[0].effects);
  const stats::FactorialEffects& fx = *rep.attribution->tasks[0].effects;
  EXPECT_DOUBLE_EQ(fx.confidence, 0.90);
  // SE 0.25 x sqrt(800) = 7.0711 on 8 df; t(0.95, 8) = 1.8595: margin 13.149 around 400
  // (at 95%, t(0.975, 8) = 2.3060 gives the 16.3 of the test above).
  EXPECT_NEAR(fx.effects[0].lo, 400.0 - 13.149, 0.01);
  EXPECT_NEAR(fx.effects[0].hi, 400.0 + 13.149, 0.01);
}

TEST(AttributionReport, AnInteractionWithoutTheClipIsAlsoReadWithTheClipOn) {
  // The full 2^4 factorial of the same factors, 1000 + 200 A + 100 BC: BC = +200, unaliased;
  // SE = (2/16) sqrt(200 * 16 / 2) = 5 on 16 df, margin t(0.975, 16) * 5 = 10.6. Over all points
  // (B, C) = (-, -) 1100, (-, +) 900, (+, -) 900, (+, +) 1100; with the clip on (A+) 200 more
  // each, 8 points, 2 per combination.
  std::string toml = design_study_toml(2, 12288, "");
  const std::string generators = "generators = [\"D = ABC\"]";
  toml.replace(toml.find(generators), generators.size(), "runs = 16");
  const DesignReport d = design_report(
      "attr-ix", false, false,
      [](const std::vector<int>& l) { return 1000.0 + 200.0 * l[0] + 100.0 * l[1] * l[2]; }, toml);
  const std::string md = render_markdown(d.report);
  EXPECT_NE(md.find("| BC value_clipping × reward_scaling | +200.0 [+189.4, +210.6] | 16 (4 per "
                    "cell) | 1100.0 | 900.0 | 900.0 | 1100.0 |\n|  |  | 8 (2 per cell), clip_eps = "
                    "0.2 | 1300.0 | 1100.0 | 1100.0 | 1300.0 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Interactions with clip_eps = 0.2:\n\n- value_clipping × reward_scaling "
                    "(+200.0 [+189.4, +210.6] in the full design): mean score 1300.0 with both "
                    "off, 1100.0 with reward_scaling only, 1100.0 with value_clipping only, 1300.0 "
                    "with both.\n\n"),
            std::string::npos)
      << md;
  const std::string html = render_html(d.report, nullptr);
  EXPECT_NE(html.find("<table id=\"interaction-means-ppo-Hopper-v2\">"), std::string::npos);
  EXPECT_NE(html.find("<tr><td></td><td></td><td>8 (2 per cell), clip_eps = 0.2</td><td>1300.0</td>"
                      "<td>1100.0</td><td>1100.0</td><td>1300.0</td></tr>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<p class=\"clip-interactions\">Interactions with clip_eps = 0.2:</p>\n"
                      "<ul class=\"clip-interactions\">\n<li>value_clipping × reward_scaling"),
            std::string::npos)
      << html;
}

// A pair whose second factor cannot act at the first's low level (report/inert_switches.h): the
// observation clipping without observation normalization. The same scores as above with B =
// observation_normalization and C = observation_clipping: with the clip on, "observation_clipping
// only" (B-, C+) averages 1100 and "both off" 1300, though the two run one configuration.
TEST(AttributionReport, APairWithAnInertLevelSaysItsTwoCellsRunOneConfiguration) {
  std::string toml = design_study_toml(2, 12288, "");
  const auto swap = [&](const std::string& from, const std::string& to) {
    toml.replace(toml.find(from), from.size(), to);
  };
  swap("generators = [\"D = ABC\"]", "runs = 16");
  swap("key = \"value_clipping\"", "key = \"observation_normalization\"");
  swap("key = \"reward_scaling\"\nlevels = [\"none\", \"returns\"]",
       "key = \"observation_clipping\"\nlevels = [-1.0, 10.0]");
  const DesignReport d = design_report(
      "attr-inert", false, false,
      [](const std::vector<int>& l) { return 1000.0 + 200.0 * l[0] + 100.0 * l[1] * l[2]; }, toml);
  const std::string md = render_markdown(d.report);
  EXPECT_NE(md.find("Interactions with clip_eps = 0.2:\n\n- observation_normalization × "
                    "observation_clipping (+200.0 [+189.4, +210.6] in the full design): mean score "
                    "1300.0 with both off, 1100.0 with observation_clipping only, 1100.0 with "
                    "observation_normalization only, 1300.0 with both.\n  - With "
                    "observation_normalization = false, observation_clipping cannot act. So "
                    "\"observation_clipping only\" runs the configuration of \"both off\" (at "
                    "other design points). Their difference, -200.0, is the noise and imbalance "
                    "of these means.\n"),
            std::string::npos)
      << md;
  // In a full factorial no other effect shares the interaction's column, so an interaction
  // beyond observation_clipping's main effect (0 here) contradicts the rule.
  EXPECT_NE(md.find("Interactions an inert switch fixes:\n\n- observation_normalization × "
                    "observation_clipping (BC +200.0 [+189.4, +210.6]) and observation_clipping's "
                    "main effect (C "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("The difference of their estimates, +200.0 [+185.0, +215.0], is shared with "
                    "no other effect in this design, so these scores contradict that "
                    "observation_clipping cannot act there.\n"),
            std::string::npos)
      << md;
}

// The Hopper-v2 case of the attribution study in small: a 2^(5-1) design E = ABCD with B =
// observation_normalization, C = observation_clipping, D = value_clipping, E = reward_scaling,
// and scores 1000 + 200 A + 100 (1 + A) D E (value_clipping x reward_scaling acts only with the
// clip on: DE and ADE are +200 each). In the full design BC's column also holds ADE, so BC reads
// +200 although observation_clipping never acts; with the clip on BC = DE, whose effect there is
// +400, and "observation_clipping only" (B-, C+: DE = -1) averages 400 below "both off" (DE = +1).
TEST(AttributionReport, AnInertPairNamesTheInteractionItsColumnHolds) {
  std::string toml = design_study_toml(2, 12288, "");
  const auto swap = [&](const std::string& from, const std::string& to) {
    toml.replace(toml.find(from), from.size(), to);
  };
  swap("generators = [\"D = ABC\"]", "generators = [\"E = ABCD\"]");
  swap("key = \"value_clipping\"", "key = \"observation_normalization\"");
  swap("key = \"reward_scaling\"\nlevels = [\"none\", \"returns\"]",
       "key = \"observation_clipping\"\nlevels = [-1.0, 10.0]");
  swap("key = \"activation\"\nlevels = [\"relu\", \"tanh\"]",
       "key = \"value_clipping\"\nlevels = [false, true]\n[[design.factor]]\n"
       "key = \"reward_scaling\"\nlevels = [\"none\", \"returns\"]");
  const DesignReport d = design_report(
      "attr-alias", false, false,
      [](const std::vector<int>& l) {
        return 1000.0 + 200.0 * l[0] + 100.0 * (1 + l[0]) * l[3] * l[4];
      },
      toml);
  const std::string md = render_markdown(d.report);
  EXPECT_NE(md.find("mean score 1400.0 with both off, 1000.0 with observation_clipping only, "
                    "1000.0 with observation_normalization only, 1400.0 with both.\n  - With "
                    "observation_normalization = false, observation_clipping cannot act. So "
                    "\"observation_clipping only\" runs the configuration of \"both off\" (at "
                    "other design points). With clip_eps = 0.2 this pair's interaction shares its "
                    "column with value_clipping × reward_scaling (its effect over these points "
                    "+400.0). So the two groups hold different combinations of those factors' "
                    "levels. Their difference, -400.0, is that interaction's and the noise of "
                    "these means, not observation_clipping's.\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Interactions an inert switch fixes:\n\n- observation_normalization × "
                    "observation_clipping (BC +200.0 [+189.4, +210.6])"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("With observation_normalization = false, observation_clipping cannot act, "
                    "which makes both half its effect with observation_normalization = true. The "
                    "difference of their estimates, +200.0 [+185.0, +215.0]"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("], belongs to the interactions of three or more factors that their columns "
                    "hold (the interaction's: ADE clip_eps × value_clipping × reward_scaling).\n"),
            std::string::npos)
      << md;
}

TEST(AttributionReport, MissingDesignPointsAreNamedAndNoEffectsComputed) {
  const DesignReport d = design_report("attr-missing", true, false);
  const StudyReport& rep = d.report;
  ASSERT_TRUE(rep.attribution);
  EXPECT_FALSE(rep.attribution->tasks[0].effects);
  EXPECT_EQ(rep.attribution->tasks[0].points_scored, 7);
  const std::string md = render_markdown(rep);
  EXPECT_NE(md.find("Effects not computed: 1 of 8 design points have no score yet (the design "
                    "needs all of them):\n\n- ppo/Hopper-v2/clip_eps=0.2/value_clipping=true/"
                    "reward_scaling=returns/activation=tanh\n"),
            std::string::npos)
      << md;
}

TEST(AttributionReport, FailedDesignPointsAreNamedAsNotScoringOnResume) {
  const DesignReport d = design_report("attr-failed", false, true);
  const StudyReport& rep = d.report;
  ASSERT_TRUE(rep.attribution);
  const AttributionTask& t = rep.attribution->tasks[0];
  EXPECT_FALSE(t.effects);
  EXPECT_EQ(t.points_scored, 7);
  ASSERT_EQ(t.failed.size(), 1u);
  const std::string md = render_markdown(rep);
  EXPECT_NE(md.find("Effects not computed: 1 of 8 design points have no score yet"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("1 of them will not score by resuming the sweep, since no agent of theirs is "
                    "left to train (a rerun with the same seeds fails the same way):\n\n"
                    "- ppo/Hopper-v2/clip_eps=0.2/value_clipping=true/reward_scaling=returns/"
                    "activation=tanh (non-finite policy loss at iteration 3)\n\nA second agent "
                    "per point (--agents 2) lets such a point score from its other agent, or the "
                    "design must be read without it.\n"),
            std::string::npos)
      << md;
}

TEST(AttributionReport, PendingDesignPointsAreNotCalledFailed) {
  const DesignReport d = design_report("attr-pending", true, false);
  const StudyReport& rep = d.report;
  ASSERT_TRUE(rep.attribution);
  EXPECT_TRUE(rep.attribution->tasks[0].failed.empty());
  EXPECT_EQ(render_markdown(rep).find("will not score"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
