#include "report/attribution_section.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>

#include <fmt/format.h>

#include "harness/switch_catalog.h"
#include "report/attribution_effects_table.h"
#include "report/attribution_figures.h"
#include "report/csv_renderer.h"
#include "report/inert_switches.h"
#include "report/section_vocabulary.h"
#include "report/stored_results.h"
#include "report/text_format.h"
#include "report/vocabulary.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

namespace {

// A table as text cells, rendered as Markdown or HTML.
struct TextTable {
  std::string id;                              // HTML id
  std::vector<std::string> header;             // column titles
  std::vector<std::vector<std::string>> rows;  // cells
};

// The table as a document table.
doc::Table doc_table(const TextTable& t) { return doc::text_table(t.id, t.header, t.rows); }

// What the low and high level of a known factor mean: its number in the paper's list ({n}) and
// its meaning ({meaning}) from the switch catalog, its levels beside the presets'.
std::string level_meaning(const std::string& key) {
  const harness::SwitchEntry* s = harness::find_switch(key);
  if (s == nullptr) return "";
  return factor_levels_text(key, s->paper_number, s->meaning);
}

// Digits after the point for numbers whose uncertainty is `se`.
int decimals_for(double se) {
  if (se >= 10.0) return 0;
  if (se >= 1.0) return 1;
  return 2;
}

std::string signed_num(double v, int decimals) {
  if (std::isnan(v)) return "-";
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
  return fmt::format("{:+.{}f}", v, decimals);
}

std::string num(double v, int decimals) { return fmt::format("{:.{}f}", v, decimals); }

std::string letters_of(const stats::AliasSet& s) {
  return s.effects.empty() ? stats::word_letters(s.contrast) : stats::word_letters(s.effects[0]);
}

std::string verdict(const stats::EffectEstimate& e) {
  return effect_verdict_text(e.distinguishable, e.simultaneous);
}

std::string aliases_of(const StudyDesign& d, const stats::EffectEstimate& e) {
  std::string s;
  for (std::size_t i = 1; i < e.alias.effects.size(); ++i) {
    s += (s.empty() ? "" : " = ") + stats::word_letters(e.alias.effects[i]) + " (" +
         effect_name(d, e.alias.effects[i]) + ")";
  }
  return s.empty() ? "-" : s;
}

// How the effects' CIs were made, as paragraphs of short sentences: the error's source and its
// numbers, and for pooled higher-order contrasts the Lenth check of that pooling. `lead` opens
// the first sentence (e.g. "In the clip_eps = 0.2 half, ").
std::vector<doc::Block> method_blocks(const stats::FactorialEffects& fx, const std::string& lead) {
  const int dec = decimals_for(fx.standard_error);
  std::vector<doc::Block> out;
  doc::append_lead_and_list(
      out,
      effects_method_text(fx, lead, num(fx.standard_error, dec), num(fx.margin, dec),
                          num(fx.simultaneous_margin, dec)),
      "");
  if (fx.method == stats::EffectErrorMethod::higher_order_contrasts) {
    out.push_back(doc::Paragraph{
        lenth_check_text(fx.effects.size() + fx.higher.size(), num(fx.lenth_pse, dec),
                         fx.standard_error > 0.0 ? fx.lenth_pse / fx.standard_error : 0.0)});
  }
  return out;
}

// The estimate whose column holds `word` (a main effect or 2FI), or null.
const stats::EffectEstimate* effect_of(const stats::FactorialEffects& fx, stats::EffectWord word) {
  for (const stats::EffectEstimate& e : fx.effects) {
    for (stats::EffectWord w : e.alias.effects) {
      if (w == word) return &e;
    }
  }
  return nullptr;
}

const stats::EffectEstimate* main_effect(const stats::FactorialEffects& fx, int factor) {
  return effect_of(fx, stats::EffectWord{1} << factor);
}

TextTable factors_table(const StudyDesign& d) {
  TextTable t{"attribution-factors", factors_columns_text(), {}};
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    t.rows.push_back({std::string(1, stats::factor_letter(static_cast<int>(f))), d.factors[f].key,
                      d.factors[f].low, d.factors[f].high, level_meaning(d.factors[f].key)});
  }
  return t;
}

TextTable main_effects_table(const StudyDesign& d, const stats::FactorialEffects& fx,
                             const std::string& id) {
  TextTable t{id, main_effects_columns_text(), {}};
  std::vector<std::pair<double, int>> order;
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    const stats::EffectEstimate* e = main_effect(fx, static_cast<int>(f));
    order.emplace_back(e ? -std::abs(e->estimate) : 0.0, static_cast<int>(f));
  }
  std::stable_sort(order.begin(), order.end());
  const int dec = decimals_for(fx.standard_error);
  int rank = 0;
  for (const auto& [neg, f] : order) {
    const stats::EffectEstimate* e = main_effect(fx, f);
    const bool clip = f == clip_factor(d);
    t.rows.push_back({std::to_string(++rank),
                      std::string(1, stats::factor_letter(f)) + " " + d.factors[f].key +
                          (clip ? ratio_clip_mark_text() : ""),
                      d.factors[f].low + " -> " + d.factors[f].high,
                      e ? signed_num(e->estimate, dec) + " [" + signed_num(e->lo, dec) + ", " +
                              signed_num(e->hi, dec) + "]"
                        : "-",
                      e ? verdict(*e) : "-"});
  }
  return t;
}

TextTable effects_table(const StudyDesign& d, const stats::FactorialEffects& fx,
                        const std::string& id) {
  TextTable t{id, effects_columns_text(), {}};
  const int dec = decimals_for(fx.standard_error);
  int rank = 0;
  for (const stats::EffectEstimate& e : fx.effects) {
    t.rows.push_back({std::to_string(++rank), effect_name(d, e.alias.effects[0]),
                      letters_of(e.alias),
                      signed_num(e.estimate, dec) + " [" + signed_num(e.lo, dec) + ", " +
                          signed_num(e.hi, dec) + "]",
                      verdict(e), aliases_of(d, e)});
  }
  return t;
}

std::string clip_sentence(const StudyDesign& d, const stats::FactorialEffects& fx) {
  const int c = clip_factor(d);
  if (c < 0) return "";
  const stats::EffectEstimate* e = main_effect(fx, c);
  if (e == nullptr) return "";
  const int dec = decimals_for(fx.standard_error);
  int rank = 1;
  std::string larger;
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    const stats::EffectEstimate* o = main_effect(fx, static_cast<int>(f));
    if (static_cast<int>(f) == c || o == nullptr) continue;
    if (std::abs(o->estimate) > std::abs(e->estimate)) {
      ++rank;
      larger +=
          (larger.empty() ? "" : ", ") + d.factors[f].key + " " + signed_num(o->estimate, dec);
    }
  }
  return clip_effect_text(d.factors[c].low, d.factors[c].high, signed_num(e->estimate, dec),
                          signed_num(e->lo, dec), signed_num(e->hi, dec), e->distinguishable, rank,
                          d.factors.size(), larger);
}

// One effect as a list item: its letters, name and estimate.
doc::ListItem effect_item(const StudyDesign& d, const stats::EffectEstimate& e, int dec) {
  return {letters_of(e.alias) + " " + effect_name(d, e.alias.effects[0]) + " " +
          signed_num(e.estimate, dec)};
}

// The effects distinguishable from zero as a list, split by the simultaneous margin, and how
// many a null design would show by chance.
std::vector<doc::Block> distinguishable_blocks(const StudyDesign& d,
                                               const stats::FactorialEffects& fx) {
  const int dec = decimals_for(fx.standard_error);
  const std::size_t m = fx.effects.size();
  doc::ListItem sim{simultaneous_lead_text(m, fx.confidence)};
  doc::ListItem only{not_simultaneous_lead_text()};
  for (const stats::EffectEstimate& e : fx.effects) {
    if (e.simultaneous) {
      sim.items.push_back(effect_item(d, e, dec));
    } else if (e.distinguishable) {
      only.items.push_back(effect_item(d, e, dec));
    }
  }
  if (sim.items.empty() && only.items.empty()) {
    return {doc::Paragraph{no_effect_distinguishable_text(m)}};
  }
  if (sim.items.empty()) sim.text += none_suffix_text();
  doc::List list;
  list.items.push_back(std::move(sim));
  if (!only.items.empty()) list.items.push_back(std::move(only));
  return {doc::Paragraph{distinguishable_lead_text()}, std::move(list),
          doc::Paragraph{chance_distinguishable_text(fx.confidence, m)}};
}

std::string design_summary(const StudyDesign& d) {
  const stats::FractionalFactorial& x = d.design;
  std::string gens;
  for (int j = x.base; j < x.factors; ++j) gens += (gens.empty() ? "" : ", ") + x.generator_text(j);
  std::string s =
      design_summary_text(x.factors, x.added(), x.runs(), stats::resolution_roman(x.resolution()),
                          d.from_table, gens, stats::factor_letter(x.base - 1));
  const std::vector<stats::EffectWord> rel = x.defining_relation();
  if (!rel.empty()) {
    std::string words = "I";
    for (stats::EffectWord w : rel) words += " = " + stats::word_letters(w);
    const std::vector<int> wlp = x.word_length_pattern();
    std::string pattern;
    for (int l = 3; l <= x.factors; ++l) {
      if (wlp[l] > 0) pattern += fmt::format("{}A{} = {}", pattern.empty() ? "" : ", ", l, wlp[l]);
    }
    s += defining_relation_text(words, pattern);
  }
  return s;
}

// The alias chains up to two-factor interactions: a list of the chains, or a paragraph saying
// there are none.
std::vector<doc::Block> alias_blocks(const StudyDesign& d) {
  doc::List chains;
  for (const stats::AliasSet& s : stats::alias_structure(d.design)) {
    if (s.effects.size() < 2) continue;
    chains.items.push_back({stats::alias_text(s)});
  }
  if (chains.items.empty()) {
    return {doc::Paragraph{no_aliases_text(), "attribution-aliases"}};
  }
  return {doc::Paragraph{aliases_lead_text(), "attribution-aliases"}, std::move(chains),
          doc::Paragraph{aliases_rest_text()}};
}

TextTable matrix_table(const StudyDesign& d) {
  TextTable t{"attribution-matrix", {matrix_run_column_text()}, {}};
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    t.header.push_back(std::string(1, stats::factor_letter(static_cast<int>(f))));
  }
  for (int r = 0; r < d.design.runs(); ++r) {
    std::vector<std::string> row{std::to_string(r + 1)};
    for (std::size_t f = 0; f < d.factors.size(); ++f) {
      row.push_back(d.design.level(r, static_cast<int>(f)) > 0 ? "+" : "-");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// Why the failed points among the missing ones will not score by resuming the sweep: a lead, the
// list of those points with their reasons, and what to do (nothing if none failed).
void append_failed(const AttributionTask& t, std::vector<doc::Block>& out) {
  if (t.failed.empty()) return;
  doc::List list{.css_class = "missing"};
  for (const std::string& f : t.failed) list.items.push_back({f});
  out.push_back(doc::Paragraph{failed_points_text(t.failed.size()), "", "missing"});
  out.push_back(std::move(list));
  out.push_back(doc::Paragraph{second_agent_text(), "", "missing"});
}

// The design points without a score (the first five, and how many more), and why the failed
// ones among them will not score on resume.
std::vector<doc::Block> missing_blocks(const AttributionTask& t, int runs) {
  doc::List list{.css_class = "missing"};
  for (std::size_t i = 0; i < t.missing.size() && i < 5; ++i) list.items.push_back({t.missing[i]});
  if (t.missing.size() > 5) list.items.push_back({more_items_text(t.missing.size() - 5)});
  std::vector<doc::Block> out;
  out.push_back(
      doc::Paragraph{effects_not_computed_text(runs - t.points_scored, runs), "", "missing"});
  out.push_back(std::move(list));
  append_failed(t, out);
  return out;
}

std::string interval_text(const stats::EffectEstimate& e, int dec) {
  return signed_num(e.estimate, dec) + " [" + signed_num(e.lo, dec) + ", " + signed_num(e.hi, dec) +
         "]";
}

// The main effects of the other factors at each level of the clip, analysed half by half.
std::vector<ClipHalf> clip_halves(const StudyDesign& d,
                                  const std::vector<std::vector<double>>& responses,
                                  double confidence) {
  const int c = clip_factor(d);
  if (c < 0 || c >= d.design.base || d.design.factors < 2) return {};
  std::vector<ClipHalf> out;
  for (int level : {1, -1}) {
    ClipHalf h;
    h.half = stats::half_fraction(d.design, c, level);
    h.effects = stats::estimate_effects(h.half.design, stats::half_responses(h.half, responses),
                                        confidence);
    h.main = stats::half_main_effects(h.half, h.effects);
    out.push_back(std::move(h));
  }
  return out;
}

std::string clip_level_text(const StudyDesign& d, const ClipHalf& h) {
  const auto& f = d.factors[static_cast<std::size_t>(h.half.given)];
  return f.key + " = " + (h.half.level > 0 ? f.high : f.low);
}

// Rows: the other factors by |effect| in the first half (the clip's high level).
TextTable clip_halves_table(const StudyDesign& d, const AttributionTask& t, const std::string& id) {
  const ClipHalf& on = t.given_clip[0];
  const ClipHalf& off = t.given_clip[1];
  const int c = on.half.given;
  TextTable tab{id,
                clip_halves_columns_text(clip_level_text(d, on), clip_level_text(d, off),
                                         d.factors[static_cast<std::size_t>(c)].key),
                {}};
  std::vector<std::pair<double, int>> order;
  for (std::size_t i = 0; i < on.main.size(); ++i) {
    order.emplace_back(-std::abs(on.main[i].estimate), static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end());
  const int dec_on = decimals_for(on.effects.standard_error);
  const int dec_off = decimals_for(off.effects.standard_error);
  const int dec_full = decimals_for(t.effects->standard_error);
  int rank = 0;
  for (const auto& [neg, i] : order) {
    const int f = stats::full_factor_of(c, i);
    const stats::EffectEstimate* ix =
        effect_of(*t.effects, (stats::EffectWord{1} << c) | (stats::EffectWord{1} << f));
    const stats::EffectEstimate& a = on.main[static_cast<std::size_t>(i)];
    const stats::EffectEstimate& b = off.main[static_cast<std::size_t>(i)];
    tab.rows.push_back(
        {std::to_string(++rank),
         std::string(1, stats::factor_letter(f)) + " " + d.factors[static_cast<std::size_t>(f)].key,
         interval_text(a, dec_on), verdict(a), interval_text(b, dec_off), verdict(b),
         ix ? interval_text(*ix, dec_full) : "-"});
  }
  return tab;
}

// What the halves of the design at each level of the clip are, and how their main effects are
// read: two paragraphs of short sentences.
std::vector<doc::Block> clip_halves_design_blocks(const StudyDesign& d, const AttributionTask& t) {
  const ClipHalf& on = t.given_clip[0];
  const stats::FractionalFactorial& x = on.half.design;
  std::string words = "I";
  for (stats::EffectWord w : x.defining_relation()) {
    words += " = " + stats::word_letters(stats::full_word_of(on.half, w));
  }
  const bool clear = x.resolution() >= 4;
  return {doc::Paragraph{clip_halves_design_text(x.runs(), clip_level_text(d, on), x.factors,
                                                 x.added(), stats::resolution_roman(x.resolution()),
                                                 clip_level_text(d, t.given_clip[1]), words)},
          doc::Paragraph{clip_halves_reading_text(clear)}};
}

// The half's distinguishable main effects by |effect|: a lead and a list, or "none".
std::vector<doc::Block> clip_halves_verdict_blocks(const StudyDesign& d, const ClipHalf& h) {
  const int dec = decimals_for(h.effects.standard_error);
  std::vector<const stats::EffectEstimate*> yes;
  for (const stats::EffectEstimate& e : h.main) {
    if (e.distinguishable) yes.push_back(&e);
  }
  std::stable_sort(yes.begin(), yes.end(), [](const auto* a, const auto* b) {
    return std::abs(a->estimate) > std::abs(b->estimate);
  });
  const std::string lead = clip_half_lead_text(clip_level_text(d, h));
  if (yes.empty()) return {doc::Paragraph{lead + clip_half_none_text()}};
  doc::List list;
  for (const stats::EffectEstimate* e : yes) {
    list.items.push_back({effect_name(d, e->alias.effects[0]) + " " + interval_text(*e, dec)});
  }
  return {doc::Paragraph{lead}, std::move(list)};
}

// The mean point score at each combination of the levels of factors x < y (order: both low, only
// y high, only x high, both high), over every design point or, if `given` >= 0, over those with
// factor `given` high; with the count of points per combination.
struct PairMeans {
  std::array<double, 4> mean{};
  std::array<int, 4> points{};
};

PairMeans pair_means(const StudyDesign& d, const std::vector<double>& point_means, int x, int y,
                     int given) {
  PairMeans m;
  std::array<double, 4> sum{};
  for (int r = 0; r < d.design.runs(); ++r) {
    if (given >= 0 && d.design.level(r, given) < 0) continue;
    const auto k = static_cast<std::size_t>((d.design.level(r, x) > 0 ? 2 : 0) +
                                            (d.design.level(r, y) > 0 ? 1 : 0));
    sum[k] += point_means[static_cast<std::size_t>(r)];
    ++m.points[k];
  }
  for (std::size_t k = 0; k < 4; ++k) {
    m.mean[k] = m.points[k] > 0 ? sum[k] / m.points[k] : std::nan("");
  }
  return m;
}

// A distinguishable two-factor interaction read as mean scores.
struct InteractionRead {
  const stats::EffectEstimate* effect = nullptr;  // its estimate in the full design
  int x = 0;                                      // first factor (lower letter)
  int y = 0;                                      // second factor
  PairMeans all;                                  // over every design point
  std::optional<PairMeans> clip_on;               // over the points with the clip on, for a
                                                  // pair without the clip
};

// Every two-factor interaction of the full design distinguishable from zero (by |effect|), read
// by the first pair of its alias chain.
std::vector<InteractionRead> interaction_reads(const StudyDesign& d, const AttributionTask& t) {
  const int clip = clip_factor(d);
  std::vector<InteractionRead> out;
  for (const stats::EffectEstimate& e : t.effects->effects) {
    if (!e.distinguishable || e.alias.effects.empty()) continue;
    const stats::EffectWord w = e.alias.effects[0];
    if (stats::word_length(w) != 2) continue;
    InteractionRead r;
    r.effect = &e;
    r.x = std::countr_zero(w);
    r.y = std::countr_zero(w & (w - 1));
    r.all = pair_means(d, t.point_means, r.x, r.y, -1);
    if (clip >= 0 && r.x != clip && r.y != clip) {
      r.clip_on = pair_means(d, t.point_means, r.x, r.y, clip);
    }
    out.push_back(r);
  }
  return out;
}

// The interaction reads as a table: a row over all points and, for a pair without the clip, a
// row with the clip on.
TextTable interaction_means_table(const StudyDesign& d, const AttributionTask& t,
                                  const std::vector<InteractionRead>& reads,
                                  const std::string& id) {
  TextTable tab{id, interaction_means_columns_text(), {}};
  const int dec = decimals_for(t.effects->standard_error);
  const auto row = [&](const std::string& name, const std::string& estimate, const PairMeans& m,
                       const std::string& where) {
    const int n = m.points[0] + m.points[1] + m.points[2] + m.points[3];
    std::vector<std::string> cells{name, estimate, interaction_points_text(n, m.points[0], where)};
    for (std::size_t k = 0; k < 4; ++k) cells.push_back(num(m.mean[k], dec));
    tab.rows.push_back(std::move(cells));
  };
  for (const InteractionRead& r : reads) {
    const stats::EffectEstimate& e = *r.effect;
    const std::string name = stats::word_letters(e.alias.effects[0]) + " " +
                             effect_name(d, e.alias.effects[0]) +
                             (e.alias.effects.size() > 1 ? " (= " + aliases_of(d, e) + ")" : "");
    row(name, interval_text(e, dec), r.all, "");
    if (r.clip_on) {
      const auto& c = d.factors[static_cast<std::size_t>(clip_factor(d))];
      row("", "", *r.clip_on, ", " + c.key + " = " + c.high);
    }
  }
  return tab;
}

// The two-factor interactions that share the column of x and y's interaction in the points with
// the clip on (the design's words that hold the clip, with it removed: in the attribution design
// H = ABCG makes GH = BC there), each with its effect over those points: the mean score of the
// points whose two factors are at the same level minus that of the points where they differ.
struct ClipOnAlias {
  int u = 0, v = 0;     // its factors
  double effect = 0.0;  // its effect over the points with the clip on
};
std::vector<ClipOnAlias> clip_on_aliases(const StudyDesign& d,
                                         const std::vector<double>& point_means, int x, int y) {
  const int clip = clip_factor(d);
  std::vector<ClipOnAlias> out;
  if (clip < 0) return out;
  const stats::EffectWord clip_bit = stats::EffectWord{1} << clip;
  const stats::EffectWord pair = (stats::EffectWord{1} << x) | (stats::EffectWord{1} << y);
  for (stats::EffectWord word : d.design.defining_relation()) {
    if ((word & clip_bit) == 0) continue;
    const stats::EffectWord alias = pair ^ (word & ~clip_bit);
    if (stats::word_length(alias) != 2) continue;
    ClipOnAlias a;
    a.u = std::countr_zero(alias);
    a.v = std::countr_zero(alias & (alias - 1));
    std::array<double, 2> sum{};
    std::array<int, 2> n{};
    for (int r = 0; r < d.design.runs(); ++r) {
      if (d.design.level(r, clip) < 0) continue;
      const std::size_t same = d.design.sign(r, alias) > 0 ? 0 : 1;
      sum[same] += point_means[static_cast<std::size_t>(r)];
      ++n[same];
    }
    a.effect = sum[0] / n[0] - sum[1] / n[1];
    out.push_back(a);
  }
  return out;
}

// For a pair whose one factor cannot act at the other's level (report/inert_switches.h): "With
// X = low, Y cannot act. So "Y only" runs the configuration of "both off" ..." and why their
// means differ: the two groups are other design points, and where the pair's interaction shares
// its column with another two-factor interaction in these points (clip_on_aliases), the groups
// differ in that pair's levels; else their difference is the noise and imbalance of the means.
// One note per factor that cannot act (the roles swapped for the second); none if neither.
std::vector<std::string> inert_pair_notes(const StudyDesign& d,
                                          const std::vector<double>& point_means, int x, int y,
                                          const PairMeans& m, int dec) {
  std::vector<std::string> out;
  const auto note = [&](const results::StudyDesignFactor& off, const results::StudyDesignFactor& on,
                        double only, double none) {
    const auto inert = inert_switches({{off.key, off.low}, {on.key, on.high}});
    if (std::none_of(inert.begin(), inert.end(),
                     [&](const InertSwitch& w) { return w.key == on.key; })) {
      return;
    }
    std::string s = inert_pair_text(off.key, off.low, on.key);
    std::string aliases;
    for (const ClipOnAlias& a : clip_on_aliases(d, point_means, x, y)) {
      const auto& fu = d.factors[static_cast<std::size_t>(a.u)];
      const auto& fv = d.factors[static_cast<std::size_t>(a.v)];
      aliases += clip_on_alias_text(aliases.empty(), fu.key, fv.key, signed_num(a.effect, dec));
    }
    if (aliases.empty()) {
      s += inert_noise_text(signed_num(only - none, dec));
    } else {
      const auto& c = d.factors[static_cast<std::size_t>(clip_factor(d))];
      s += inert_shared_column_text(c.key, c.high, aliases, signed_num(only - none, dec), on.key);
    }
    out.push_back(std::move(s));
  };
  const auto& fx = d.factors[static_cast<std::size_t>(x)];
  const auto& fy = d.factors[static_cast<std::size_t>(y)];
  note(fx, fy, m.mean[1], m.mean[0]);
  note(fy, fx, m.mean[2], m.mean[0]);
  return out;
}

// Each distinguishable interaction of a pair whose second factor cannot act at the first's low
// level (report/inert_switches.h): there the second factor's conditional effect is 0, so the
// pair's own interaction equals the second factor's main effect (both are half its effect at the
// first's high level), and whatever the two estimates differ by belongs to the longer effects
// their columns hold. "Interactions an inert switch fixes:" and one list item per such pair: "X
// × Y (XY e [lo, hi]) and Y's main effect (Y e [lo, hi]) are one effect. ..." (none if none).
// The difference of two orthogonal contrasts of equal standard error has sqrt(2) times their
// margin.
std::vector<doc::Block> inert_interactions_blocks(const StudyDesign& d, const AttributionTask& t,
                                                  const std::vector<InteractionRead>& reads) {
  const int dec = decimals_for(t.effects->standard_error);
  doc::List list{.css_class = "inert-interactions"};
  for (const InteractionRead& r : reads) {
    for (const auto& [x, y] : {std::pair{r.x, r.y}, std::pair{r.y, r.x}}) {
      const auto& fx = d.factors[static_cast<std::size_t>(x)];
      const auto& fy = d.factors[static_cast<std::size_t>(y)];
      const auto inert = inert_switches({{fx.key, fx.low}, {fy.key, fy.high}});
      if (std::none_of(inert.begin(), inert.end(),
                       [&](const InertSwitch& w) { return w.key == fy.key; })) {
        continue;
      }
      const stats::EffectWord main = stats::EffectWord{1} << y;
      const auto it = std::find_if(t.effects->effects.begin(), t.effects->effects.end(),
                                   [&](const stats::EffectEstimate& e) {
                                     return !e.alias.effects.empty() && e.alias.effects[0] == main;
                                   });
      if (it == t.effects->effects.end()) continue;
      const double diff = r.effect->estimate - it->estimate;
      const double margin = std::sqrt(2.0) * t.effects->margin;
      std::string longer;
      int named = 0;
      for (stats::EffectWord w : d.design.aliases(r.effect->alias.effects[0])) {
        if (stats::word_length(w) != 3 || named == 3) continue;
        longer += (longer.empty() ? "" : ", ") + stats::word_letters(w) + " " + effect_name(d, w);
        ++named;
      }
      const bool zero = diff - margin <= 0.0 && diff + margin >= 0.0;
      const bool shared =
          !d.design.aliases(r.effect->alias.effects[0]).empty() || !d.design.aliases(main).empty();
      list.items.push_back({inert_interaction_text(
          InertInteraction{.interaction = effect_name(d, r.effect->alias.effects[0]),
                           .letters = stats::word_letters(r.effect->alias.effects[0]),
                           .interval = interval_text(*r.effect, dec),
                           .inert_key = fy.key,
                           .main_letters = stats::word_letters(main),
                           .main_interval = interval_text(*it, dec),
                           .low_key = fx.key,
                           .low_level = fx.low,
                           .high_level = fx.high,
                           .difference = signed_num(diff, dec),
                           .lo = signed_num(diff - margin, dec),
                           .hi = signed_num(diff + margin, dec),
                           .reading = zero     ? InertDifference::zero
                                      : shared ? InertDifference::longer
                                               : InertDifference::contradiction,
                           .longer = longer})});
    }
  }
  if (list.items.empty()) return {};
  return {doc::Paragraph{inert_interactions_lead_text(), "", "inert-interactions"},
          std::move(list)};
}

// The interactions of two optimizations read with the clip on: "Interactions with clip_eps =
// 0.2:" and one list item per pair, "X × Y (+e [lo, hi] in the full design): mean score a with
// both off, ...", with a nested item per factor of the pair that cannot act (none if no pair).
std::vector<doc::Block> clip_on_interactions_blocks(const StudyDesign& d, const AttributionTask& t,
                                                    const std::vector<InteractionRead>& reads) {
  const int dec = decimals_for(t.effects->standard_error);
  doc::List list{.css_class = "clip-interactions"};
  for (const InteractionRead& r : reads) {
    if (!r.clip_on) continue;
    const PairMeans& m = *r.clip_on;
    doc::ListItem item{clip_on_means_text(
        effect_name(d, r.effect->alias.effects[0]), interval_text(*r.effect, dec),
        num(m.mean[0], dec), num(m.mean[1], dec), d.factors[static_cast<std::size_t>(r.y)].key,
        num(m.mean[2], dec), d.factors[static_cast<std::size_t>(r.x)].key, num(m.mean[3], dec))};
    for (std::string& note : inert_pair_notes(d, t.point_means, r.x, r.y, m, dec)) {
      item.items.push_back({std::move(note)});
    }
    list.items.push_back(std::move(item));
  }
  if (list.items.empty()) return {};
  const auto& c = d.factors[static_cast<std::size_t>(clip_factor(d))];
  return {doc::Paragraph{clip_on_interactions_lead_text(c.key, c.high), "", "clip-interactions"},
          std::move(list)};
}

// How the interaction-means table reads: a lead and one line per term.
std::vector<std::string> interaction_means_lines(const StudyDesign& d) {
  const int clip = clip_factor(d);
  if (clip < 0) return interaction_means_text("", "");
  const auto& c = d.factors[static_cast<std::size_t>(clip)];
  return interaction_means_text(c.key, c.high);
}

// What an effect is: short sentences.
std::string intro(const AttributionAnalysis& a) { return attribution_intro_text(a.score); }

}  // namespace

int clip_factor(const StudyDesign& design) {
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    if (design.factors[f].key == "clip_eps") return static_cast<int>(f);
  }
  return -1;
}

std::string effect_name(const StudyDesign& design, stats::EffectWord effect) {
  std::string s;
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    if (effect & (stats::EffectWord{1} << f)) s += (s.empty() ? "" : " × ") + design.factors[f].key;
  }
  return s.empty() ? "mean" : s;
}

std::optional<AttributionAnalysis> build_attribution(const StudyResults& results,
                                                     const std::vector<CellSummary>& summaries,
                                                     stats::Score score, double confidence) {
  const Study& study = results.study;
  if (!study.design) return std::nullopt;
  AttributionAnalysis a;
  a.design = *study.design;
  a.score = score;
  const auto points = design_points(a.design);
  for (const std::string& algo : study.algos) {
    for (const std::string& env : study.envs) {
      AttributionTask t{algo, env, 0, {}, {}, {}, {}, {}};
      std::vector<std::vector<double>> responses(points.size());
      for (std::size_t r = 0; r < points.size(); ++r) {
        const Cell want{algo, env, points[r]};
        const CellSummary* found = nullptr;
        for (const CellSummary& s : summaries) {
          if (s.cell->key == want) found = &s;
        }
        if (found != nullptr && !found->scores.empty()) {
          responses[r] = found->scores;
          ++t.points_scored;
        } else {
          t.missing.push_back(cell_string(want));
          if (found != nullptr && found->cell->unfinished == 0 &&
              (found->cell->failed > 0 || found->excluded || found->no_score > 0)) {
            std::string why = found->excluded ? cell_exclusion_text(*found->excluded) : "";
            if (found->no_score > 0) {
              why += (why.empty() ? "" : ", ") + finished_without_episode_text(found->no_score);
            }
            for (const std::string& reason : found->cell->failure_reasons) {
              why += (why.empty() ? "" : ", ") + reason;
            }
            t.failed.push_back(cell_string(want) + " (" + why + ")");
          }
        }
      }
      if (t.missing.empty()) {
        for (const std::vector<double>& y : responses) t.point_means.push_back(stats::mean_of(y));
        t.effects = stats::estimate_effects(a.design.design, responses, confidence);
        t.given_clip = clip_halves(a.design, responses, confidence);
      }
      a.tasks.push_back(std::move(t));
    }
  }
  return a;
}

std::vector<doc::Block> attribution_section(const AttributionAnalysis& a) {
  const StudyDesign& d = a.design;
  doc::Section s{.title = section_heading_text(SectionHeading::attribution), .id = "attribution"};
  const auto append = [](std::vector<doc::Block>& to, std::vector<doc::Block> blocks) {
    for (doc::Block& b : blocks) to.push_back(std::move(b));
  };
  s.blocks.push_back(doc::Paragraph{intro(a)});
  s.blocks.push_back(doc::Paragraph{design_summary(d), "attribution-design"});
  s.blocks.push_back(doc_table(factors_table(d)));
  append(s.blocks, alias_blocks(d));
  for (const AttributionTask& t : a.tasks) {
    const std::string tag = t.algo + "-" + t.env;
    doc::Section task{.title = attribution_task_heading_text(algo_display_name(t.algo), t.env),
                      .level = 3};
    if (!t.effects) {
      append(task.blocks, missing_blocks(t, d.design.runs()));
      s.blocks.push_back(std::move(task));
      continue;
    }
    const stats::FactorialEffects& fx = *t.effects;
    if (const std::string clip = clip_sentence(d, fx); !clip.empty()) {
      task.blocks.push_back(doc::Paragraph{clip, "", "clip"});
    }
    append(task.blocks, distinguishable_blocks(d, fx));
    append(task.blocks, method_blocks(fx, ""));
    task.blocks.push_back(doc::Paragraph{main_effects_lead_text()});
    task.blocks.push_back(doc_table(main_effects_table(d, fx, "main-effects-" + tag)));
    task.blocks.push_back(doc::Paragraph{all_effects_lead_text()});
    task.blocks.push_back(doc_table(effects_table(d, fx, "effects-" + tag)));
    if (!t.given_clip.empty()) {
      append(task.blocks, clip_halves_design_blocks(d, t));
      task.blocks.push_back(doc_table(clip_halves_table(d, t, "clip-halves-" + tag)));
      for (const ClipHalf& h : t.given_clip) {
        append(task.blocks, clip_halves_verdict_blocks(d, h));
        append(task.blocks, method_blocks(h.effects, half_method_lead_text(clip_level_text(d, h))));
      }
    }
    const std::vector<InteractionRead> reads = interaction_reads(d, t);
    if (!reads.empty()) {
      doc::append_lead_and_list(task.blocks, interaction_means_lines(d), "");
      task.blocks.push_back(
          doc_table(interaction_means_table(d, t, reads, "interaction-means-" + tag)));
      append(task.blocks, clip_on_interactions_blocks(d, t, reads));
      append(task.blocks, inert_interactions_blocks(d, t, reads));
    }
    task.blocks.push_back(doc::Paragraph{
        doc::Text(figures_lead_text()) +
        doc::link(halfnormal_link_text(),
                  "figures/" + attribution_figure_id("halfnormal", t.algo, t.env) + ".svg") +
        doc::Text(", ") +
        doc::link(pareto_link_text(),
                  "figures/" + attribution_figure_id("pareto", t.algo, t.env) + ".svg") +
        doc::Text(figures_end_text())});
    s.blocks.push_back(std::move(task));
  }
  s.blocks.push_back(doc::Details{design_matrix_summary_text(), {doc_table(matrix_table(d))}});
  return {std::move(s)};
}

std::string render_attribution_csv(const AttributionAnalysis& a) {
  return render_csv(attribution_effects_table(a));
}

}  // namespace codelevel::report
