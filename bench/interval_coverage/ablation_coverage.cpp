#include "bench/interval_coverage/ablation_coverage.h"

#include "bench/interval_coverage/score_labels.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "report/ablation_claims.h"
#include "report/ablation_factorial.h"
#include "report/ablation_tasks.h"
#include "report/report_declaration.h"
#include "results/study.h"
#include "stats/bootstrap.h"
#include "stats/contrast_ci.h"
#include "stats/multiple_testing.h"

namespace codelevel::bench {

namespace {

namespace st = codelevel::stats;
namespace rp = codelevel::report;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Whether two grid texts name the same value (numbers compared as numbers: "1e-5" = "1e-05").
bool same_value(const std::string& a, const std::string& b) {
  if (a == b) return true;
  try {
    std::size_t ia = 0, ib = 0;
    const double x = std::stod(a, &ia), y = std::stod(b, &ib);
    return ia == a.size() && ib == b.size() && x == y;
  } catch (const std::exception&) {
    return false;
  }
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// One task's grid with each cell's combination (bit t set: toggle t on) and lr index.
struct Grid {
  std::vector<unsigned> mask;                   // per cell
  std::vector<std::size_t> lr;                  // per cell
  std::vector<std::vector<std::size_t>> combo;  // per mask: its cells, by lr index
  std::size_t toggles = 0;
  // The cell of `mask` at lr index `lr`.
  std::size_t at(unsigned m, std::size_t l) const {
    for (std::size_t i : combo[m]) {
      if (lr[i] == l) return i;
    }
    throw InputError("ablation coverage: the grid lacks a cell");
  }
};

// Per cell of `g`, its mean; per combination, the cell with the highest mean (ties: lower lr).
std::vector<std::size_t> best_cells(const Grid& g, const std::vector<double>& means) {
  std::vector<std::size_t> best;
  for (const auto& cells : g.combo) {
    std::size_t b = cells.front();
    for (std::size_t i : cells) {
      if (means[i] > means[b] || (means[i] == means[b] && g.lr[i] < g.lr[b])) b = i;
    }
    best.push_back(b);
  }
  return best;
}

std::vector<double> cell_means(const st::Strata& x) {
  std::vector<double> m;
  for (const auto& v : x) m.push_back(mean(v));
  return m;
}

// The agent-weighted effect of toggle t among the best-lr cells `best`.
double effect(const Grid& g, const st::Strata& x, const std::vector<std::size_t>& best,
              std::size_t t) {
  std::array<double, 2> sum{0.0, 0.0};
  std::array<double, 2> n{0.0, 0.0};
  for (std::size_t i : best) {
    const std::size_t side = (g.mask[i] >> t) & 1u;
    for (double v : x[i]) sum[side] += v;
    n[side] += static_cast<double>(x[i].size());
  }
  return sum[1] / n[1] - sum[0] / n[0];
}

// An estimate with its standard error and degrees of freedom (a t-based candidate).
struct TEstimate {
  double value = kNaN, se = kNaN, df = kNaN;
  // Two-sided p of value = 0.
  double p() const {
    if (!(se > 0.0)) return 1.0;
    const boost::math::students_t t(df);
    return 2.0 * boost::math::cdf(boost::math::complement(t, std::abs(value) / se));
  }
  // The interval at `confidence`.
  st::Interval interval(double confidence) const {
    if (!(se > 0.0)) return {value, value};
    const double q = boost::math::quantile(boost::math::students_t(df), 0.5 + 0.5 * confidence);
    return {value - q * se, value + q * se};
  }
};

// Fixed effects: the effect with se from the within-cell sd pooled over every cell.
TEstimate fixed_effects(const Grid& g, const st::Strata& x, const std::vector<double>& means,
                        const std::vector<std::size_t>& best, std::size_t t) {
  double ss = 0.0, n = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (double v : x[i]) ss += (v - means[i]) * (v - means[i]);
    n += static_cast<double>(x[i].size());
  }
  const double df = n - static_cast<double>(x.size());
  std::array<double, 2> side_n{0.0, 0.0};
  for (std::size_t i : best) side_n[(g.mask[i] >> t) & 1u] += static_cast<double>(x[i].size());
  TEstimate e;
  e.value = effect(g, x, best, t);
  e.se = std::sqrt(ss / df * (1.0 / side_n[0] + 1.0 / side_n[1]));
  e.df = df;
  return e;
}

// Paired: the mean over the pairs (on combination, the same with t off) of the difference of
// their best-lr means, with the pairs' sd.
TEstimate paired(const Grid& g, const std::vector<double>& means,
                 const std::vector<std::size_t>& best, std::size_t t) {
  std::vector<double> d;
  for (unsigned m = 0; m < g.combo.size(); ++m) {
    if (((m >> t) & 1u) == 0) continue;
    d.push_back(means[best[m]] - means[best[m ^ (1u << t)]]);
  }
  const double k = static_cast<double>(d.size()), dm = mean(d);
  double ss = 0.0;
  for (double v : d) ss += (v - dm) * (v - dm);
  TEstimate e;
  e.value = dm;
  e.se = std::sqrt(ss / (k - 1.0) / k);
  e.df = k - 1.0;
  return e;
}

bool excludes_zero(const st::Interval& i) { return i.lo > 0.0 || i.hi < 0.0; }

// Holm over the family: the tested claims' p first (in toggle order), then `untested` claims at
// p = 1; returns the adjusted p of the tested ones.
std::vector<double> holm(std::vector<double> p, std::size_t untested) {
  const std::size_t k = p.size();
  p.resize(k + untested, 1.0);
  std::vector<double> a = st::holm_adjusted(p);
  a.resize(k);
  return a;
}

// One contrast of the factorial view (report/ablation_factorial.h) with its kind and name.
struct NamedContrast {
  std::string kind;                // "main effect", "simple effect" or "interaction"
  std::string name;                // "o", "o at q=v" or "o x q"
  bool involves = false;           // its truth is 0 under the null of the toggle asked for
  rp::FactorialEstimate estimate;  // value and interval
};

// Every contrast of `f` in a fixed order: main effects, simple effects, interactions; `involves`
// set for those that toggle t's null makes 0 (its main effect, its simple effects within the other
// toggles, its interactions).
std::vector<NamedContrast> contrasts_of(const rp::AblationFactorial& f, std::size_t t) {
  std::vector<NamedContrast> out;
  for (std::size_t o = 0; o < f.effects.size(); ++o) {
    out.push_back({"main effect", f.toggles[o].key, o == t, f.effects[o].main});
  }
  for (std::size_t o = 0; o < f.effects.size(); ++o) {
    for (const rp::SimpleEffects& s : f.effects[o].simple) {
      const rp::AblationToggle& q = f.toggles[s.within];
      out.push_back({"simple effect", fmt::format("{} at {}={}", f.toggles[o].key, q.key, q.on),
                     o == t, s.at_on});
      out.push_back({"simple effect", fmt::format("{} at {}={}", f.toggles[o].key, q.key, q.off),
                     o == t, s.at_off});
    }
  }
  for (const rp::FactorialInteraction& x : f.interactions) {
    out.push_back({"interaction", f.toggles[x.a].key + " x " + f.toggles[x.b].key,
                   x.a == t || x.b == t, x.estimate});
  }
  return out;
}

// The shipped task: its cells with scores, in grid order, and their grid.
struct ShippedTask {
  std::string env;
  std::vector<rp::AblationCell> cells;
  Grid grid;
};

}  // namespace

void simulate_ablation(const AblationCoverageOptions& o, Tallies& tallies) {
  const results::Study study = results::load_study(o.study_file);
  const rp::ReportDeclaration decl = rp::report_declaration(study);
  const auto fig = std::find_if(decl.figures.begin(), decl.figures.end(),
                                [](const auto& f) { return f.kind == rp::FigureKind::ablation; });
  if (fig == decl.figures.end()) throw InputError(o.study_file + ": no ablation figure");
  const std::vector<rp::AblationToggle> toggles = rp::ablation_toggles(study, *fig);
  std::vector<std::string> lrs;
  std::size_t expected = 1;
  for (const auto& g : study.grid) {
    expected *= g.values.size();
    if (g.key == fig->lr_axis) lrs = g.values;
  }
  // The shipped scores, per task and cell label.
  std::map<std::string, std::map<std::string, std::vector<double>>> rows;
  for_each_score_row(o.scores, [&](const std::vector<std::string>& f) {
    if (f[4] == o.score) rows[f[1]][f[0]].push_back(std::stod(f[5]));
  });
  std::vector<ShippedTask> shipped;
  std::size_t untested_tasks = 0;
  for (const std::string& env : study.envs) {
    ShippedTask t{env, {}, {}};
    t.grid.toggles = toggles.size();
    t.grid.combo.resize(std::size_t{1} << toggles.size());
    for (const auto& [label, scores] : rows[env]) {
      const auto values = codelevel::bench::label_values(label);
      rp::AblationCell c;
      unsigned mask = 0;
      for (std::size_t k = 0; k < toggles.size(); ++k) {
        const auto it = values.find(toggles[k].key);
        if (it == values.end()) throw InputError("no " + toggles[k].key + " in " + label);
        c.toggles[toggles[k].key] =
            same_value(it->second, toggles[k].on) ? toggles[k].on : toggles[k].off;
        mask |= same_value(it->second, toggles[k].on) ? (1u << k) : 0u;
      }
      const auto lr = values.find(fig->lr_axis);
      if (lr == values.end()) throw InputError("no " + fig->lr_axis + " in " + label);
      c.lr_index = static_cast<std::size_t>(
          std::find_if(lrs.begin(), lrs.end(),
                       [&](const std::string& v) { return same_value(v, lr->second); }) -
          lrs.begin());
      if (c.lr_index == lrs.size()) throw InputError("no grid lr for " + label);
      c.scores = scores;
      t.grid.mask.push_back(mask);
      t.grid.lr.push_back(c.lr_index);
      t.grid.combo[mask].push_back(t.cells.size());
      t.cells.push_back(std::move(c));
    }
    const bool ready = t.cells.size() == expected &&
                       std::all_of(t.cells.begin(), t.cells.end(),
                                   [](const auto& c) { return c.scores.size() >= 2; });
    if (ready) {
      shipped.push_back(std::move(t));
    } else {
      ++untested_tasks;
    }
  }
  const std::size_t untested = untested_tasks * toggles.size();
  const std::vector<std::string> pool_names = {"pooled", "per combination"};
  for (const ShippedTask& task : shipped) {
    const Grid& g = task.grid;
    const std::size_t cells = task.cells.size();
    std::vector<double> mu;
    for (const auto& c : task.cells) mu.push_back(mean(c.scores));
    // Residual pools: pooled[0] every cell's, pools by combination.
    std::vector<double> all_resid;
    std::vector<std::vector<double>> combo_resid(g.combo.size());
    for (std::size_t i = 0; i < cells; ++i) {
      const auto& s = task.cells[i].scores;
      const double scale = std::sqrt(static_cast<double>(s.size()) / (s.size() - 1.0));
      for (double v : s) {
        all_resid.push_back((v - mu[i]) * scale);
        combo_resid[g.mask[i]].push_back((v - mu[i]) * scale);
      }
    }
    for (std::size_t pool = 0; pool < pool_names.size(); ++pool) {
      const auto resid_of = [&](std::size_t i) -> const std::vector<double>& {
        return pool == 0 ? all_resid : combo_resid[g.mask[i]];
      };
      for (int n : o.agents) {
        const std::string label = fmt::format("ablation, {} residuals, n={}", pool_names[pool], n);
        // truth_kind 0: the shipped means; 1 + t: the null of toggle t.
        for (std::size_t truth_kind = 0; truth_kind <= toggles.size(); ++truth_kind) {
          std::vector<double> m = mu;
          if (truth_kind > 0) {
            const std::size_t t = truth_kind - 1;
            for (std::size_t i = 0; i < cells; ++i) {
              const std::size_t j = g.at(g.mask[i] ^ (1u << t), g.lr[i]);
              m[i] = 0.5 * (mu[i] + mu[j]);
            }
          }
          st::Strata truth_strata;
          for (double v : m) truth_strata.push_back({v});
          const std::vector<std::size_t> true_best = best_cells(g, m);
          std::vector<double> theta;
          for (std::size_t t = 0; t < toggles.size(); ++t) {
            theta.push_back(truth_kind == 0 ? effect(g, truth_strata, true_best, t) : 0.0);
          }
          // The factorial view's true contrasts: the view of the true means (two equal agents
          // per cell, so the best lr is chosen on the true means).
          rp::AblationTask truth_task{task.env, task.cells, expected};
          for (std::size_t i = 0; i < cells; ++i) truth_task.cells[i].scores = {m[i], m[i]};
          const std::vector<NamedContrast> true_contrasts =
              contrasts_of(rp::ablation_factorials({truth_task}, toggles, o.confidence).at(0),
                           truth_kind == 0 ? toggles.size() : truth_kind - 1);
          std::vector<int> fx_hits(true_contrasts.size(), 0);
          std::vector<double> fx_width(true_contrasts.size(), 0.0);
          const std::string seed_key =
              fmt::format("ablation/{}/{}/{}/{}", task.env, pool, n, truth_kind);
          struct Counts {
            int holds = 0, fe_holds = 0, pair_holds = 0;
            int report_hit = 0, report_agree = 0, boot_hit = 0, boot_agree = 0;
            int welch_hit = 0, fe_hit = 0, pair_hit = 0;
            double report_width = 0, boot_width = 0, welch_width = 0, fe_width = 0, pair_width = 0,
                   level = 0, bias = 0;
          };
          std::vector<Counts> counts(toggles.size());
          for (int d = 0; d < o.datasets; ++d) {
            const std::uint64_t ds_seed = derive_seed(o.seed, seed_key + "/" + std::to_string(d));
            Rng rng(ds_seed);
            st::Strata x(cells);
            for (std::size_t i = 0; i < cells; ++i) {
              const std::vector<double>& r = resid_of(i);
              for (int a = 0; a < n; ++a) x[i].push_back(m[i] + r[rng.below(r.size())]);
            }
            std::vector<rp::AblationTask> family;
            for (const std::string& env : study.envs) {
              rp::AblationTask t{env, {}, expected};
              if (env == task.env) {
                t.cells = task.cells;
                for (std::size_t i = 0; i < cells; ++i) t.cells[i].scores = x[i];
              }
              family.push_back(std::move(t));
            }
            const std::vector<rp::AblationClaim> claims = rp::ablation_claims(family, toggles);
            const auto own = std::find_if(family.begin(), family.end(),
                                          [&](const auto& t) { return t.env == task.env; });
            const std::vector<NamedContrast> fx =
                contrasts_of(rp::ablation_factorials({*own}, toggles, o.confidence).at(0),
                             truth_kind == 0 ? toggles.size() : truth_kind - 1);
            for (std::size_t c = 0; c < fx.size(); ++c) {
              const double th = true_contrasts[c].estimate.value;
              const st::Interval& ci = fx[c].estimate.ci;
              fx_hits[c] += ci.lo <= th && th <= ci.hi ? 1 : 0;
              fx_width[c] += ci.hi - ci.lo;
            }
            const std::vector<double> means = cell_means(x);
            const std::vector<std::size_t> best = best_cells(g, means);
            std::vector<TEstimate> fe, pr;
            std::vector<double> fe_p, pr_p;
            for (std::size_t t = 0; t < toggles.size(); ++t) {
              fe.push_back(fixed_effects(g, x, means, best, t));
              pr.push_back(paired(g, means, best, t));
              fe_p.push_back(fe.back().p());
              pr_p.push_back(pr.back().p());
            }
            const std::vector<double> fe_holm = holm(fe_p, untested);
            const std::vector<double> pr_holm = holm(pr_p, untested);
            for (std::size_t t = 0; t < toggles.size(); ++t) {
              const auto c = std::find_if(claims.begin(), claims.end(), [&](const auto& a) {
                return a.env == task.env && a.toggle.key == toggles[t].key;
              });
              Counts& k = counts[t];
              const bool holds = c->outcome == rp::AblationOutcome::holds;
              const double th = theta[t];
              k.holds += holds ? 1 : 0;
              k.fe_holds += fe_holm[t] < rp::kAblationClaimAlpha ? 1 : 0;
              k.pair_holds += pr_holm[t] < rp::kAblationClaimAlpha ? 1 : 0;
              k.report_hit += c->ci.lo <= th && th <= c->ci.hi ? 1 : 0;
              k.report_agree += excludes_zero(c->ci) == holds ? 1 : 0;
              k.report_width += c->ci.hi - c->ci.lo;
              k.level += c->ci_confidence;
              k.bias += c->effect - th;
              if (truth_kind > 0) continue;
              std::array<std::vector<double>, 2> sides;
              for (std::size_t i : best) {
                auto& side = sides[(g.mask[i] >> t) & 1u];
                side.insert(side.end(), x[i].begin(), x[i].end());
              }
              const st::ContrastCi w = st::welch_contrast_ci(sides[1], sides[0], o.confidence);
              k.welch_hit += w.lo <= th && th <= w.hi ? 1 : 0;
              k.welch_width += w.hi - w.lo;
              const st::Interval fi = fe[t].interval(o.confidence);
              k.fe_hit += fi.lo <= th && th <= fi.hi ? 1 : 0;
              k.fe_width += fi.hi - fi.lo;
              const st::Interval pi = pr[t].interval(o.confidence);
              k.pair_hit += pi.lo <= th && th <= pi.hi ? 1 : 0;
              k.pair_width += pi.hi - pi.lo;
              st::BootstrapParams b{o.resamples, o.confidence,
                                    derive_seed(ds_seed, "boot/" + toggles[t].key),
                                    st::CiMethod::percentile};
              const st::StatCi boot = st::stratified_bootstrap_ci(
                  x,
                  [&](const st::Strata& s) {
                    return effect(g, s, best_cells(g, cell_means(s)), t);
                  },
                  b);
              k.boot_hit += boot.lo <= th && th <= boot.hi ? 1 : 0;
              k.boot_agree += excludes_zero({boot.lo, boot.hi}) == holds ? 1 : 0;
              k.boot_width += boot.hi - boot.lo;
            }
          }
          if (truth_kind == 0) {
            for (std::size_t c = 0; c < true_contrasts.size(); ++c) {
              const NamedContrast& tc = true_contrasts[c];
              Tally& r =
                  tallies.at("Figure 1 factorial view, " + tc.kind + " (fixed-effects t, report)",
                             label, tc.name + " " + task.env, tc.estimate.value);
              r.hits = fx_hits[c];
              r.total = o.datasets;
              r.width_sum = fx_width[c];
              r.note = "unadjusted, at the nominal level; truth: the shipped means";
            }
          } else {
            // Under toggle t's null: every contrast its null makes 0, pooled per kind.
            std::map<std::string, std::array<double, 3>> pooled;  // hits, intervals, width
            for (std::size_t c = 0; c < true_contrasts.size(); ++c) {
              if (!true_contrasts[c].involves) continue;
              auto& p = pooled[true_contrasts[c].kind];
              p[0] += fx_hits[c];
              p[1] += o.datasets;
              p[2] += fx_width[c];
            }
            for (const auto& [kind, p] : pooled) {
              Tally& r = tallies.at("Figure 1 factorial view at the toggle's null, " + kind, label,
                                    toggles[truth_kind - 1].key + " " + task.env, 0.0);
              r.hits = static_cast<int>(p[0]);
              r.total = static_cast<int>(p[1]);
              r.width_sum = p[2];
              r.datasets = o.datasets;
              r.note = fmt::format("the {} contrasts the null makes 0, pooled",
                                   static_cast<int>(p[1]) / o.datasets);
            }
          }
          for (std::size_t t = 0; t < toggles.size(); ++t) {
            const Counts& k = counts[t];
            const std::string target = toggles[t].key + " " + task.env;
            const double sets = static_cast<double>(o.datasets);
            const auto row = [&](const std::string& kind, int hits, double width,
                                 const std::string& note) {
              Tally& r = tallies.at(kind, label, target, theta[t]);
              r.hits = hits;
              r.total = o.datasets;
              r.width_sum = width;
              r.note = note;
            };
            if (truth_kind == 0) {
              row("Figure 1 claim interval, Welch at its Holm step (report)", k.report_hit,
                  k.report_width,
                  fmt::format("mean level {:.4f}; agrees with the verdict {:.3f}; mean bias of "
                              "the estimate {:+.0f}",
                              k.level / sets, k.report_agree / sets, k.bias / sets));
              row("Figure 1 claim interval, percentile bootstrap (shipped before)", k.boot_hit,
                  k.boot_width, fmt::format("agrees with the verdict {:.3f}", k.boot_agree / sets));
              row("Figure 1 claim interval, Welch on the best-lr agents", k.welch_hit,
                  k.welch_width, "at the nominal level");
              row("Figure 1 claim interval, fixed-effects t (pooled within-cell sd)", k.fe_hit,
                  k.fe_width, "at the nominal level");
              row("Figure 1 claim interval, paired t (8 combination pairs)", k.pair_hit,
                  k.pair_width, "at the nominal level");
              row("Figure 1 claim holds, Welch/Holm (registered)", k.holds, 0.0,
                  "rate the claim holds at the shipped means (power)");
              row("Figure 1 claim holds, fixed-effects t/Holm", k.fe_holds, 0.0,
                  "rate the claim holds at the shipped means (power)");
              row("Figure 1 claim holds, paired t/Holm", k.pair_holds, 0.0,
                  "rate the claim holds at the shipped means (power)");
            } else if (truth_kind == t + 1) {
              row("Figure 1 false claim, Welch/Holm (registered)", k.holds, 0.0,
                  fmt::format("the toggle's null; report interval agrees {:.3f}",
                              k.report_agree / sets));
              row("Figure 1 false claim, fixed-effects t/Holm", k.fe_holds, 0.0,
                  "the toggle's null");
              row("Figure 1 false claim, paired t/Holm", k.pair_holds, 0.0, "the toggle's null");
            }
          }
        }
      }
    }
  }
}

}  // namespace codelevel::bench
