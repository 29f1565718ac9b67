// The names the attribution figures give effects (report/attribution_figures.h): switch names
// from the catalog joined by " × ", aliases counted, higher-order columns by their letters.
#include <gtest/gtest.h>

#include "report/attribution_figures.h"

namespace codelevel::report {
namespace {

StudyDesign three_factors() {
  StudyDesign d;
  d.factors = {{"clip_eps", "1e+32", "0.2"},
               {"value_clipping", "false", "true"},
               {"not_a_switch", "a", "b"}};
  return d;
}

TEST(AttributionFigures, EffectsAreNamedBySwitchNames) {
  const StudyDesign d = three_factors();
  stats::EffectEstimate main;
  main.alias.effects = {0b001};
  EXPECT_EQ(effect_label(d, main), "ratio clipping");
  stats::EffectEstimate two;
  two.alias.effects = {0b011};
  EXPECT_EQ(effect_label(d, two), "ratio clipping × value clipping");
  stats::EffectEstimate other;
  other.alias.effects = {0b100};
  EXPECT_EQ(effect_label(d, other), "not_a_switch");  // no catalog entry: its key
  stats::EffectEstimate aliased;
  aliased.alias.effects = {0b110, 0b101};
  EXPECT_EQ(effect_label(d, aliased), "value clipping × not_a_switch (+1 aliased)");
  stats::EffectEstimate higher;
  higher.alias.contrast = 0b111;
  EXPECT_EQ(effect_label(d, higher), "3FI+ column ABC");
}

}  // namespace
}  // namespace codelevel::report
