// The trust-region statistics of one agent against hand-computed shares and thirds, and the
// paper's Figure 2 claims on the synthetic store, whose diagnostics (iterations 0, 2, 4, 6, 8 of
// 10) have mean KL 0.001 (i + 1) and max ratio 1.1 + 0.05 i in every agent.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "fixtures.h"
#include "report/markdown_renderer.h"
#include "report/trust_region_claims.h"
#include "report/trust_region_section.h"
#include "report/vocabulary.h"

namespace codelevel::report {
namespace {

using testing::SyntheticStore;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(TrustRegionClaims, OneAgentsSharesAndThirds) {
  // 60 iterations: iterations 0 and 10 fall in the first third (3 t / 60 < 1), 20 and 30 in the
  // middle, 40 and 50 in the last.
  const std::vector<DiagnosticPoint> pts = {{0, 0.01, 0.1, 1.1},   {10, 0.03, 0.1, 1.3},
                                            {20, 0.05, 0.1, 1.25}, {30, 0.07, 0.1, 1.2},
                                            {40, 0.02, 0.1, 1.5},  {50, 0.08, 0.1, 1.19}};
  const TrustRegionAgent a = trust_region_agent(pts, 60, 1.2, 0.05);
  EXPECT_EQ(a.points, 6);
  EXPECT_EQ(a.above_ratio, 3);  // 1.3, 1.25, 1.5; 1.2 itself is not above 1.2
  EXPECT_DOUBLE_EQ(a.ratio_share, 0.5);
  EXPECT_EQ(a.within_kl, 4);  // 0.01, 0.03, 0.05 (the bound itself), 0.02
  EXPECT_DOUBLE_EQ(a.kl_share, 4.0 / 6.0);
  EXPECT_NEAR(a.kl_thirds[0], 0.02, 1e-15);
  EXPECT_NEAR(a.kl_thirds[1], 0.06, 1e-15);
  EXPECT_NEAR(a.kl_thirds[2], 0.05, 1e-15);

  const TrustRegionAgent no_bound = trust_region_agent(pts, 60, 1.2, kNaN);
  EXPECT_TRUE(std::isnan(no_bound.kl_share));
  const TrustRegionAgent none = trust_region_agent({}, 60, 1.2, 0.05);
  EXPECT_TRUE(std::isnan(none.ratio_share));
  EXPECT_TRUE(std::isnan(none.kl_thirds[0]));
}

const TrustRegionClaim& claim(const TrustRegionSummary& s, const std::string& env,
                              const std::string& starts) {
  for (const TrustRegionClaim& c : s.claims) {
    if (c.env == env && trust_region_claim_text(c.id).rfind(starts, 0) == 0) return c;
  }
  throw std::runtime_error("no claim '" + starts + "' on " + env);
}

TEST(TrustRegionClaims, FigureTwoClaimsOnTheSyntheticStore) {
  const auto b =
      testing::build_synthetic_report("trust-claims", testing::synth_study_toml(),
                                      [](SyntheticStore& st) { testing::fill_synth(st); });
  const TrustRegionSummary& s = b->report.trust_region;
  // 4 cells x 2 tasks x 2 batches, every agent with 5 measurements.
  ASSERT_EQ(s.cells.size(), 16u);
  int above = 0;
  for (int i : {0, 2, 4, 6, 8}) above += 1.1 + 0.05 * i > 1.2 ? 1 : 0;
  for (const TrustRegionCell& c : s.cells) {
    EXPECT_EQ(c.agents, 4);
    EXPECT_EQ(c.points, 20);
    EXPECT_EQ(c.above_ratio, 4 * above);
    EXPECT_DOUBLE_EQ(c.ratio_bound, 1.2);  // clip_eps 0.2 of the PPO cells
    EXPECT_DOUBLE_EQ(c.kl_bound, 0.07);    // max_kl of the TRPO cells (own and the task's)
    EXPECT_EQ(c.within_kl, 20);
    // Every agent's KL share is 1: Wilson's interval with 4 agents as trials, [4 / (4 + z^2), 1]
    // = [0.510109, 1], not the bootstrap's [1, 1].
    ASSERT_TRUE(c.kl_share.ci);
    EXPECT_DOUBLE_EQ(c.kl_share.value, 1.0);
    EXPECT_NEAR(c.kl_share.ci->lo, 0.5101091635, 1e-9);
    EXPECT_DOUBLE_EQ(c.kl_share.ci->hi, 1.0);
    ASSERT_TRUE(c.ratio_share.ci);
    EXPECT_LT(c.ratio_share.ci->lo, c.ratio_share.ci->hi);
    // Thirds of 10 iterations: {0, 2}, {4, 6}, {8}.
    EXPECT_NEAR(c.kl_third[0].value, 0.002, 1e-15);
    EXPECT_NEAR(c.kl_third[1].value, 0.006, 1e-15);
    EXPECT_NEAR(c.kl_third[2].value, 0.009, 1e-15);
  }
  for (const char* env : {"Walker2d-v2", "Hopper-v2"}) {
    // Every agent's ratio share is above / 5 (0.6 here); Wilson's interval with 4 agents as
    // trials reaches below 1/2, so the claim is not resolved on 4 agents.
    EXPECT_EQ(claim(s, env, "PPO, PPO-M and TRPO keep no ratio trust region").status,
              Resolution::not_resolved);
    const TrustRegionClaim& trpo = claim(s, env, "TRPO keeps its mean-KL trust region");
    EXPECT_EQ(trpo.status, Resolution::holds);
    EXPECT_EQ(trpo.within, 20);
    EXPECT_EQ(trpo.points, 20);
    EXPECT_EQ(trpo.agents, 4);
    EXPECT_DOUBLE_EQ(trpo.id.bound, 0.07);
    EXPECT_NE(trust_region_detail_text(trpo).find("20 of 20 measurements of 4 agents within 0.07"),
              std::string::npos)
        << trust_region_detail_text(trpo);
    EXPECT_EQ(claim(s, env, "PPO and PPO-M keep the mean KL within").status, Resolution::holds);
    // Last minus first third +0.007 in every agent: the CI [0.007, 0.007] lies above 0.
    EXPECT_EQ(claim(s, env, "PPO-M's mean KL trends up").status, Resolution::holds);
    // Middle minus last -0.003: the KL does not fall after mid-training.
    EXPECT_EQ(claim(s, env, "PPO's mean KL peaks mid-training").status, Resolution::reversed);
  }
  // Both batches hold the same measurements here, so all 5 claims agree.
  const TrustRegionClaim& same = claim(s, "Walker2d-v2", "The heldout batch gives the same");
  EXPECT_EQ(same.status, Resolution::holds);
  EXPECT_EQ(same.compared, 5);
  EXPECT_TRUE(same.flips.empty());
  EXPECT_EQ(trust_region_detail_text(same), "5 of 5 claims have the same verdict on both batches");
  const std::string md = render_markdown(trust_region_section(b->report));
  EXPECT_NE(md.find("## Trust regions (paper Figure 2)"), std::string::npos);
  EXPECT_NE(md.find("| PPO-M | Walker2d-v2 | train | 4 | 20 |"), std::string::npos) << md;
  EXPECT_NE(md.find("on Hopper-v2: **reversed**"), std::string::npos) << md;
}

TEST(TrustRegionClaims, HeldoutAgreementFlipsOnlyOnOppositeVerdicts) {
  using R = Resolution;
  using K = TrustRegionClaimKind;
  // Two claims, "a" (PPO-M's trend) and "b" (PPO's peak), on task T.
  const auto make = [](K kind, const char* algo, R status) {
    return TrustRegionClaim{.env = "T", .id = {kind, {algo}, 0.0}, .status = status};
  };
  const std::vector<TrustRegionClaim> train = {make(K::ppo_m_kl_trend, "ppo-m", R::holds),
                                               make(K::ppo_kl_peak, "ppo", R::holds)};
  std::vector<TrustRegionClaim> heldout = {make(K::ppo_m_kl_trend, "ppo-m", R::holds),
                                           make(K::ppo_kl_peak, "ppo", R::not_resolved)};
  TrustRegionClaim c = heldout_agreement("T", train, heldout);
  EXPECT_EQ(c.status, R::not_resolved);
  EXPECT_EQ(c.compared, 2);
  ASSERT_EQ(c.flips.size(), 1u);
  EXPECT_EQ(c.flips[0].claim.kind, K::ppo_kl_peak);
  EXPECT_EQ(c.flips[0].train, R::holds);
  EXPECT_EQ(c.flips[0].heldout, R::not_resolved);
  EXPECT_EQ(trust_region_detail_text(c),
            "differs: PPO's mean KL peaks mid-training, then falls (middle third above the first "
            "and the last) (train holds, heldout not resolved)");
  heldout[1].status = R::reversed;
  EXPECT_EQ(heldout_agreement("T", train, heldout).status, R::reversed);
  heldout[1].status = R::holds;
  c = heldout_agreement("T", train, heldout);
  EXPECT_EQ(c.status, R::holds);
  EXPECT_EQ(trust_region_detail_text(c), "2 of 2 claims have the same verdict on both batches");
  // A claim naming other algorithms or another bound is another claim: not compared.
  heldout[1].id.algos = {"ppo-m"};
  EXPECT_EQ(heldout_agreement("T", train, heldout).compared, 1);
  EXPECT_EQ(heldout_agreement("T", train, {}).status, R::not_resolved);
}

TEST(TrustRegionClaims, WithoutATrpoCellOnlyTheKlBoundClaimsAreLeftOut) {
  const auto b = testing::build_synthetic_report(
      "trust-no-trpo", testing::synth_study_toml(), [](SyntheticStore& st) {
        testing::fill_synth(st, testing::paper_mean, [](const std::string& a, const std::string&) {
          return a.rfind("trpo", 0) == 0;
        });
      });
  const TrustRegionSummary& s = b->report.trust_region;
  EXPECT_TRUE(std::isnan(s.cells.at(0).kl_bound));
  std::vector<std::string> walker;
  for (const TrustRegionClaim& c : s.claims) {
    const std::string text = trust_region_claim_text(c.id);
    if (c.env == "Walker2d-v2") walker.push_back(text.substr(0, text.find(" (")));
  }
  const std::vector<std::string> expected = {
      "PPO and PPO-M keep no ratio trust region", "PPO-M's mean KL trends up over training",
      "PPO's mean KL peaks mid-training, then falls", "The heldout batch gives the same verdicts"};
  EXPECT_EQ(walker, expected);
}

TEST(TrustRegionClaims, NoSectionWithoutDiagnostics) {
  const auto b = testing::build_synthetic_report(
      "trust-none", testing::synth_study_toml(), [](SyntheticStore& st) {
        st.add_study("synth", testing::synth_study_toml());
        testing::add_agent(st, "ppo", "Walker2d-v2", 0, std::vector<double>(10, 3000.0));
      });
  EXPECT_TRUE(b->report.trust_region.cells.empty());
  EXPECT_TRUE(b->report.trust_region.claims.empty());
  EXPECT_EQ(render_markdown(trust_region_section(b->report)), "");
}

}  // namespace
}  // namespace codelevel::report
