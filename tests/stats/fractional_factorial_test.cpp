// Two-level fractional-factorial designs: the hand-checked 2^(4-1) with D = ABC, balance and
// orthogonality of every table design, resolutions and minimum aberration of the built-in table
// against an exhaustive search, alias structure, and generator errors.
#include "stats/fractional_factorial.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"

namespace codelevel::stats {
namespace {

constexpr EffectWord A = 1, B = 2, C = 4, D = 8;

std::vector<std::string> texts(const std::vector<AliasSet>& sets) {
  std::vector<std::string> out;
  for (const AliasSet& s : sets) out.push_back(alias_text(s));
  return out;
}

std::string error_of(int factors, const std::vector<std::string>& gens) {
  try {
    design_from_generators(factors, gens);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// 2^(4-1), D = ABC: I = ABCD; resolution IV; every main effect aliased with a three-factor
// interaction, the 2FIs in pairs AB = CD, AC = BD, AD = BC. Standard order: A fastest, D = ABC.
TEST(FractionalFactorial, HandCheckedHalfFraction) {
  const std::vector<std::string> gens{"D = ABC"};
  const FractionalFactorial d = design_from_generators(4, gens);
  EXPECT_EQ(d.runs(), 8);
  EXPECT_EQ(d.base, 3);
  EXPECT_EQ(d.generator_text(3), "D = ABC");
  ASSERT_EQ(d.defining_relation(), (std::vector<EffectWord>{A | B | C | D}));
  EXPECT_EQ(d.word_length_pattern(), (std::vector<int>{0, 0, 0, 0, 1}));
  EXPECT_EQ(d.resolution(), 4);
  EXPECT_EQ(resolution_roman(d.resolution()), "IV");
  const int expected[8][4] = {{-1, -1, -1, -1}, {1, -1, -1, 1}, {-1, 1, -1, 1}, {1, 1, -1, -1},
                              {-1, -1, 1, 1},   {1, -1, 1, -1}, {-1, 1, 1, -1}, {1, 1, 1, 1}};
  for (int r = 0; r < 8; ++r) {
    for (int f = 0; f < 4; ++f) EXPECT_EQ(d.level(r, f), expected[r][f]) << r << " " << f;
  }
  EXPECT_EQ(d.aliases(A), (std::vector<EffectWord>{B | C | D}));
  EXPECT_EQ(d.aliases(A | B), (std::vector<EffectWord>{C | D}));
  const std::vector<AliasSet> sets = alias_structure(d);
  EXPECT_EQ(texts(sets),
            (std::vector<std::string>{"A", "B", "C", "D", "AB = CD", "AC = BD", "AD = BC"}));
  EXPECT_EQ(sets[0].higher_order, 1);  // A = BCD
  EXPECT_EQ(sets[4].higher_order, 0);  // AB = CD and nothing longer
  EXPECT_EQ(word_letters(A | C | D), "ACD");
}

TEST(FractionalFactorial, LettersSkipI) {
  EXPECT_EQ(factor_letter(7), 'H');
  EXPECT_EQ(factor_letter(8), 'J');
  EXPECT_EQ(factor_letter(9), 'K');
  EXPECT_EQ(word_letters(0), "I");
  EXPECT_EQ(word_letters((1u << 7) | (1u << 9)), "HK");
}

// Every column of every table design is balanced (half the runs high) and every pair of main-
// effect columns is orthogonal; in designs of resolution >= V so are all main-effect and 2FI
// columns.
TEST(FractionalFactorial, ColumnsBalancedAndOrthogonal) {
  for (const StandardDesign& s : standard_designs()) {
    const FractionalFactorial d = standard_design(s.factors, s.runs);
    SCOPED_TRACE(std::to_string(s.factors) + " factors, " + std::to_string(s.runs) + " runs");
    std::vector<EffectWord> cols;
    for (int i = 0; i < d.factors; ++i) cols.push_back(EffectWord{1} << i);
    const std::size_t mains = cols.size();
    if (d.resolution() >= 5) {
      for (int i = 0; i < d.factors; ++i) {
        for (int j = i + 1; j < d.factors; ++j) cols.push_back((1u << i) | (1u << j));
      }
    }
    for (std::size_t a = 0; a < cols.size(); ++a) {
      int sum = 0;
      for (int r = 0; r < d.runs(); ++r) sum += d.sign(r, cols[a]);
      EXPECT_EQ(sum, 0) << word_letters(cols[a]);
      for (std::size_t b = a + 1; b < cols.size(); ++b) {
        int dot = 0;
        for (int r = 0; r < d.runs(); ++r) dot += d.sign(r, cols[a]) * d.sign(r, cols[b]);
        EXPECT_EQ(dot, 0) << word_letters(cols[a]) << " . " << word_letters(cols[b]);
      }
    }
    EXPECT_EQ(mains, static_cast<std::size_t>(s.factors));
  }
}

// The table's listed resolution is the computed one, and its word-length pattern equals the one an
// exhaustive search over every generator set finds (so the table is minimum aberration and its
// resolution is the highest the run count can reach).
TEST(FractionalFactorial, TableIsMinimumAberration) {
  for (const StandardDesign& s : standard_designs()) {
    SCOPED_TRACE(std::to_string(s.factors) + " factors, " + std::to_string(s.runs) + " runs");
    const FractionalFactorial d = standard_design(s.factors, s.runs);
    EXPECT_EQ(d.runs(), s.runs);
    EXPECT_EQ(d.resolution(), s.resolution);
    const FractionalFactorial best = minimum_aberration_search(s.factors, s.runs);
    EXPECT_EQ(d.word_length_pattern(), best.word_length_pattern());
  }
  // The comparison can fail: 2^(7-2) with F = ABC, G = ABD has three words of length 4
  // (ABCF, ABDG, CDFG), the minimum-aberration one only one (CEFG).
  const std::vector<std::string> worse{"F = ABC", "G = ABD"};
  EXPECT_GT(design_from_generators(7, worse).word_length_pattern(),
            minimum_aberration_search(7, 32).word_length_pattern());
  EXPECT_EQ(minimum_aberration_search(7, 32).word_length_pattern()[4], 1);
}

// The two designs of the attribution studies.
TEST(FractionalFactorial, AttributionDesigns) {
  const FractionalFactorial v = standard_design(10, 128);
  EXPECT_EQ(v.resolution(), 5);
  EXPECT_EQ(v.word_length_pattern(), (std::vector<int>{0, 0, 0, 0, 0, 3, 3, 1, 0, 0, 0}));
  const std::vector<AliasSet> sv = alias_structure(v);
  ASSERT_EQ(sv.size(), 55u);  // 10 main effects and 45 2FIs, each in its own column
  for (const AliasSet& s : sv) EXPECT_EQ(s.effects.size(), 1u) << alias_text(s);
  EXPECT_EQ(v.generator_text(7), "H = ABCG");

  const FractionalFactorial iv = standard_design(10, 32);
  EXPECT_EQ(iv.resolution(), 4);
  EXPECT_EQ(iv.word_length_pattern()[4], 10);
  const std::vector<AliasSet> si = alias_structure(iv);
  for (int f = 0; f < 10; ++f) {
    EXPECT_EQ(si[f].effects, (std::vector<EffectWord>{EffectWord{1} << f}));  // clear of 2FIs
  }
  int two_fi = 0;
  for (const AliasSet& s : si) {
    for (EffectWord e : s.effects) two_fi += word_length(e) == 2;
  }
  EXPECT_EQ(two_fi, 45);
  // AB: the length-4 words are XY plus the two base letters X and Y omit (F omits E, ..., K
  // omits A), so AB = JK.
  EXPECT_EQ(alias_text(si[10]), "AB = JK");
}

TEST(FractionalFactorial, RunsAndResolutionLimits) {
  EXPECT_EQ(fewest_runs(10, 5), 128);
  EXPECT_EQ(fewest_runs(10, 4), 32);
  EXPECT_EQ(fewest_runs(10, 3), 16);
  EXPECT_EQ(best_resolution(10, 32), 4);
  EXPECT_EQ(best_resolution(10, 128), 5);
  EXPECT_EQ(best_resolution(10, 24), 0);
  EXPECT_EQ(best_resolution(4, 16), kFullResolution);  // full factorial: every effect clear
  EXPECT_EQ(fewest_runs(4, 6), 16);
  EXPECT_EQ(resolution_roman(kFullResolution), "full");
  EXPECT_EQ(resolution_roman(5), "V");
  EXPECT_EQ(full_factorial(3).runs(), 8);
  EXPECT_TRUE(full_factorial(3).defining_relation().empty());
  EXPECT_THROW(standard_design(10, 256), InputError);
}

TEST(FractionalFactorial, GeneratorErrors) {
  EXPECT_NE(error_of(4, {"D ABC"}).find("expected 'D = <base letters>'"), std::string::npos);
  EXPECT_NE(error_of(4, {"E = ABC"}).find("must define factor D"), std::string::npos);
  EXPECT_NE(error_of(4, {"D = ABD"}).find("'D' is not a base factor"), std::string::npos);
  EXPECT_NE(error_of(4, {"D = -ABC"}).find("signs are not supported"), std::string::npos);
  EXPECT_NE(error_of(4, {"D = ABA"}).find("repeated"), std::string::npos);
  EXPECT_NE(error_of(3, {"B = A", "C = A", "D = A"}).find("base factors"), std::string::npos);
  EXPECT_EQ(error_of(10, {"H = ABCG", "J = BCDE", "K = ACDF"}), "");
}

}  // namespace
}  // namespace codelevel::stats
