#include "bench/interval_coverage/verdict_error_rates.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>

#include "common/rng.h"
#include "report/metric_comparison.h"
#include "report/paper_comparison.h"
#include "report/verdict.h"
#include "stats/aai_acli.h"
#include "stats/bootstrap.h"
#include "stats/max_abs_contrast_ci.h"
#include "stats/paper_reference.h"
#include "stats/power.h"

namespace codelevel::bench {

namespace {

namespace st = codelevel::stats;

const std::array<std::string, 3> kTasks = {"Walker2d-v2", "Hopper-v2", "Humanoid-v2"};
const std::array<std::string, 5> kAlgos = {"ppo", "ppo-m", "trpo", "trpo-plus", "ppo-noclip"};

std::vector<double> redraw(const std::vector<double>& v, std::size_t n, Rng& rng) {
  std::vector<double> out(n);
  for (double& x : out) x = v[static_cast<std::size_t>(rng.below(v.size()))];
  return out;
}

st::MeanCi mean_ci(const std::vector<double>& v, const VerdictOptions& o, std::uint64_t seed) {
  st::BootstrapParams p;
  p.resamples = o.resamples;
  p.confidence = o.confidence;
  p.seed = seed;
  return st::bootstrap_mean_ci(v, p);
}

std::vector<double> shifted(std::vector<double> v, double by) {
  for (double& x : v) x += by;
  return v;
}

// The four cells of a task in AAI/ACLI order, with cell `k` shifted by `s` (score units).
std::array<std::vector<double>, 4> ablation_cells(const ScoresByCell& d, const std::string& task,
                                                  int k = -1, double s = 0.0) {
  std::array<std::vector<double>, 4> c = {d.at("ppo").at(task), d.at("ppo-m").at(task),
                                          d.at("trpo").at(task), d.at("trpo-plus").at(task)};
  if (k >= 0) c[static_cast<std::size_t>(k)] = shifted(c[static_cast<std::size_t>(k)], s);
  return c;
}

st::CellMeans means_of(const std::array<std::vector<double>, 4>& c) {
  return st::cell_means(st::CellSamples{c[0], c[1], c[2], c[3]});
}

// The (cell, shift) of smallest |shift| with ACLI = AAI in the shifted cells' means (bisection
// over shifts within +-2 |ACLI - AAI| per cell), or nullopt.
std::optional<std::pair<int, double>> equalising_shift(const ScoresByCell& d,
                                                       const std::string& task) {
  const auto gap = [&](int k, double s) {
    const st::CellMeans m = means_of(ablation_cells(d, task, k, s));
    return st::acli(m) - st::aai(m);
  };
  const double g0 = gap(-1, 0.0);
  const double range = 2.0 * std::abs(g0) + 1.0;
  std::optional<std::pair<int, double>> best;
  for (int k = 0; k < 4; ++k) {
    for (const double dir : {-1.0, 1.0}) {
      // Scan outwards for a sign change, then bisect.
      constexpr int kSteps = 400;
      double prev_s = 0.0, prev_g = g0;
      for (int i = 1; i <= kSteps; ++i) {
        const double s = dir * range * i / kSteps;
        const double g = gap(k, s);
        if ((prev_g > 0) != (g > 0)) {
          double a = prev_s, b = s;
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (a + b);
            ((gap(k, mid) > 0) == (prev_g > 0) ? a : b) = mid;
          }
          const double root = 0.5 * (a + b);
          if (!best || std::abs(root) < std::abs(best->second)) best = {{k, root}};
          break;
        }
        prev_s = s;
        prev_g = g;
      }
    }
  }
  return best;
}

// The true differences at which the metric rules' power is measured (score units): 432 is
// Table 2's observed ACLI Walker2d-v2 gap (ours 125, the paper's 557).
constexpr std::array<double, 3> kGaps = {100.0, 200.0, 432.0};

// The index of algorithm `algo` in ablation_cells' order.
std::size_t cell_index(const std::string& algo) {
  if (algo == "ppo") return 0;
  if (algo == "ppo-m") return 1;
  if (algo == "trpo") return 2;
  return 3;
}

// The per-cell shifts (score units) that make metric `metric` of the cell means `m` larger by
// `gap`: the first cell of its larger contrast a - b moved away from b by `gap`, so that this
// contrast, still the larger, grows by exactly `gap`.
std::array<double, 4> widening_shifts(const std::string& metric, const st::CellMeans& m,
                                      double gap) {
  const std::array<double, 4> v = {m.ppo, m.ppo_m, m.trpo, m.trpo_plus};
  const auto contrasts = report::metric_contrasts(metric);
  const auto size = [&](int i) {
    return v[cell_index(contrasts[i].first)] - v[cell_index(contrasts[i].second)];
  };
  const int k = std::abs(size(1)) > std::abs(size(0)) ? 1 : 0;
  std::array<double, 4> s{};
  s[cell_index(contrasts[k].first)] = size(k) < 0.0 ? -gap : gap;
  return s;
}

// The per-cell shifts that move every cell mean to their grand mean: every contrast 0, so AAI
// and ACLI are 0 on both sides (the null where the absolute values matter most).
std::array<double, 4> centring_shifts(const st::CellMeans& m) {
  const std::array<double, 4> v = {m.ppo, m.ppo_m, m.trpo, m.trpo_plus};
  const double grand = (v[0] + v[1] + v[2] + v[3]) / 4.0;
  std::array<double, 4> s{};
  for (std::size_t k = 0; k < 4; ++k) s[k] = grand - v[k];
  return s;
}

report::MetricArms metric_arms(const std::array<st::ArmSummary, 4>& a) {
  return {a[0], a[1], a[2], a[3]};
}

// The verdict of rule `pairs` (true: report::metric_vs_paper, the report's; false: the
// contrastwise rule before it) and its interval's width (score units).
std::pair<report::Verdict, double> metric_rule(bool pairs, const std::string& metric,
                                               const report::MetricArms& ours,
                                               const report::MetricArms& paper, double confidence) {
  if (pairs) {
    const report::MetricVsPaper t = report::metric_vs_paper(metric, ours, paper, confidence);
    return {report::metric_vs_paper_verdict(t), t.hi - t.lo};
  }
  const st::Interval t = report::metric_vs_paper_contrastwise(metric, ours, paper, confidence);
  return {report::difference_verdict(t.lo, t.hi), t.hi - t.lo};
}

const char* rule_name(bool pairs) {
  return pairs ? "pair projection (report)" : "contrastwise (before)";
}

// The note of every verdict row: its "coverage" column is the verdict's rate.
constexpr const char* kRateNote =
    "rate of the verdict (coverage column); stated: at most 1 - nominal";

// The note of every power row.
constexpr const char* kPowerNote =
    "rate of the right verdict (coverage column): the power at this true difference";

const char* const kCellNames[] = {"PPO", "PPO-M", "TRPO", "TRPO+"};

}  // namespace

void simulate_verdicts(const VerdictOptions& o, const std::string& study, const ScoresByCell& truth,
                       std::vector<std::string>& done, Tallies& tallies) {
  const auto has = [&](const std::string& a, const std::string& t) {
    const auto i = truth.find(a);
    return i != truth.end() && i->second.count(t) && i->second.at(t).size() >= 2;
  };
  const auto seen = [&](const std::string& key) {
    return std::find(done.begin(), done.end(), key) != done.end();
  };
  // Cells against the paper.
  for (const auto& algo : kAlgos) {
    for (const auto& task : kTasks) {
      const std::string key = algo + "/" + task;
      if (!has(algo, task) || seen(key)) continue;
      done.push_back(key);
      const std::vector<double>& v = truth.at(algo).at(task);
      const std::string name = algo + " " + task;
      const st::MeanCi shipped = mean_ci(v, o, derive_seed(o.seed, "shipped/" + name));
      Tally& unc = tallies.at("vs paper: ours higher or lower (false alarm), both sides redrawn",
                              study, name, NAN);
      Tally& cond = tallies.at("vs paper: ours higher or lower (false alarm), our shipped agents",
                               study, name, NAN);
      unc.note = cond.note = kRateNote;
      for (int r = 0; r < o.datasets; ++r) {
        const std::uint64_t seed =
            derive_seed(o.seed, study + "/verdict/" + name + "/" + std::to_string(r));
        Rng rng(seed);
        const std::vector<double> ours = redraw(v, v.size(), rng);
        const std::vector<double> theirs = redraw(v, static_cast<std::size_t>(o.paper_agents), rng);
        const st::MeanCi p = mean_ci(theirs, o, derive_seed(seed, "paper"));
        const st::MeanCi u = mean_ci(ours, o, derive_seed(seed, "ours"));
        st::PaperCell cell;
        cell.mean = std::round(p.mean);
        cell.ci_lo = std::round(p.lo);
        cell.ci_hi = std::round(p.hi);
        const auto alarm = [&](const st::MeanCi& c) {
          return report::compare_with_paper(c.mean, c.lo, c.hi, cell).verdict !=
                 report::Verdict::overlap;
        };
        unc.add_hit(alarm(u), u.hi - u.lo);
        cond.add_hit(alarm(shipped), shipped.hi - shipped.lo);
      }
    }
  }
  // AAI/ACLI against a paper value from its own simulated agents, and the claims under a null.
  const bool ablation = std::all_of(kAlgos.begin(), kAlgos.begin() + 4, [&](const auto& a) {
    return std::all_of(kTasks.begin(), kTasks.end(), [&](const auto& t) { return has(a, t); });
  });
  if (!ablation || seen("ablation")) return;
  done.push_back("ablation");
  st::PaperTable paper_table;
  paper_table.agents = ">= " + std::to_string(o.paper_agents);
  paper_table.confidence = o.confidence;
  st::MaxAbsContrastParams claim_p;
  claim_p.confidence = std::sqrt(o.confidence);
  for (const auto& task : kTasks) {
    const auto cells = ablation_cells(truth, task);
    // The AAI/ACLI rows: each rule's false "differs" rate under the paper drawn from our cells
    // and under every cell at one mean, and its power at true differences of +-kGaps.
    struct MetricRows {
      std::string metric;
      std::array<double, 4> centre{};
      std::array<std::array<double, 4>, kGaps.size()> widen{};
      // [rule]: 0 the pair projection, 1 the contrastwise rule; [gap] in kGaps order.
      std::array<Tally*, 2> false_alarm{}, at_zero{};
      std::array<std::array<Tally*, kGaps.size()>, 2> lower{}, higher{};
    };
    const st::CellMeans truth_means = means_of(cells);
    std::vector<MetricRows> metric_rows;
    for (const std::string metric : {"aai", "acli"}) {
      MetricRows m{.metric = metric, .centre = centring_shifts(truth_means)};
      const std::string name = report::metric_display_name(metric);
      for (std::size_t g = 0; g < kGaps.size(); ++g) {
        m.widen[g] = widening_shifts(metric, truth_means, kGaps[g]);
      }
      for (int r = 0; r < 2; ++r) {
        const char* rule = rule_name(r == 0);
        m.false_alarm[r] = &tallies.at(
            fmt::format("vs paper: {} differs (false alarm), {}", name, rule), study, task, 0.0);
        m.at_zero[r] = &tallies.at(
            fmt::format("vs paper: {} differs with every cell at one mean (false alarm), {}", name,
                        rule),
            study, task, 0.0);
        m.false_alarm[r]->note = m.at_zero[r]->note = kRateNote;
        for (std::size_t g = 0; g < kGaps.size(); ++g) {
          m.lower[r][g] = &tallies.at(
              fmt::format("vs paper: {} ours lower by {:g} (power), {}", name, kGaps[g], rule),
              study, task, -kGaps[g]);
          m.higher[r][g] = &tallies.at(
              fmt::format("vs paper: {} ours higher by {:g} (power), {}", name, kGaps[g], rule),
              study, task, kGaps[g]);
          m.lower[r][g]->note = m.higher[r][g]->note = kPowerNote;
        }
      }
      metric_rows.push_back(m);
    }
    // TRPO+ shifted to TRPO's mean: "TRPO+ > TRPO" is false with equality.
    const double to_trpo = st::mean_of(cells[2]) - st::mean_of(cells[3]);
    Tally& trpo_t =
        tallies.at("claim TRPO+ > TRPO holds under equal means (false)", study, task, 0.0);
    const auto eq = equalising_shift(truth, task);
    std::optional<std::reference_wrapper<Tally>> acli_null;
    if (eq) {
      acli_null = tallies.at(
          fmt::format("claim ACLI > AAI holds under ACLI = AAI (false; {} shifted {:+.0f})",
                      kCellNames[eq->first], eq->second),
          study, task, 0.0);
    }
    trpo_t.note = kRateNote;
    if (acli_null) acli_null->get().note = kRateNote;
    const auto eq_cells = eq ? ablation_cells(truth, task, eq->first, eq->second) : cells;
    for (int r = 0; r < o.datasets; ++r) {
      const std::uint64_t seed =
          derive_seed(o.seed, study + "/verdict/ablation/" + task + "/" + std::to_string(r));
      Rng rng(seed);
      std::array<std::vector<double>, 4> ours, theirs, null_c, null_eq;
      for (std::size_t k = 0; k < 4; ++k) {
        ours[k] = redraw(cells[k], cells[k].size(), rng);
        theirs[k] = redraw(cells[k], static_cast<std::size_t>(o.paper_agents), rng);
        null_eq[k] = redraw(eq_cells[k], eq_cells[k].size(), rng);
      }
      null_c = ours;
      null_c[3] = redraw(shifted(cells[3], to_trpo), cells[3].size(), rng);
      // The paper's side as the report reads it: each cell printed as its rounded mean and
      // 1000-sample bootstrap CI, its arm from that CI and the stated 80 agents. A cell whose
      // agents are shifted by s has its mean and percentile CI shifted by s (same resamples), so
      // every truth below is read from the same draws.
      std::array<st::MeanCi, 4> paper_ci;
      std::array<st::ArmSummary, 4> our_base;
      for (std::size_t k = 0; k < 4; ++k) {
        paper_ci[k] = mean_ci(theirs[k], o, derive_seed(seed, "paper/" + std::to_string(k)));
        our_base[k] = st::arm_from_sample(ours[k]);
      }
      const auto paper_at = [&](const std::array<double, 4>& s) {
        std::array<st::ArmSummary, 4> a;
        for (std::size_t k = 0; k < 4; ++k) {
          const st::PaperCell cell{std::round(paper_ci[k].mean + s[k]),
                                   std::round(paper_ci[k].lo + s[k]),
                                   std::round(paper_ci[k].hi + s[k])};
          a[k] = st::paper_cell_arm(paper_table, cell);
        }
        return metric_arms(a);
      };
      const auto ours_at = [&](const std::array<double, 4>& s) {
        std::array<st::ArmSummary, 4> a = our_base;
        for (std::size_t k = 0; k < 4; ++k) a[k].mean += s[k];
        return metric_arms(a);
      };
      const std::array<double, 4> none{};
      const report::MetricArms oa = ours_at(none), pa = paper_at(none);
      for (const MetricRows& m : metric_rows) {
        const report::MetricArms oz = ours_at(m.centre), pz = paper_at(m.centre);
        for (int rule = 0; rule < 2; ++rule) {
          const auto verdict = [&](const report::MetricArms& us, const report::MetricArms& them) {
            return metric_rule(rule == 0, m.metric, us, them, o.confidence);
          };
          const auto [v, w] = verdict(oa, pa);
          m.false_alarm[rule]->add_hit(v != report::Verdict::overlap, w);
          const auto [vz, wz] = verdict(oz, pz);
          m.at_zero[rule]->add_hit(vz != report::Verdict::overlap, wz);
          for (std::size_t g = 0; g < kGaps.size(); ++g) {
            const auto [vl, wl] = verdict(oa, paper_at(m.widen[g]));
            m.lower[rule][g]->add_hit(vl == report::Verdict::lower, wl);
            const auto [vh, wh] = verdict(ours_at(m.widen[g]), pa);
            m.higher[rule][g]->add_hit(vh == report::Verdict::higher, wh);
          }
        }
      }
      const st::MeanCi a = mean_ci(null_c[3], o, derive_seed(seed, "trpo-plus"));
      const st::MeanCi b = mean_ci(null_c[2], o, derive_seed(seed, "trpo"));
      trpo_t.add_hit(report::order_of(a.lo, a.hi, b.lo, b.hi) == report::Resolution::holds);
      if (acli_null) {
        const st::AaiAcliProjection c = st::aai_acli_projection_ci(
            st::CellSamples{null_eq[0], null_eq[1], null_eq[2], null_eq[3]}, claim_p);
        acli_null->get().add_hit(report::order_of(c.acli.lo, c.acli.hi, c.aai.lo, c.aai.hi) ==
                                 report::Resolution::holds);
      }
    }
  }
}

}  // namespace codelevel::bench
