#include "bench/interval_coverage/push_coverage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>
#include <boost/math/distributions/normal.hpp>

#include "bench/interval_coverage/score_labels.h"
#include "common/algorithm_id.h"
#include "common/error.h"
#include "common/rng.h"
#include "report/contrast_family.h"
#include "report/grid_contrast.h"
#include "stats/bootstrap.h"
#include "stats/contrast_ci.h"
#include "stats/hypothesis_tests.h"
#include "stats/multiple_testing.h"

namespace codelevel::bench {
namespace {

namespace st = codelevel::stats;

// One (algorithm, task) population.
struct Population {
  std::string algo, env;
  std::vector<double> scores;              // shipped final5 scores, score units
  double mean = 0.0, sd = 0.0, q90 = 0.0;  // population moments, score units (sd: divisor n)
};

const std::array<std::string, 3> kEnvs = {"Humanoid-v2", "Walker2d-v2", "Hopper-v2"};

std::vector<Population> read_populations(const PushCoverageOptions& o) {
  std::map<std::pair<std::string, std::string>, std::vector<double>> cells;
  std::set<std::string> seen;
  for (const std::string& path : o.scores) {
    std::ifstream in(path);
    if (!in) throw InputError("push coverage: cannot open " + path);
    std::string line;
    std::getline(in, line);
    if (line.rfind("algorithm,task,run_id,seed,score,value", 0) != 0) {
      throw InputError(path + ": not an export-scores scores.csv");
    }
    while (std::getline(in, line)) {
      const std::vector<std::string> f = csv_fields(line);
      if (f.size() != 6) throw InputError(path + ": malformed row: " + line);
      if (f[4] != o.score || !seen.insert(f[2] + "|" + f[4]).second) continue;
      cells[{f[0], f[1]}].push_back(std::stod(f[5]));
    }
  }
  std::vector<Population> out;
  for (const AlgorithmId id : {AlgorithmId::kPpo, AlgorithmId::kPpoM, AlgorithmId::kTrpo,
                               AlgorithmId::kTrpoPlus, AlgorithmId::kPpoNoClip}) {
    const std::string algo = algorithm_id_text(id);
    for (const std::string& env : kEnvs) {
      const auto it = cells.find({algo, env});
      if (it == cells.end() || it->second.size() < 5) {
        throw InputError("push coverage: no shipped cell " + algo + "/" + env);
      }
      Population p{algo, env, it->second};
      double s = 0.0;
      for (double x : p.scores) s += x;
      p.mean = s / static_cast<double>(p.scores.size());
      double ss = 0.0;
      for (double x : p.scores) ss += (x - p.mean) * (x - p.mean);
      p.sd = std::sqrt(ss / static_cast<double>(p.scores.size()));
      p.q90 = report::upper_tail(p.scores);
      out.push_back(std::move(p));
    }
  }
  return out;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

// The type-7 90th percentile of `v` (reordered): report::upper_tail by partial selection.
double fast_p90(std::vector<double>& v) {
  const double h = 0.9 * static_cast<double>(v.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(h));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  const double lo = v[k];
  if (k + 1 >= v.size()) return lo;
  const double hi = *std::min_element(v.begin() + static_cast<std::ptrdiff_t>(k) + 1, v.end());
  return lo + (h - static_cast<double>(k)) * (hi - lo);
}

// The candidates formed from one stratified bootstrap of the two arms.
struct BootstrapCandidates {
  st::Interval mean, sd, p90, p90_normal, p90_basic;
};

BootstrapCandidates bootstrap_candidates(const std::vector<double>& b, const std::vector<double>& o,
                                         int resamples, double confidence, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<double> rm, rs, rq;
  std::vector<double> xb(b.size()), xo(o.size());
  for (int r = 0; r < resamples; ++r) {
    for (double& x : xb) x = b[rng.below(b.size())];
    for (double& x : xo) x = o[rng.below(o.size())];
    rm.push_back(mean(xo) - mean(xb));
    rs.push_back(sd(xo) / sd(xb));
    rq.push_back(fast_p90(xo) - fast_p90(xb));
  }
  st::BootstrapParams p{resamples, confidence, 0, st::CiMethod::percentile};
  BootstrapCandidates c;
  const double qe = report::upper_tail(o) - report::upper_tail(b);
  c.mean = st::interval_from_replicates(mean(o) - mean(b), rm, {}, p);
  c.sd = st::interval_from_replicates(sd(o) / sd(b), rs, {}, p);
  c.p90 = st::interval_from_replicates(qe, rq, {}, p);
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
  const double se = sd(rq);
  c.p90_normal = {qe - z * se, qe + z * se};
  c.p90_basic = {2.0 * qe - c.p90.hi, 2.0 * qe - c.p90.lo};
  return c;
}

// The three p-values of one cell in one world.
using CellPs = std::array<double, 3>;

std::string cell_name(const Population& p) { return p.algo + "/" + p.env; }

// Counts one interval's hit in row (kind, cell, size) with the nominal level in the note.
void add_interval(Tallies& t, const std::string& kind, const std::string& cell, int n, double truth,
                  double lo, double hi, double nominal) {
  Tally& row = t.at(kind, cell, fmt::format("{}", n), truth);
  row.note = fmt::format("{:.3g}", nominal);
  row.add(lo, hi);
}

void add_verdict(Tallies& t, const std::string& kind, const std::string& cell, int n, bool hit,
                 double nominal) {
  Tally& row = t.at(kind, cell, fmt::format("{}", n), std::nan(""));
  row.note = fmt::format("{:.3g}", nominal);
  row.add_hit(hit);
}

// Whether the Holm-adjusted p at index `i` of `ps` is below alpha.
bool holm_rejects(const std::vector<double>& ps, std::size_t i, double alpha) {
  return st::holm_adjusted(ps)[i] < alpha;
}

// The index of `algo` on `env` in `pops`; throws InputError if it is not there.
std::size_t population_index(const std::vector<Population>& pops, const std::string& algo,
                             const std::string& env) {
  for (std::size_t i = 0; i < pops.size(); ++i) {
    if (pops[i].algo == algo && pops[i].env == env) return i;
  }
  throw InputError("push coverage: the ACLI family's cell " + algo + "/" + env + " is not shipped");
}

// `v` with `shift` added to every value.
std::vector<double> shifted(std::vector<double> v, double shift) {
  for (double& x : v) x += shift;
  return v;
}

// The ACLI family's counts over the data sets of one other-arm size.
struct AcliCounts {
  int family_null = 0;         // data sets with any Holm-adjusted p < alpha, complete null
  std::vector<int> alone;      // per pair: Holm rejections, its contrast shifted, others null
  std::vector<int> all;        // per pair: Holm rejections, every contrast shifted
  std::vector<double> detect;  // per pair: sum of the detectable differences, score units
};

// Adds one data set's ACLI family (arms from `other` and `base`, by population) to `counts`
// and `tallies`.
void add_acli(const PushCoverageOptions& o, const std::vector<Population>& pops,
              const std::vector<std::vector<double>>& other,
              const std::vector<std::vector<double>>& base, int n_other, Tallies& tallies,
              AcliCounts& counts) {
  const std::size_t m = o.acli_pairs.size();
  std::vector<double> null_p(m), shift_p(m);
  for (std::size_t k = 0; k < m; ++k) {
    const auto& [a, b] = o.acli_pairs[k];
    const std::size_t ia = population_index(pops, a, o.acli_env);
    const std::size_t ib = population_index(pops, b, o.acli_env);
    const std::string name = a + " - " + b + "/" + o.acli_env;
    const report::FourArmWelch w =
        report::four_arm_welch(other[ia], other[ib], base[ia], base[ib], o.confidence, o.alpha);
    null_p[k] = w.p;
    add_interval(tallies, "ACLI family: four-arm Welch interval, null", name, n_other, 0.0, w.lo,
                 w.hi, o.confidence);
    add_verdict(tallies, "ACLI family: four-arm Welch p < alpha (unadjusted), null", name, n_other,
                w.p < o.alpha, o.alpha);
    shift_p[k] = report::four_arm_welch(shifted(other[ia], o.acli_shift), other[ib], base[ia],
                                        base[ib], o.confidence, o.alpha)
                     .p;
    counts.detect[k] += w.min_detectable;
  }
  const std::vector<double> adj = st::holm_adjusted(null_p);
  counts.family_null += std::any_of(adj.begin(), adj.end(), [&](double p) { return p < o.alpha; });
  const std::vector<double> adj_all = st::holm_adjusted(shift_p);
  for (std::size_t k = 0; k < m; ++k) {
    std::vector<double> f = null_p;
    f[k] = shift_p[k];
    counts.alone[k] += holm_rejects(f, k, o.alpha);
    counts.all[k] += adj_all[k] < o.alpha;
  }
}

}  // namespace

void simulate_push(const PushCoverageOptions& o, Tallies& tallies, std::vector<std::string>& holm) {
  const std::vector<Population> pops = read_populations(o);
  const st::BootstrapParams report_params{o.resamples, o.confidence, 0, st::CiMethod::percentile};
  const std::size_t cells = pops.size();
  for (const int n_other : o.other_agents) {
    int family_null = 0, family2_null = 0;
    // Per cell: Holm rejections of the cell's mean at each shift, its sd and its p90 in the
    // spread world, with the other cells null.
    std::vector<std::vector<int>> holm_mean(cells, std::vector<int>(o.shifts.size(), 0));
    std::vector<int> holm_sd(cells, 0), holm_p90(cells, 0);
    // The same in the family of the means and sds alone (2 per cell).
    std::vector<std::vector<int>> holm2_mean(cells, std::vector<int>(o.shifts.size(), 0));
    std::vector<int> holm2_sd(cells, 0);
    const std::size_t pairs = o.acli_pairs.size();
    AcliCounts acli{0, std::vector<int>(pairs, 0), std::vector<int>(pairs, 0),
                    std::vector<double>(pairs, 0.0)};
    for (int d = 0; d < o.datasets; ++d) {
      std::vector<CellPs> null_ps(cells), spread_ps(cells);
      std::vector<std::vector<double>> shifted_welch(cells);
      std::vector<std::vector<double>> null_other(cells), null_base(cells);
      for (std::size_t c = 0; c < cells; ++c) {
        const Population& pop = pops[c];
        const std::string name = cell_name(pop);
        Rng rng(derive_seed(o.seed, fmt::format("push/{}/{}/{}", name, n_other, d)));
        std::vector<double> base(pop.scores.size()), other(static_cast<std::size_t>(n_other));
        for (double& x : base) x = pop.scores[rng.below(pop.scores.size())];
        for (double& x : other) x = pop.scores[rng.below(pop.scores.size())];
        null_other[c] = other;
        null_base[c] = base;
        std::vector<double> wide = other;
        for (double& x : wide) x = pop.mean + o.spread * (x - pop.mean);
        const std::uint64_t boot_seed = derive_seed(o.seed, fmt::format("boot/{}/{}", name, d));
        for (int world = 0; world < 2; ++world) {
          const std::vector<double>& arm = world == 0 ? other : wide;
          const std::string w = world == 0 ? "null" : fmt::format("spread x{:g}", o.spread);
          const double k = world == 0 ? 1.0 : o.spread;
          const double tail_truth = (k - 1.0) * (pop.q90 - pop.mean);
          const report::GridContrast r =
              report::compare_arms(pop.algo, pop.env, {"b", base}, {"o", arm}, report_params);
          add_interval(tallies, "report mean (Welch), " + w, name, n_other, 0.0, r.mean_diff.lo,
                       r.mean_diff.hi, o.confidence);
          if (r.sd_compared) {
            add_interval(tallies, "report sd ratio (Bonett), " + w, name, n_other, k, r.sd_ratio.lo,
                         r.sd_ratio.hi, o.confidence);
          }
          add_interval(tallies, "report p90 (percentile bootstrap), " + w, name, n_other,
                       tail_truth, r.p90_diff.lo, r.p90_diff.hi, o.confidence);
          const BootstrapCandidates b =
              bootstrap_candidates(base, arm, o.resamples, o.confidence, boot_seed);
          add_interval(tallies, "shipped mean (percentile bootstrap), " + w, name, n_other, 0.0,
                       b.mean.lo, b.mean.hi, o.confidence);
          add_interval(tallies, "shipped sd ratio (percentile bootstrap), " + w, name, n_other, k,
                       b.sd.lo, b.sd.hi, o.confidence);
          add_interval(tallies, "p90 normal (bootstrap se), " + w, name, n_other, tail_truth,
                       b.p90_normal.lo, b.p90_normal.hi, o.confidence);
          add_interval(tallies, "p90 basic bootstrap, " + w, name, n_other, tail_truth,
                       b.p90_basic.lo, b.p90_basic.hi, o.confidence);
          const st::ContrastCi bt = st::bootstrap_t_contrast_ci(
              arm, base, o.confidence, o.resamples, derive_seed(boot_seed, "bootstrap-t"));
          add_interval(tallies, "mean bootstrap-t, " + w, name, n_other, 0.0, bt.lo, bt.hi,
                       o.confidence);
          add_verdict(tallies, "mean bootstrap-t excludes 0, " + w, name, n_other,
                      bt.lo > 0.0 || bt.hi < 0.0, o.alpha);
          const CellPs ps = {r.mean_p, r.sd_p, r.p90_p};
          (world == 0 ? null_ps : spread_ps)[c] = ps;
          if (world == 0) {
            add_verdict(tallies, "verdict mean differs (permutation of Welch's t), null", name,
                        n_other, ps[0] < o.alpha, o.alpha);
            add_verdict(tallies, "Welch's t-distribution p < alpha, null", name, n_other,
                        r.welch_p < o.alpha, o.alpha);
            add_verdict(tallies, "verdict sd differs (Bonett p), null", name, n_other,
                        ps[1] < o.alpha, o.alpha);
            add_verdict(tallies, "verdict p90 differs (permutation p), null", name, n_other,
                        ps[2] < o.alpha, o.alpha);
            // At Holm's first step in the family of 30: where a family's false claims come from.
            const double first = o.alpha / static_cast<double>(2 * cells);
            add_verdict(tallies, "mean permutation p < alpha / 30, null", name, n_other,
                        ps[0] < first, first);
            add_verdict(tallies, "Welch t-distribution p < alpha / 30, null", name, n_other,
                        r.welch_p < first, first);
            add_verdict(tallies, "Bonett p < alpha / 30, null", name, n_other, ps[1] < first,
                        first);
            add_verdict(tallies, "shipped sd verdict (bootstrap excludes 1), null", name, n_other,
                        b.sd.lo > 1.0 || b.sd.hi < 1.0, o.alpha);
            add_verdict(tallies, "shipped p90 verdict (bootstrap excludes 0), null", name, n_other,
                        b.p90.lo > 0.0 || b.p90.hi < 0.0, o.alpha);
            for (std::size_t s = 0; s < o.shifts.size(); ++s) {
              std::vector<double> moved = other;
              for (double& x : moved) x += o.shifts[s] * pop.sd;
              const double p = report::welch_permutation_p(
                  base, moved, o.resamples,
                  derive_seed(0, "contrast/" + pop.algo + "/" + pop.env + "/mean-permutation"));
              shifted_welch[c].push_back(p);
              add_verdict(
                  tallies,
                  fmt::format("power mean (permutation of Welch's t), shift {:g} sd", o.shifts[s]),
                  name, n_other, p < o.alpha, o.alpha);
            }
          } else {
            add_verdict(tallies, "verdict mean differs (permutation of Welch's t), " + w, name,
                        n_other, ps[0] < o.alpha, o.alpha);
            add_verdict(tallies, "Welch's t-distribution p < alpha, " + w, name, n_other,
                        r.welch_p < o.alpha, o.alpha);
            add_verdict(tallies, "power sd (Bonett p), " + w, name, n_other, ps[1] < o.alpha,
                        o.alpha);
            add_verdict(tallies, "power p90 (permutation p), " + w, name, n_other, ps[2] < o.alpha,
                        o.alpha);
          }
        }
      }
      add_acli(o, pops, null_other, null_base, n_other, tallies, acli);
      // The family: 3 p-values per cell, cell-major.
      std::vector<double> family;
      for (const CellPs& ps : null_ps) family.insert(family.end(), ps.begin(), ps.end());
      const std::vector<double> adj = st::holm_adjusted(family);
      family_null += std::any_of(adj.begin(), adj.end(), [&](double p) { return p < o.alpha; });
      std::vector<double> family2;
      for (const CellPs& ps : null_ps) family2.insert(family2.end(), ps.begin(), ps.begin() + 2);
      const std::vector<double> adj2 = st::holm_adjusted(family2);
      family2_null += std::any_of(adj2.begin(), adj2.end(), [&](double p) { return p < o.alpha; });
      for (std::size_t c = 0; c < cells; ++c) {
        for (std::size_t s = 0; s < o.shifts.size(); ++s) {
          std::vector<double> f2 = family2;
          f2[2 * c] = shifted_welch[c][s];
          holm2_mean[c][s] += holm_rejects(f2, 2 * c, o.alpha);
        }
        std::vector<double> f2 = family2;
        std::copy(spread_ps[c].begin(), spread_ps[c].begin() + 2, f2.begin() + 2 * c);
        holm2_sd[c] += holm_rejects(f2, 2 * c + 1, o.alpha);
        for (std::size_t s = 0; s < o.shifts.size(); ++s) {
          std::vector<double> f = family;
          f[3 * c] = shifted_welch[c][s];
          holm_mean[c][s] += holm_rejects(f, 3 * c, o.alpha);
        }
        std::vector<double> f = family;
        std::copy(spread_ps[c].begin(), spread_ps[c].end(), f.begin() + 3 * c);
        const std::vector<double> a = st::holm_adjusted(f);
        holm_sd[c] += a[3 * c + 1] < o.alpha;
        holm_p90[c] += a[3 * c + 2] < o.alpha;
      }
    }
    const double D = o.datasets;
    holm.push_back(fmt::format(
        "| {} | complete null: any of {} Holm-adjusted p < {:g} (family-wise error) | {:.3f} |",
        n_other, 3 * cells, o.alpha, family_null / D));
    holm.push_back(fmt::format(
        "| {} | complete null: any of {} Holm-adjusted p < {:g}, means and sds only | {:.3f} |",
        n_other, 2 * cells, o.alpha, family2_null / D));
    for (std::size_t c = 0; c < cells; ++c) {
      std::string mean_text;
      for (std::size_t s = 0; s < o.shifts.size(); ++s) {
        mean_text += fmt::format("{}shift {:g} sd ({:.0f}): {:.3f}", s ? "; " : "", o.shifts[s],
                                 o.shifts[s] * pops[c].sd, holm_mean[c][s] / D);
      }
      holm.push_back(fmt::format(
          "| {} | {} (n={}, sd {:.0f}) Holm power, others null: mean {}; sd x{:g}: {:.3f}; p90 "
          "under sd x{:g}: {:.3f} | |",
          n_other, cell_name(pops[c]), pops[c].scores.size(), pops[c].sd, mean_text, o.spread,
          holm_sd[c] / D, o.spread, holm_p90[c] / D));
      std::string mean2_text;
      for (std::size_t s = 0; s < o.shifts.size(); ++s) {
        mean2_text += fmt::format("{}shift {:g} sd: {:.3f}", s ? "; " : "", o.shifts[s],
                                  holm2_mean[c][s] / D);
      }
      holm.push_back(fmt::format(
          "| {} | {} Holm power in the family of means and sds ({}): mean "
          "{}; sd x{:g}: {:.3f} | |",
          n_other, cell_name(pops[c]), 2 * cells, mean2_text, o.spread, holm2_sd[c] / D));
    }
    holm.push_back(fmt::format(
        "| {} | ACLI family on {} ({} four-arm Welch tests), complete null: any Holm-adjusted p "
        "< {:g} (family-wise error) | {:.3f} |",
        n_other, o.acli_env, pairs, o.alpha, acli.family_null / D));
    for (std::size_t k = 0; k < pairs; ++k) {
      holm.push_back(fmt::format(
          "| {} | ACLI family: {} - {} Holm power, its contrast shifted by {:g}: others null "
          "{:.3f}; every contrast shifted {:.3f}; mean detectable (80%, alpha {:g}, unadjusted) "
          "{:.0f} | |",
          n_other, o.acli_pairs[k].first, o.acli_pairs[k].second, o.acli_shift, acli.alone[k] / D,
          acli.all[k] / D, o.alpha, acli.detect[k] / D));
    }
  }
}

}  // namespace codelevel::bench
