#include "report/attribution_effects_table.h"

#include <algorithm>
#include <string>
#include <vector>

namespace codelevel::report {

namespace {

using doc::NumberFormat;

// The contrast's letters: its leading effect's, or the contrast's own for a higher-order one.
std::string letters(const stats::AliasSet& s) {
  return s.effects.empty() ? stats::word_letters(s.contrast) : stats::word_letters(s.effects[0]);
}

// The clip level a half holds fixed, without any spaces ("clip_eps=0.2").
std::string given_text(const StudyDesign& d, const ClipHalf& h) {
  const auto& f = d.factors[static_cast<std::size_t>(h.half.given)];
  std::string text = f.key + "=" + (h.half.level > 0 ? f.high : f.low);
  text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
  return text;
}

}  // namespace

doc::Table attribution_effects_table(const AttributionAnalysis& a) {
  doc::Table t{.columns = {"algo", "env", "score", "letters", "effect", "aliases", "estimate",
                           "ci_lo", "ci_hi", "distinguishable", "simultaneous", "standard_error",
                           "df", "error_method", "confidence", "given"},
               .id = "effects-data"};
  const std::string score(stats::score_name(a.score));
  const auto row = [&](const AttributionTask& task, const stats::FactorialEffects& fx,
                       const stats::EffectEstimate& e, const std::string& given) {
    std::string aliases;
    for (std::size_t i = 1; i < e.alias.effects.size(); ++i) {
      aliases += (aliases.empty() ? "" : " = ") + stats::word_letters(e.alias.effects[i]);
    }
    t.rows.push_back(
        {{task.algo},
         {task.env},
         {score},
         {letters(e.alias)},
         {e.alias.effects.empty() ? "higher-order" : effect_name(a.design, e.alias.effects[0])},
         {aliases},
         doc::number_cell(e.estimate, NumberFormat::signed_integer),
         doc::number_cell(e.lo, NumberFormat::signed_integer),
         doc::number_cell(e.hi, NumberFormat::signed_integer),
         {e.distinguishable ? "true" : "false"},
         {e.simultaneous ? "true" : "false"},
         doc::number_cell(fx.standard_error, NumberFormat::sig3),
         doc::number_cell(fx.df),
         {std::string(stats::effect_error_method_name(fx.method))},
         doc::number_cell(fx.confidence),
         {given}});
  };
  for (const AttributionTask& task : a.tasks) {
    if (!task.effects) continue;
    const stats::FactorialEffects& fx = *task.effects;
    for (const auto* list : {&fx.effects, &fx.higher}) {
      for (const stats::EffectEstimate& e : *list) row(task, fx, e, "");
    }
    for (const ClipHalf& h : task.given_clip) {
      for (const stats::EffectEstimate& e : h.main)
        row(task, h.effects, e, given_text(a.design, h));
    }
  }
  return t;
}

}  // namespace codelevel::report
