// Oracle checks of the section vocabulary (report/section_vocabulary.h): the words for typed
// inputs, written out by hand.
#include "report/section_vocabulary.h"

#include <gtest/gtest.h>

namespace codelevel::report {
namespace {

TEST(SectionVocabulary, HeadingsAreFixedTexts) {
  EXPECT_EQ(section_heading_text(SectionHeading::results), "Results");
  EXPECT_EQ(section_heading_text(SectionHeading::check_reference),
            "Regression check against the reference store");
  EXPECT_EQ(section_heading_text(SectionHeading::excluded),
            "Excluded cells (a run with a non-finite metric)");
}

TEST(SectionVocabulary, ForeignRankCountsNameTheReferenceAgents) {
  EXPECT_EQ(foreign_rank_counts_text(3, 1, 4, 8), "3 / 1 / 4 of 8");
  EXPECT_EQ(foreign_standing_columns(stats::Score::max)[2], "max");
}

TEST(SectionVocabulary, ProvenanceSeedsAndConfigurations) {
  EXPECT_EQ(seeds_summary_text(12, 0, 11), "12 seeds: 0 ... 11 (all in the store's runs)");
  EXPECT_EQ(configuration_summary_text("ppo/Hopper-v2", "ab12", "7"),
            "ppo/Hopper-v2: configuration ab12 (numerics version 7)");
}

TEST(SectionVocabulary, MissingReasonCountsFailedAndPendingRuns) {
  EXPECT_EQ(missing_reason_text(false, 0, 0), "no runs in the store");
  EXPECT_EQ(missing_reason_text(true, 0, 0), "no finished agent");
  EXPECT_EQ(missing_reason_text(true, 2, 1), "no finished agent, 2 failed, 1 pending or running");
  EXPECT_EQ(failure_reason_text(""), "no reason recorded");
  EXPECT_EQ(failed_runs_text("ppo/Hopper-v2", 2, "oom; nan"), "ppo/Hopper-v2: 2 failed (oom; nan)");
}

TEST(SectionVocabulary, AggregateAnchorsRoundToIntegers) {
  EXPECT_EQ(aggregate_anchor_text("Hopper-v2", 18.4, "random.toml", 2999.6, "paper"),
            "Hopper-v2: random 18, random.toml; reference 3000, paper.");
  EXPECT_EQ(aggregate_not_computed_text("one task"), "not computed: one task");
}

TEST(SectionVocabulary, ImprovementNamesBothAlgorithms) {
  ImprovementPair p{.x = "ppo", .y = "trpo", .poi = stats::StatCi{0.6, 0.5, 0.75}};
  EXPECT_EQ(improvement_text(p), "P(PPO > TRPO), averaged over tasks: 0.60 [0.50, 0.75]");
  p.poi.reset();
  p.reason = {AggregateReason::no_cell, "trpo", "Ant-v2", 0, ""};
  EXPECT_EQ(improvement_text(p),
            "P(PPO > TRPO), averaged over tasks: not computed (no trpo/Ant-v2 cell)");
}

TEST(SectionVocabulary, GridContrastHeadingFallsBackToTheOtherLevel) {
  EXPECT_EQ(grid_contrast_heading_text("lr", std::string("0.001"), "lr=0.0003"),
            "lr = 0.001 against lr=0.0003");
  EXPECT_EQ(grid_contrast_heading_text("lr", std::nullopt, "lr=0.0003"),
            "lr = the other level against lr=0.0003");
}

TEST(SectionVocabulary, HypothesisWordsForTypedInputs) {
  EXPECT_EQ(replicates_text(4, 5), "agent 4");
  EXPECT_EQ(replicates_text(4, 8), "agents 4-7");
  EXPECT_EQ(hypothesis_tested_text("", true, stats::Score::final5, 4, 4),
            "Tested: ours above the paper's mean, score final5, on the held-out agents 4-7 of each "
            "cell.");
  EXPECT_EQ(hypothesis_holm_text(0.5612, 4, false, 0.05),
            ": Holm-adjusted p = 0.56 (family of 4, >= 0.05).");
  EXPECT_EQ(hypothesis_holm_text(0.01, 1, true, 0.05), ": Holm-adjusted p = 0.01 (< 0.05).");
  const HypothesisEvidence stouffer{
      .p = 0.012, .k = 3, .combine = CellCombination::stouffer, .stouffer_z = 2.2577};
  EXPECT_EQ(hypothesis_evidence_text(std::nullopt, stouffer),
            "Stouffer Z = 2.26 over 3 cells, combined one-sided p = 0.012 (as registered: the "
            "cells together, not each).");
  EXPECT_EQ(hypothesis_pattern_text(false, 0.05, std::nullopt),
            "Mean relative difference to the paper: +5.0% among the agents that suggested it.");
  EXPECT_EQ(hypothesis_pattern_text(true, std::nullopt, std::nullopt), "");
  EXPECT_EQ(hypotheses_families_text(4, 2, hypotheses_level_text(std::nullopt)),
            "Here the 4 registered hypotheses form 2 families, each Holm-adjusted on its own (each "
            "at its registered level).");
}

TEST(SectionVocabulary, ScoreDefinitionsCountEachDefinition) {
  EXPECT_EQ(score_definition_line(stats::Score::max),
            "max: the best iteration's mean episode return");
  std::vector<ScoreDefinition> defs(2);
  defs[0].score = stats::Score::final5;
  defs[0].consistent = 11;
  defs[0].compared = 12;
  defs[1].score = stats::Score::last100;
  defs[1].consistent = 9;
  defs[1].compared = 12;
  EXPECT_EQ(score_definitions_counts_text(defs),
            "CIs overlapping the paper's: final5 11/12; last100 9/12.");
  EXPECT_EQ(
      score_definitions_intro_text(0.9, false),
      "The paper does not state its per-agent score. The table has the same agents under each "
      "definition, as mean [90% CI] (n):");
}

TEST(SectionVocabulary, AttributionWordsForTypedInputs) {
  EXPECT_EQ(effect_verdict_text(true, true), "yes (also simultaneously)");
  EXPECT_EQ(effect_verdict_text(true, false), "yes");
  EXPECT_EQ(effect_verdict_text(false, false), "no");
  EXPECT_EQ(factor_levels_text("lr_annealing", 4, "learning-rate annealing"),
            "4. learning-rate annealing: off (PPO-M), on (PPO)");
  EXPECT_EQ(factor_levels_text("policy_lr", 0, "x"), "");
  EXPECT_EQ(more_items_text(3), "and 3 more");
  EXPECT_EQ(chance_distinguishable_text(0.95, 15),
            "At 95% per CI, about 0.8 of 15 null effects would be distinguishable by chance.");
  EXPECT_EQ(interaction_points_text(16, 4, ", clip_eps = 0.2"), "16 (4 per cell), clip_eps = 0.2");
  EXPECT_EQ(clip_effect_text("1e32", "0.2", "+12", "-3", "+27", false, 2, 9, "reward_scaling +40"),
            "PPO's ratio clip (clip_eps 1e32 -> 0.2) has main effect +12 [-3, +27] (not "
            "distinguishable from zero); it ranks 2 of 9 main effects by magnitude. Optimizations "
            "with a larger one: reward_scaling +40.");
}

}  // namespace
}  // namespace codelevel::report
