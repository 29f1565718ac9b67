#include "bench/interval_coverage/attribution_coverage.h"

#include "bench/interval_coverage/score_labels.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "stats/data_file.h"
#include "stats/factorial_effects.h"
#include "stats/fractional_factorial.h"

namespace codelevel::bench {

namespace {

namespace st = codelevel::stats;

// Whether the label text `v` names the TOML level `level` (numbers compared as numbers).
bool same_level(const std::string& v, const toml::node& level) {
  if (const auto b = level.value_exact<bool>()) return v == (*b ? "true" : "false");
  if (const auto s = level.value_exact<std::string>()) return v == *s;
  if (const auto d = level.value<double>()) {
    try {
      return std::stod(v) == *d;
    } catch (const std::exception&) {
      return false;
    }
  }
  return false;
}

}  // namespace

void simulate_attribution(const AttributionCoverageOptions& o, Tallies& tallies) {
  const std::string label = "attribution study";
  const toml::table study = st::data_file::parse(label, o.study_file);
  const toml::table& design_t = st::data_file::need_table(label, study, "design", "");
  const std::vector<std::string> generators =
      st::data_file::need_strings(label, design_t, "generators");
  const toml::array* factors = design_t["factor"].as_array();
  if (!factors) throw InputError(o.study_file + ": no [[design.factor]]");
  std::vector<std::string> keys;
  std::vector<const toml::node*> high;
  for (const toml::node& f : *factors) {
    const toml::table& t = *f.as_table();
    keys.push_back(t["key"].value_or(std::string()));
    const toml::array* levels = t["levels"].as_array();
    if (!levels || levels->size() != 2)
      throw InputError(o.study_file + ": a factor needs 2 levels");
    high.push_back(levels->get(1));
  }
  const st::FractionalFactorial design =
      st::design_from_generators(static_cast<int>(keys.size()), generators);
  // Per task, per design run: the agents' scores.
  std::map<std::string, std::vector<std::vector<double>>> responses;
  for_each_score_row(o.scores, [&](const std::vector<std::string>& f) {
    if (f[4] != o.score) return;
    const auto values = codelevel::bench::label_values(f[0]);
    int run = -1;
    for (int r = 0; r < design.runs() && run < 0; ++r) {
      bool match = true;
      for (std::size_t k = 0; k < keys.size() && match; ++k) {
        const auto it = values.find(keys[k]);
        if (it == values.end()) throw InputError("no " + keys[k] + " in " + f[0]);
        match = same_level(it->second, *high[k]) == (design.level(r, static_cast<int>(k)) > 0);
      }
      if (match) run = r;
    }
    if (run < 0) throw InputError("no design point for " + f[0]);
    auto& task = responses[f[1]];
    task.resize(static_cast<std::size_t>(design.runs()));
    task[static_cast<std::size_t>(run)].push_back(std::stod(f[5]));
  });
  for (const auto& [task, y] : responses) {
    const st::FactorialEffects fx = st::estimate_effects(design, y, o.confidence);
    const std::size_t n = y.size();
    std::vector<double> mu(n, 0.0), resid(n);
    double grand = 0.0;
    for (const auto& v : y) grand += v.front();
    grand /= static_cast<double>(n);
    std::map<st::EffectWord, double> truth;       // contrast -> true effect
    std::map<st::EffectWord, std::string> names;  // contrast -> its effect's letters
    for (const st::EffectEstimate& e : fx.effects) {
      truth[e.alias.contrast] = e.estimate;
      names[e.alias.contrast] = st::word_letters(e.alias.effects.front());
    }
    for (std::size_t r = 0; r < n; ++r) {
      mu[r] = grand;
      for (const auto& [word, est] : truth) {
        mu[r] += 0.5 * est * design.sign(static_cast<int>(r), word);
      }
      resid[r] = y[r].front() - mu[r];
    }
    const double p = 1.0 + static_cast<double>(truth.size());
    const double scale = std::sqrt(static_cast<double>(n) / (static_cast<double>(n) - p));
    for (double& e : resid) e *= scale;
    std::map<st::EffectWord, int> hits;
    int all = 0, hits_total = 0, total = 0;
    double width = 0.0;
    for (int d = 0; d < o.datasets; ++d) {
      Rng rng(derive_seed(o.seed, "attribution/" + task + "/" + std::to_string(d)));
      std::vector<std::vector<double>> ys(n);
      for (std::size_t r = 0; r < n; ++r) {
        ys[r] = {mu[r] + resid[static_cast<std::size_t>(rng.below(n))]};
      }
      const st::FactorialEffects s = st::estimate_effects(design, ys, o.confidence);
      bool every = true;
      for (const st::EffectEstimate& e : s.effects) {
        const double t = truth.at(e.alias.contrast);
        const bool hit = e.lo <= t && t <= e.hi;
        hits[e.alias.contrast] += hit ? 1 : 0;
        hits_total += hit ? 1 : 0;
        ++total;
        width += e.hi - e.lo;
        every = every && std::abs(e.estimate - t) <= s.simultaneous_margin;
      }
      all += every ? 1 : 0;
    }
    const auto lowest = std::min_element(
        hits.begin(), hits.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    Tally& pw = tallies.at("attribution effect CI (t, pooled higher-order contrasts)",
                           "attribution", task, NAN);
    pw.hits = hits_total;
    pw.total = total;
    pw.datasets = o.datasets;
    pw.width_sum = width;
    pw.note = fmt::format(
        "{} effects (main + 2FI), residual bootstrap, df {:g}; lowest {:.3f} ({})", truth.size(),
        fx.df, static_cast<double>(lowest->second) / o.datasets, names.at(lowest->first));
    Tally& si =
        tallies.at("attribution effects, simultaneous (Sidak) margin", "attribution", task, NAN);
    si.hits = all;
    si.total = o.datasets;
    si.note = fmt::format("every one of {} effects within the margin", truth.size());
  }
}

}  // namespace codelevel::bench
