// One half of a regular two-level design: the runs at one level of a base factor, read as a
// design over the other factors. In the runs where base factor c is at level s (+1 or -1), a
// defining word that holds c becomes a word without it, with sign s; so the half is the regular
// fraction whose generators are the full design's with c removed, and an added factor whose
// generator held c has, in the low half, the negative of that fraction's column (its estimates
// change sign: `flipped`). Example: in the 2^(10-3) attribution design (H = ABCG, J = BCDE,
// K = ACDF) the 64 runs with A high form the 2^(9-3) design H = BCG, J = BCDE, K = CDF of
// resolution IV: the conditional main effects of the nine other factors are clear of
// two-factor interactions, and its pure higher-order contrasts give an error estimate from
// those 64 runs alone.
#pragma once

#include <vector>

#include "stats/factorial_effects.h"
#include "stats/fractional_factorial.h"

namespace codelevel::stats {

// The runs of a design at one level of one of its base factors, as a design of its own.
struct HalfFraction {
  int given = 0;               // the fixed factor (index in the full design, a base factor)
  int level = 1;               // its level in these runs: +1 (high) or -1 (low)
  FractionalFactorial design;  // over the other factors; half factor i is full factor
                               // i (i < given) or i + 1 (i >= given)
  std::vector<int> runs;       // per half run (the half design's standard order): full run
  std::vector<int> flipped;    // per half factor: +1, or -1 if its levels in these runs are
                               // the negative of the half design's (estimates change sign)
};

// The full design's factor index of half factor `half_factor` of a half fixing `given`.
int full_factor_of(int given, int half_factor);

// The half of `design` at `level` (+1 or -1) of base factor `given`. Throws InputError if given
// is not a base factor, level is not +1 or -1, the design has a single factor, or an added
// factor is aliased with `given` itself (it would be constant in the half).
HalfFraction half_fraction(const FractionalFactorial& design, int given, int level);

// A word of the half design written over the full design's factors (so its letters are the
// full design's).
EffectWord full_word_of(const HalfFraction& half, EffectWord half_word);

// The responses of the half's runs (half standard order) taken from the full design's.
std::vector<std::vector<double>> half_responses(const HalfFraction& half,
                                                const std::vector<std::vector<double>>& responses);

// Per half factor (half order), its main effect in these runs from `effects` (estimated on
// half.design), sign-corrected to the full design's levels and with every word written over the
// full design's factors; a factor whose column holds another main effect keeps it in its alias.
std::vector<EffectEstimate> half_main_effects(const HalfFraction& half,
                                              const FactorialEffects& effects);

}  // namespace codelevel::stats
