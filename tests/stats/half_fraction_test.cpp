// Half fractions of a two-level design: the runs at one level of a base factor, their levels in
// the half design (sign-corrected), the half's generators and resolution for the attribution
// design, and conditional main effects recovered from a response with an interaction.
#include "stats/half_fraction.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"

namespace codelevel::stats {
namespace {

// Every half run's levels, as the half design gives them times `flipped`, equal the full
// design's levels in the full run it stands for, and the fixed factor is at the half's level.
void expect_levels_match(const FractionalFactorial& d, int given, int level) {
  const HalfFraction h = half_fraction(d, given, level);
  ASSERT_EQ(h.design.runs() * 2, d.runs());
  ASSERT_EQ(static_cast<int>(h.runs.size()), h.design.runs());
  std::vector<bool> seen(static_cast<std::size_t>(d.runs()), false);
  for (int r = 0; r < h.design.runs(); ++r) {
    const int full = h.runs[static_cast<std::size_t>(r)];
    EXPECT_FALSE(seen[static_cast<std::size_t>(full)]) << "run " << full << " twice";
    seen[static_cast<std::size_t>(full)] = true;
    EXPECT_EQ(d.level(full, given), level);
    for (int i = 0; i < h.design.factors; ++i) {
      EXPECT_EQ(h.design.level(r, i) * h.flipped[static_cast<std::size_t>(i)],
                d.level(full, full_factor_of(given, i)))
          << "half run " << r << ", half factor " << i;
    }
  }
}

TEST(HalfFraction, LevelsMatchTheFullDesignAtBothLevels) {
  const std::vector<std::string> gens{"H = ABCG", "J = BCDE", "K = ACDF"};
  const FractionalFactorial d = design_from_generators(10, gens);
  for (int given : {0, 2, 6}) {
    expect_levels_match(d, given, 1);
    expect_levels_match(d, given, -1);
  }
  const std::vector<std::string> small{"D = ABC"};
  expect_levels_match(design_from_generators(4, small), 1, -1);
}

// A high in H = ABCG, J = BCDE, K = ACDF: H = BCG, J = BCDE, K = CDF over B..K, resolution IV
// (words BCGH and CDFK); in the low half H and K, whose generators hold A, are flipped.
TEST(HalfFraction, AttributionDesignHalvesAtTheClip) {
  const std::vector<std::string> gens{"H = ABCG", "J = BCDE", "K = ACDF"};
  const FractionalFactorial d = design_from_generators(10, gens);
  const HalfFraction high = half_fraction(d, 0, 1);
  EXPECT_EQ(high.design.factors, 9);
  EXPECT_EQ(high.design.runs(), 64);
  EXPECT_EQ(high.design.resolution(), 4);
  std::vector<std::string> words;
  for (int j = high.design.base; j < high.design.factors; ++j) {
    const EffectWord w = high.design.generators[static_cast<std::size_t>(j - high.design.base)] |
                         (EffectWord{1} << j);
    words.push_back(word_letters(full_word_of(high, w)));
  }
  EXPECT_EQ(words, (std::vector<std::string>{"BCGH", "BCDEJ", "CDFK"}));
  for (int f : high.flipped) EXPECT_EQ(f, 1);
  const HalfFraction low = half_fraction(d, 0, -1);
  // Half factors 0..8 are B..K: H is half factor 6, J 7, K 8.
  EXPECT_EQ(low.flipped, (std::vector<int>{1, 1, 1, 1, 1, 1, -1, 1, -1}));
}

// y = 100 + 3 x_B + 4 x_A x_B - 5 x_H + 2 x_A x_H (coefficients = half effects): B's effect is
// 2 (3 + 4) = 14 with A high and 2 (3 - 4) = -2 with A low; H's is 2 (-5 + 2) = -6 and
// 2 (-5 - 2) = -14 (H is flipped in the low half, so this checks the sign correction).
TEST(HalfFraction, ConditionalMainEffectsOfAnInteraction) {
  const std::vector<std::string> gens{"H = ABCG", "J = BCDE", "K = ACDF"};
  const FractionalFactorial d = design_from_generators(10, gens);
  std::vector<std::vector<double>> y;
  for (int r = 0; r < d.runs(); ++r) {
    const int a = d.level(r, 0), b = d.level(r, 1), h = d.level(r, 7);
    y.push_back({100.0 + 3.0 * b + 4.0 * a * b - 5.0 * h + 2.0 * a * h});
  }
  for (int level : {1, -1}) {
    const HalfFraction half = half_fraction(d, 0, level);
    const FactorialEffects fx = estimate_effects(half.design, half_responses(half, y));
    const std::vector<EffectEstimate> main = half_main_effects(half, fx);
    ASSERT_EQ(main.size(), 9u);
    EXPECT_NEAR(main[0].estimate, level > 0 ? 14.0 : -2.0, 1e-9);
    EXPECT_EQ(word_letters(main[0].alias.effects[0]), "B");
    EXPECT_NEAR(main[6].estimate, level > 0 ? -6.0 : -14.0, 1e-9);
    EXPECT_EQ(word_letters(main[6].alias.effects[0]), "H");
    for (std::size_t i : {1u, 2u, 3u, 4u, 5u, 7u, 8u}) EXPECT_NEAR(main[i].estimate, 0.0, 1e-9);
    EXPECT_LE(main[6].lo, main[6].hi);
  }
}

TEST(HalfFraction, BadArgumentsAreErrors) {
  const std::vector<std::string> gens{"D = ABC"};
  const FractionalFactorial d = design_from_generators(4, gens);
  EXPECT_THROW(half_fraction(d, 3, 1), InputError);  // D is an added factor
  EXPECT_THROW(half_fraction(d, -1, 1), InputError);
  EXPECT_THROW(half_fraction(d, 0, 0), InputError);
  const FractionalFactorial aliased{3, 2, {EffectWord{1}}};  // C = A
  EXPECT_THROW(half_fraction(aliased, 0, 1), InputError);
  EXPECT_THROW(half_responses(half_fraction(d, 0, 1), {{1.0}}), InputError);
}

}  // namespace
}  // namespace codelevel::stats
