#include "stats/half_fraction.h"

#include <fmt/format.h>

#include "common/error.h"

namespace codelevel::stats {

namespace {

// `word` with bit `c` removed and the bits above it shifted down one place.
EffectWord without_bit(EffectWord word, int c) {
  const EffectWord below = (EffectWord{1} << c) - 1;
  return (word & below) | ((word >> (c + 1)) << c);
}

// The inverse of without_bit for words that do not hold `c`.
EffectWord with_gap(EffectWord word, int c) {
  const EffectWord below = (EffectWord{1} << c) - 1;
  return (word & below) | ((word & ~below) << 1);
}

}  // namespace

int full_factor_of(int given, int half_factor) {
  return half_factor < given ? half_factor : half_factor + 1;
}

HalfFraction half_fraction(const FractionalFactorial& design, int given, int level) {
  if (given < 0 || given >= design.base) {
    throw InputError(fmt::format(
        "half fraction: factor {} is not a base factor of the design (base factors 0..{})", given,
        design.base - 1));
  }
  if (level != 1 && level != -1) {
    throw InputError(fmt::format("half fraction: level must be +1 or -1, got {}", level));
  }
  if (design.factors < 2) throw InputError("half fraction: the design needs two or more factors");
  HalfFraction h;
  h.given = given;
  h.level = level;
  h.design.factors = design.factors - 1;
  h.design.base = design.base - 1;
  const EffectWord c = EffectWord{1} << given;
  for (int i = 0; i < h.design.factors; ++i) h.flipped.push_back(1);
  for (int j = design.base; j < design.factors; ++j) {
    const EffectWord g = design.generators[static_cast<std::size_t>(j - design.base)];
    if (g == c) {
      throw InputError(fmt::format("half fraction: factor {} is aliased with factor {} itself",
                                   factor_letter(j), factor_letter(given)));
    }
    h.design.generators.push_back(without_bit(g, given));
    if (level < 0 && (g & c)) h.flipped[static_cast<std::size_t>(j - 1)] = -1;
  }
  const int low_bits = given;
  for (int r = 0; r < h.design.runs(); ++r) {
    const int below = r & ((1 << low_bits) - 1);
    const int above = (r >> low_bits) << (low_bits + 1);
    h.runs.push_back(above | below | (level > 0 ? (1 << given) : 0));
  }
  return h;
}

EffectWord full_word_of(const HalfFraction& half, EffectWord half_word) {
  return with_gap(half_word, half.given);
}

std::vector<std::vector<double>> half_responses(const HalfFraction& half,
                                                const std::vector<std::vector<double>>& responses) {
  std::vector<std::vector<double>> out;
  for (int r : half.runs) {
    if (r >= static_cast<int>(responses.size())) {
      throw InputError(
          fmt::format("half fraction: run {} has no response ({} given)", r + 1, responses.size()));
    }
    out.push_back(responses[static_cast<std::size_t>(r)]);
  }
  return out;
}

std::vector<EffectEstimate> half_main_effects(const HalfFraction& half,
                                              const FactorialEffects& effects) {
  std::vector<EffectEstimate> out;
  for (int i = 0; i < half.design.factors; ++i) {
    const EffectWord w = EffectWord{1} << i;
    const EffectEstimate* found = nullptr;
    for (const std::vector<EffectEstimate>* list : {&effects.effects, &effects.higher}) {
      for (const EffectEstimate& e : *list) {
        if (e.alias.contrast == half.design.contrast_of(w)) found = &e;
      }
    }
    if (found == nullptr) {
      throw InputError(fmt::format("half fraction: no estimate of factor {}", factor_letter(i)));
    }
    EffectEstimate e = *found;
    if (half.flipped[static_cast<std::size_t>(i)] < 0) {
      // + 0.0 turns a negated zero into +0.
      e.estimate = -e.estimate + 0.0;
      const double lo = -e.hi + 0.0;
      e.hi = -e.lo + 0.0;
      e.lo = lo;
    }
    e.alias.contrast = full_word_of(half, e.alias.contrast);
    for (EffectWord& x : e.alias.effects) x = full_word_of(half, x);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace codelevel::stats
