// codelevel_interval_coverage --scores NAME=scores.csv [--scores NAME=...] [--datasets 1000]
//     [--resamples 1000] [--bt-resamples 1000] [--confidence 0.95] [--score final5] [--seed 1]
//     [--shipped-intervals] [--only-sd] [--only-added]
//     [--random-scores reference/random-policy-scores.toml] [--agg-datasets 500]
//     [--agg-resamples 1000] [--profile-resamples 2000]
//     [--runs STUDY=EXPORT_DIR] [--runs-datasets 500] [--no-curves] [--no-trust-region]
//     [--attribution scores.csv --attribution-study study.toml] [--attribution-datasets 2000]
//     [--verdicts] [--verdict-datasets 1000] [--paper-agents 80]
//     [--ablation scores.csv --ablation-study study.toml] [--ablation-datasets 1000]
//
// The coverage of every interval the table reports print that is a function of per-agent scores,
// measured by simulation from the shipped data. Each cell's agents (the rows of an
// `export-scores` scores.csv with the given score) are taken as the truth: a simulated data set
// draws every cell's n agents with replacement from that cell's agents (n as shipped), and the
// true value of a statistic is its value under those empirical distributions (a cell's true mean
// is its shipped mean; the true AAI is the AAI of the shipped means; the true IQM is the 25%
// trimmed mean of the pooled empirical distribution, with fractional weights at the quartiles;
// the true sd divides by n). Each data set's intervals are computed as the report computes them
// (percentile and BCa, `resamples` bootstrap replicates), plus the projection intervals of
// stats/max_abs_contrast_ci.h and Bonett's interval of each cell's sd (stats/sd_ci.h), and a hit
// is an interval that holds the true value. With --only-sd only the cell sd rows are measured (on
// the same simulated data sets, so their numbers equal those of a full run). A cell
// already measured from an earlier --scores file (same algorithm and task) is not measured again.
// With --random-scores it also measures the rliable aggregates as the reports print them now
// (stats/rliable_aggregates.h) and the performance-profile bands; with --runs the learning-curve
// bands and trust-region intervals of a study's whole runs (run_coverage.h); with --attribution
// the attribution effect CIs (attribution_coverage.h); with --verdicts the error rates of the
// verdicts against the paper and of the claims (verdict_error_rates.h); with --ablation Figure 1's
// claim intervals and error rates (ablation_coverage.h). --only-added skips the
// score-based rows above (cell means and sds, AAI/ACLI, the pooled aggregates).
// Prints a Markdown table: coverage, its binomial standard error, data sets, mean width, a note
// (a verdict row's "coverage" is the verdict's rate). With --shipped-intervals it simulates nothing
// and prints the shipped agents' AAI/ACLI projection intervals instead.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bench/interval_coverage/ablation_coverage.h"
#include "bench/interval_coverage/attribution_coverage.h"
#include "bench/interval_coverage/run_coverage.h"
#include "bench/interval_coverage/tally.h"
#include "bench/interval_coverage/verdict_error_rates.h"
#include "common/algorithm_id.h"
#include "common/error.h"
#include "common/rng.h"
#include "stats/aai_acli.h"
#include "stats/aggregates.h"
#include "stats/bootstrap.h"
#include "stats/contrast_ci.h"
#include "stats/data_file.h"
#include "stats/max_abs_contrast_ci.h"
#include "stats/paper_reference.h"
#include "stats/rliable_aggregates.h"
#include "stats/sd_ci.h"

namespace cl = codelevel;
namespace st = codelevel::stats;
namespace cb = codelevel::bench;
using codelevel::bench::Tallies;
using codelevel::bench::Tally;

namespace {

struct Options {
  std::vector<std::pair<std::string, std::string>> scores;  // (study label, scores.csv path)
  int datasets = 1000;                                      // simulated data sets per interval
  int resamples = 1000;      // bootstrap replicates of the report's intervals (the report's B)
  int bt_resamples = 1000;   // bootstrap-t replicates per contrast
  double confidence = 0.95;  // nominal two-sided coverage
  std::string score = "final5";
  std::uint64_t seed = 1;     // seed of the simulation streams
  bool shipped_only = false;  // print the shipped agents' AAI/ACLI intervals, no simulation
  bool only_sd = false;       // measure the cell sd intervals only
  // Whole-run intervals (bench/interval_coverage/run_coverage.h): uncompressed export directory
  // and the study of it whose learning-curve bands and trust-region intervals are measured.
  std::string runs_dir, runs_study;
  int runs_datasets = 500;  // simulated data sets of the whole-run intervals
  bool curves = true, trust_region = true;
  // rliable aggregates as the reports print them now (stats/rliable_aggregates.h): the
  // random-policy scores file; empty: not measured.
  std::string random_scores;
  int agg_datasets = 500;        // simulated data sets of the rliable rows
  int agg_resamples = 1000;      // replicates of each aggregate CI (the reports: 50,000)
  int profile_resamples = 2000;  // replicates of each performance-profile band (as the reports)
  bool only_added = false;       // skip the score-based rows measured before (cell, AAI, pooled)
  // The attribution effect CIs (bench/interval_coverage/attribution_coverage.h): the study's
  // scores.csv and its TOML; empty: not measured.
  std::string attribution_scores, attribution_study;
  int attribution_datasets = 2000;  // simulated studies per task
  // The verdicts' error rates (bench/interval_coverage/verdict_error_rates.h).
  bool verdicts = false;
  int verdict_datasets = 1000;  // simulated data sets per verdict
  int paper_agents = 80;        // agents behind a simulated paper cell
  // Figure 1's claims (bench/interval_coverage/ablation_coverage.h): the ablation study's
  // scores.csv (score max) and its TOML; empty: not measured.
  std::string ablation_scores, ablation_study;
  int ablation_datasets = 1000;  // simulated data sets per pool, agents and truth
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--shipped-intervals") {
      o.shipped_only = true;
      continue;
    }
    if (a == "--only-sd") {
      o.only_sd = true;
      continue;
    }
    if (a == "--verdicts") {
      o.verdicts = true;
      continue;
    }
    if (a == "--no-curves" || a == "--no-trust-region" || a == "--only-added") {
      (a == "--no-curves"         ? o.curves
       : a == "--no-trust-region" ? o.trust_region
                                  : o.only_added) = a == "--only-added";
      continue;
    }
    if (i + 1 >= argc) throw cl::InputError("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--scores") {
      const auto eq = v.find('=');
      if (eq == std::string::npos) throw cl::InputError("--scores needs NAME=PATH, got " + v);
      o.scores.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (a == "--datasets") {
      o.datasets = std::stoi(v);
    } else if (a == "--resamples") {
      o.resamples = std::stoi(v);
    } else if (a == "--bt-resamples") {
      o.bt_resamples = std::stoi(v);
    } else if (a == "--confidence") {
      o.confidence = std::stod(v);
    } else if (a == "--score") {
      o.score = v;
    } else if (a == "--seed") {
      o.seed = std::stoull(v);
    } else if (a == "--runs") {
      const auto eq = v.find('=');
      if (eq == std::string::npos) throw cl::InputError("--runs needs STUDY=DIR, got " + v);
      o.runs_study = v.substr(0, eq);
      o.runs_dir = v.substr(eq + 1);
    } else if (a == "--attribution") {
      o.attribution_scores = v;
    } else if (a == "--attribution-study") {
      o.attribution_study = v;
    } else if (a == "--attribution-datasets") {
      o.attribution_datasets = std::stoi(v);
    } else if (a == "--ablation") {
      o.ablation_scores = v;
    } else if (a == "--ablation-study") {
      o.ablation_study = v;
    } else if (a == "--ablation-datasets") {
      o.ablation_datasets = std::stoi(v);
    } else if (a == "--verdict-datasets") {
      o.verdict_datasets = std::stoi(v);
    } else if (a == "--paper-agents") {
      o.paper_agents = std::stoi(v);
    } else if (a == "--runs-datasets") {
      o.runs_datasets = std::stoi(v);
    } else if (a == "--random-scores") {
      o.random_scores = v;
    } else if (a == "--agg-datasets") {
      o.agg_datasets = std::stoi(v);
    } else if (a == "--agg-resamples") {
      o.agg_resamples = std::stoi(v);
    } else if (a == "--profile-resamples") {
      o.profile_resamples = std::stoi(v);
    } else {
      throw cl::InputError("unknown option " + a);
    }
  }
  if (o.scores.empty() && o.runs_dir.empty() && o.attribution_scores.empty() &&
      o.ablation_scores.empty()) {
    throw cl::InputError("give at least one --scores NAME=PATH or --runs STUDY=DIR");
  }
  if (o.datasets < 1) throw cl::InputError("--datasets must be at least 1");
  return o;
}

const std::array<std::string, 3> kTasks = {"Walker2d-v2", "Hopper-v2", "Humanoid-v2"};
// The algorithms' preset ids (common/algorithm_id.h), as the score files and runs key them.
const std::string kPpo = cl::algorithm_id_text(cl::AlgorithmId::kPpo);
const std::string kPpoM = cl::algorithm_id_text(cl::AlgorithmId::kPpoM);
const std::string kTrpo = cl::algorithm_id_text(cl::AlgorithmId::kTrpo);
const std::string kTrpoPlus = cl::algorithm_id_text(cl::AlgorithmId::kTrpoPlus);
const std::string kPpoNoClip = cl::algorithm_id_text(cl::AlgorithmId::kPpoNoClip);
const std::array<std::string, 5> kAlgos = {kPpo, kPpoM, kTrpo, kTrpoPlus, kPpoNoClip};

// "PPO - TRPO+": the printed names of the contrast a - b.
std::string contrast_name(cl::AlgorithmId a, cl::AlgorithmId b) {
  return std::string(cl::algorithm_display_name(a)) + " - " +
         std::string(cl::algorithm_display_name(b));
}

// Per-agent scores of one study: algo -> task -> scores (score units).
using StudyScores = std::map<std::string, std::map<std::string, std::vector<double>>>;

StudyScores read_scores(const std::string& path, const std::string& score) {
  std::ifstream in(path);
  if (!in) throw cl::InputError("cannot open scores file " + path);
  std::string line;
  std::getline(in, line);
  if (line.rfind("algorithm,task,run_id,seed,score,value", 0) != 0) {
    throw cl::InputError(path + ": not an export-scores scores.csv (header: " + line + ")");
  }
  StudyScores out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() != 6) throw cl::InputError(path + ": malformed row: " + line);
    if (f[4] != score) continue;
    const double v = std::stod(f[5]);
    if (!std::isfinite(v)) throw cl::InputError(path + ": non-finite score in row: " + line);
    out[f[0]][f[1]].push_back(v);
  }
  return out;
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double sd_n1(const std::vector<double>& v) {
  const double m = mean(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1));
}

double sd_population(const std::vector<double>& v) {
  const double m = mean(v);
  double ss = 0.0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size()));
}

// The 25%-trimmed mean of the distribution putting weight 1/N on each pooled value.
double population_iqm(const st::Strata& tasks) {
  std::vector<double> all;
  for (const auto& t : tasks) all.insert(all.end(), t.begin(), t.end());
  std::sort(all.begin(), all.end());
  const double n = static_cast<double>(all.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const double a = std::max(static_cast<double>(i) / n, 0.25);
    const double b = std::min(static_cast<double>(i + 1) / n, 0.75);
    if (b > a) sum += all[i] * (b - a);
  }
  return sum / 0.5;
}

double pooled_mean(const st::Strata& s) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& t : s) sum += std::accumulate(t.begin(), t.end(), 0.0), n += t.size();
  return sum / static_cast<double>(n);
}

std::vector<double> resample(const std::vector<double>& truth, cl::Rng& rng) {
  std::vector<double> out(truth.size());
  for (double& v : out) v = truth[static_cast<std::size_t>(rng.below(truth.size()))];
  return out;
}

st::BootstrapParams params(const Options& o, st::CiMethod m, std::uint64_t seed) {
  st::BootstrapParams p;
  p.resamples = o.resamples;
  p.confidence = o.confidence;
  p.method = m;
  p.seed = seed;
  return p;
}

const char* method_tag(st::CiMethod m) { return m == st::CiMethod::bca ? "BCa" : "percentile"; }

void simulate_study(const Options& o, const std::string& study, const StudyScores& truth,
                    std::set<std::string>& done_cells, std::set<std::string>& done_aggregates,
                    Tallies& tallies) {
  const auto has = [&](const std::string& algo, const std::string& task) {
    const auto a = truth.find(algo);
    return a != truth.end() && a->second.count(task) && a->second.at(task).size() >= 2;
  };
  // Cells to measure here, and the algorithms with every task (for the aggregates).
  std::vector<std::pair<std::string, std::string>> cells;
  for (const auto& algo : kAlgos) {
    for (const auto& task : kTasks) {
      if (has(algo, task) && !done_cells.count(algo + "/" + task)) cells.emplace_back(algo, task);
    }
  }
  std::vector<std::string> full_algos;
  for (const auto& algo : kAlgos) {
    if (std::all_of(kTasks.begin(), kTasks.end(), [&](const auto& t) { return has(algo, t); })) {
      full_algos.push_back(algo);
    }
  }
  const st::PaperTable paper = st::load_paper_table2();
  std::array<double, 3> norm{};
  for (std::size_t t = 0; t < kTasks.size(); ++t) norm[t] = paper.cell(kPpo, kTasks[t]).mean;
  const auto normalised = [&](const std::map<std::string, std::vector<double>>& by_task) {
    st::Strata s;
    for (std::size_t t = 0; t < kTasks.size(); ++t) {
      s.push_back(st::normalize_scores(by_task.at(kTasks[t]), 0.0, norm[t]));
    }
    return s;
  };
  const std::vector<std::pair<std::string, std::string>> poi_pairs = {
      {kTrpoPlus, kTrpo}, {kPpo, kPpoM}, {kPpoNoClip, kPpoM}};
  const bool ablation = std::all_of(kAlgos.begin(), kAlgos.begin() + 4, [&](const auto& a) {
    return std::all_of(kTasks.begin(), kTasks.end(), [&](const auto& t) { return has(a, t); });
  });
  const std::array<st::CiMethod, 2> methods = {st::CiMethod::percentile, st::CiMethod::bca};

  for (int r = 0; r < o.datasets; ++r) {
    const std::uint64_t rep_seed = cl::derive_seed(o.seed, study + "/dataset/" + std::to_string(r));
    cl::Rng rng(rep_seed);
    StudyScores sim;
    for (const auto& [algo, by_task] : truth) {
      for (const auto& [task, v] : by_task) sim[algo][task] = resample(v, rng);
    }
    // Cell means and sds.
    for (const auto& [algo, task] : cells) {
      const std::vector<double>& t = truth.at(algo).at(task);
      const std::vector<double>& s = sim.at(algo).at(task);
      const std::string name = algo + " " + task;
      if (!o.only_sd) {
        cl::Rng brng(cl::derive_seed(rep_seed, "mean/" + name));
        const std::vector<double> reps = st::bootstrap_mean_replicates(s, o.resamples, brng);
        const st::Interval p = st::percentile_interval(reps, o.confidence);
        const st::Interval b =
            st::bca_interval(mean(s), reps, st::jackknife_means(s), o.confidence);
        tallies.at("cell mean, percentile", study, name, mean(t)).add(p.lo, p.hi);
        tallies.at("cell mean, BCa", study, name, mean(t)).add(b.lo, b.hi);
      }
      for (st::CiMethod m : methods) {
        const st::StatCi sd = st::stratified_bootstrap_ci(
            {s}, [](const st::Strata& x) { return sd_n1(x.front()); },
            params(o, m, cl::derive_seed(rep_seed, "sd/" + name)));
        tallies.at(std::string("cell sd, ") + method_tag(m), study, name, sd_population(t))
            .add(sd.lo, sd.hi);
      }
      const st::SdCi bonett = st::bonett_sd_ci(s, o.confidence, name);
      tallies.at("cell sd, Bonett", study, name, sd_population(t)).add(bonett.lo, bonett.hi);
    }
    if (o.only_sd) continue;
    // AAI/ACLI: the report's bootstrap of the maximum, and the projection intervals.
    if (ablation) {
      for (const auto& task : kTasks) {
        const auto cells_of = [&](const StudyScores& d) {
          return st::CellSamples{d.at(kPpo).at(task), d.at(kPpoM).at(task), d.at(kTrpo).at(task),
                                 d.at(kTrpoPlus).at(task)};
        };
        const st::CellMeans tm = st::cell_means(cells_of(truth));
        const double t_aai = st::aai(tm), t_acli = st::acli(tm);
        const st::CellSamples s = cells_of(sim);
        for (st::CiMethod m : methods) {
          const st::AaiAcliCi old =
              st::aai_acli_ci(s, params(o, m, cl::derive_seed(rep_seed, "aai-acli/" + task)));
          tallies.at(std::string("AAI, bootstrap of the max, ") + method_tag(m), study, task, t_aai)
              .add(old.aai.lo, old.aai.hi);
          tallies
              .at(std::string("ACLI, bootstrap of the max, ") + method_tag(m), study, task, t_acli)
              .add(old.acli.lo, old.acli.hi);
        }
        for (st::ContrastMethod cm : {st::ContrastMethod::welch, st::ContrastMethod::bootstrap_t}) {
          st::MaxAbsContrastParams mp;
          mp.confidence = o.confidence;
          mp.method = cm;
          mp.resamples = o.bt_resamples;
          mp.seed = cl::derive_seed(rep_seed, "projection/" + task);
          const st::AaiAcliProjection p = st::aai_acli_projection_ci(s, mp);
          const std::string tag(st::contrast_method_name(cm));
          tallies.at("AAI, projection, " + tag, study, task, t_aai).add(p.aai.lo, p.aai.hi);
          tallies.at("ACLI, projection, " + tag, study, task, t_acli).add(p.acli.lo, p.acli.hi);
        }
        // Each contrast's own Welch interval at the nominal level (the report may show them).
        const std::array<std::pair<std::string, std::string>, 4> contrasts = {
            {{kPpo, kTrpoPlus}, {kPpoM, kTrpo}, {kPpo, kPpoM}, {kTrpoPlus, kTrpo}}};
        for (const auto& [a, b] : contrasts) {
          const double tc = mean(truth.at(a).at(task)) - mean(truth.at(b).at(task));
          const st::ContrastCi w =
              st::welch_contrast_ci(sim.at(a).at(task), sim.at(b).at(task), o.confidence);
          tallies.at("contrast, Welch", study, std::string(a) + " - " + b + " " + task, tc)
              .add(w.lo, w.hi);
        }
      }
    }
    // rliable-style aggregates (normalised by the paper's PPO means, as the report does).
    for (const auto& algo : full_algos) {
      if (done_aggregates.count("agg/" + algo)) continue;
      const st::Strata tn = normalised(truth.at(algo));
      const st::Strata sn = normalised(sim.at(algo));
      for (st::CiMethod m : methods) {
        const st::StatCi iqm =
            st::iqm_ci(sn, params(o, m, cl::derive_seed(rep_seed, "iqm/" + algo)));
        tallies.at(std::string("IQM, ") + method_tag(m), study, algo, population_iqm(tn))
            .add(iqm.lo, iqm.hi);
        const st::StatCi mn = st::stratified_bootstrap_ci(
            sn, pooled_mean, params(o, m, cl::derive_seed(rep_seed, "mean/" + algo)));
        tallies.at(std::string("pooled mean, ") + method_tag(m), study, algo, pooled_mean(tn))
            .add(mn.lo, mn.hi);
      }
    }
    for (const auto& [x, y] : poi_pairs) {
      const bool have = std::find(full_algos.begin(), full_algos.end(), x) != full_algos.end() &&
                        std::find(full_algos.begin(), full_algos.end(), y) != full_algos.end();
      if (!have || done_aggregates.count("poi/" + x + "/" + y)) continue;
      const auto tasks_of = [&](const StudyScores& d, const std::string& a) {
        st::Strata s;
        for (const auto& t : kTasks) s.push_back(d.at(a).at(t));
        return s;
      };
      const double tp = st::probability_of_improvement(tasks_of(truth, x), tasks_of(truth, y));
      for (st::CiMethod m : methods) {
        const st::StatCi poi = st::probability_of_improvement_ci(
            tasks_of(sim, x), tasks_of(sim, y),
            params(o, m, cl::derive_seed(rep_seed, "poi/" + x + "/" + y)));
        tallies.at(std::string("P(X > Y), ") + method_tag(m), study, x + " > " + y, tp)
            .add(poi.lo, poi.hi);
      }
    }
  }
  for (const auto& [algo, task] : cells) done_cells.insert(algo + "/" + task);
  for (const auto& algo : full_algos) done_aggregates.insert("agg/" + algo);
  for (const auto& [x, y] : poi_pairs) {
    const auto in = [&](const std::string& a) {
      return std::find(full_algos.begin(), full_algos.end(), a) != full_algos.end();
    };
    if (in(x) && in(y)) done_aggregates.insert("poi/" + x + "/" + y);
  }
}

// The random-policy score of each task (the 0 of the rliable normalisation), from `path`
// (reference/random-policy-scores.toml's [env."<task>"] mean_return).
std::array<double, 3> random_scores(const std::string& path) {
  const toml::table f = st::data_file::parse("random-policy scores", path);
  const toml::table& env = st::data_file::need_table("random-policy scores", f, "env", "");
  std::array<double, 3> out{};
  for (std::size_t t = 0; t < kTasks.size(); ++t) {
    const toml::table& e =
        st::data_file::need_table("random-policy scores", env, kTasks[t], "env.");
    out[t] = st::data_file::need_number("random-policy scores", e, "mean_return", kTasks[t]);
  }
  return out;
}

// The rliable aggregates as the reports print them now (stats/rliable_aggregates.h: tasks
// weighted equally, random-policy normalisation, stratified bootstrap) and the performance-profile
// bands (51 thresholds from 0 to the truth's top normalised score rounded up to 0.1, as
// report/study_aggregates.cpp places them), on the same simulated data sets as simulate_study.
void simulate_rliable(const Options& o, const std::string& study, const StudyScores& truth,
                      std::set<std::string>& done, Tallies& tallies) {
  const auto full = [&](const std::string& algo) {
    const auto a = truth.find(algo);
    return a != truth.end() && std::all_of(kTasks.begin(), kTasks.end(), [&](const auto& t) {
             return a->second.count(t) && a->second.at(t).size() >= 2;
           });
  };
  std::vector<std::string> algos;
  for (const auto& a : kAlgos) {
    if (full(a) && !done.count(a)) algos.push_back(a);
  }
  if (algos.empty()) return;
  const st::PaperTable paper = st::load_paper_table2();
  const std::array<double, 3> random = random_scores(o.random_scores);
  std::vector<st::TaskAnchors> anchors;
  for (std::size_t t = 0; t < kTasks.size(); ++t) {
    anchors.push_back({random[t], paper.cell(kPpo, kTasks[t]).mean});
  }
  const auto strata = [&](const StudyScores& d, const std::string& algo) {
    st::Strata s;
    for (const auto& t : kTasks) s.push_back(d.at(algo).at(t));
    return st::normalize_task_scores(s, anchors);
  };
  double top = 0.0;
  for (const auto& a : algos) {
    for (const auto& t : strata(truth, a))
      top = std::max(top, *std::max_element(t.begin(), t.end()));
  }
  constexpr int kThresholds = 51;
  std::vector<double> taus;
  const double tau_max = std::ceil(top * 10.0) / 10.0;
  for (int k = 0; k < kThresholds; ++k) taus.push_back(tau_max * k / (kThresholds - 1));
  const std::array<const char*, 4> names = {"IQM", "mean", "median", "optimality gap"};
  std::map<std::string, std::vector<int>> profile_hits;  // algo -> per-threshold hits
  std::map<std::string, int> profile_all;                // algo -> data sets covering every tau
  std::map<std::string, double> profile_width;
  for (int r = 0; r < o.agg_datasets; ++r) {
    const std::uint64_t rep_seed = cl::derive_seed(o.seed, study + "/dataset/" + std::to_string(r));
    cl::Rng rng(rep_seed);
    StudyScores sim;
    for (const auto& [algo, by_task] : truth) {
      for (const auto& [task, v] : by_task) sim[algo][task] = resample(v, rng);
    }
    for (const auto& algo : algos) {
      const st::Strata tn = strata(truth, algo), sn = strata(sim, algo);
      st::BootstrapParams p;
      p.resamples = o.agg_resamples;
      p.confidence = o.confidence;
      p.seed = cl::derive_seed(rep_seed, "rliable/" + algo);
      const st::RliableAggregates g = st::rliable_aggregates(sn, p);
      const std::array<double, 4> truths = {st::equal_weight_iqm(tn), st::equal_weight_mean(tn),
                                            st::median_of_task_means(tn), st::optimality_gap(tn)};
      const std::array<const st::StatCi*, 4> cis = {&g.iqm, &g.mean, &g.median, &g.optimality_gap};
      for (std::size_t k = 0; k < names.size(); ++k) {
        tallies.at(std::string("rliable ") + names[k] + ", percentile", study, algo, truths[k])
            .add(cis[k]->lo, cis[k]->hi);
      }
      st::BootstrapParams pp = p;
      pp.resamples = o.profile_resamples;
      pp.seed = cl::derive_seed(rep_seed, "profile/" + algo);
      auto& hits = profile_hits[algo];
      hits.resize(taus.size(), 0);
      bool every = true;
      for (std::size_t k = 0; k < taus.size(); ++k) {
        const double tau = taus[k];
        const auto stat = [tau](const st::Strata& x) {
          return st::equal_weight_fraction_above(x, tau);
        };
        const st::StatCi ci = st::stratified_bootstrap_ci(sn, stat, pp);
        const double tv = stat(tn);
        const bool hit = ci.lo <= tv && tv <= ci.hi;
        hits[k] += hit ? 1 : 0;
        every = every && hit;
        profile_width[algo] += ci.hi - ci.lo;
      }
      profile_all[algo] += every ? 1 : 0;
    }
    for (const auto& [x, y] : std::vector<std::pair<std::string, std::string>>{
             {kTrpoPlus, kTrpo}, {kPpo, kPpoM}, {kPpoNoClip, kPpoM}}) {
      if (std::find(algos.begin(), algos.end(), x) == algos.end() || !full(y)) continue;
      const auto raw = [&](const StudyScores& d, const std::string& a) {
        st::Strata s;
        for (const auto& t : kTasks) s.push_back(d.at(a).at(t));
        return s;
      };
      st::BootstrapParams p;
      p.resamples = o.agg_resamples;
      p.confidence = o.confidence;
      p.seed = cl::derive_seed(rep_seed, "poi/" + x + "/" + y);
      const st::StatCi poi = st::probability_of_improvement_ci(raw(sim, x), raw(sim, y), p);
      tallies
          .at("rliable P(X > Y), percentile", study, x + " > " + y,
              st::probability_of_improvement(raw(truth, x), raw(truth, y)))
          .add(poi.lo, poi.hi);
    }
  }
  for (const auto& algo : algos) {
    const auto& hits = profile_hits[algo];
    const auto lowest = std::min_element(hits.begin(), hits.end());
    Tally& pw = tallies.at("performance-profile band, pointwise (all thresholds)", study, algo,
                           std::numeric_limits<double>::quiet_NaN());
    for (int h : hits) pw.hits += h, pw.total += o.agg_datasets;
    pw.datasets = o.agg_datasets;
    pw.width_sum = profile_width[algo];
    pw.note = fmt::format("{} thresholds 0-{:.1f}; lowest {:.3f} at tau = {:.2f}", taus.size(),
                          tau_max, static_cast<double>(*lowest) / o.agg_datasets,
                          taus[static_cast<std::size_t>(lowest - hits.begin())]);
    Tally& si = tallies.at("performance-profile band, simultaneous", study, algo,
                           std::numeric_limits<double>::quiet_NaN());
    si.hits = profile_all[algo];
    si.total = o.agg_datasets;
    si.width_sum = profile_width[algo] / static_cast<double>(taus.size());
    si.note = fmt::format("every one of {} thresholds covers", taus.size());
    done.insert(algo);
  }
}

std::string fmt_value(double v) {
  if (std::isnan(v)) return "-";
  return std::abs(v) >= 10.0 ? fmt::format("{:.0f}", v) : fmt::format("{:.3g}", v);
}

std::string fmt_interval(double v, double lo, double hi) {
  return fmt::format("{:.0f} [{:.0f}, {:.0f}]", v, lo, hi);
}

// The shipped agents' own AAI/ACLI intervals: the projection (Welch) at `confidence` and at
// sqrt(confidence) (the level at which AAI and ACLI are compared), and the contrasts behind them.
void print_shipped_intervals(const Options& o, const std::string& study, const StudyScores& d) {
  for (const std::string& algo : {kPpo, kPpoM, kTrpo, kTrpoPlus}) {
    if (!d.count(algo)) return;
  }
  std::cout << "| study | task | metric | projection (Welch), " << o.confidence << " | projection, "
            << fmt::format("{:.4f}", std::sqrt(o.confidence))
            << " (for AAI vs ACLI) | first contrast [its Sidak-level CI] | second contrast |\n"
            << "|---|---|---|---|---|---|---|\n";
  for (const auto& task : kTasks) {
    const st::CellSamples s{d.at(kPpo).at(task), d.at(kPpoM).at(task), d.at(kTrpo).at(task),
                            d.at(kTrpoPlus).at(task)};
    st::MaxAbsContrastParams p;
    p.confidence = o.confidence;
    const st::AaiAcliProjection a = st::aai_acli_projection_ci(s, p);
    p.confidence = std::sqrt(o.confidence);
    const st::AaiAcliProjection b = st::aai_acli_projection_ci(s, p);
    const auto row = [&](const char* name, const st::MaxAbsContrastCi& m,
                         const st::MaxAbsContrastCi& m2, const std::string& c1,
                         const std::string& c2) {
      std::cout << fmt::format("| {} | {} | {} | {} | {} | {} {} | {} {} |\n", study, task, name,
                               fmt_interval(m.value, m.lo, m.hi),
                               fmt_interval(m2.value, m2.lo, m2.hi), c1,
                               fmt_interval(m.first.value, m.first.lo, m.first.hi), c2,
                               fmt_interval(m.second.value, m.second.lo, m.second.hi));
    };
    using cl::AlgorithmId;
    row("AAI", a.aai, b.aai, contrast_name(AlgorithmId::kPpo, AlgorithmId::kTrpoPlus),
        contrast_name(AlgorithmId::kPpoM, AlgorithmId::kTrpo));
    row("ACLI", a.acli, b.acli, contrast_name(AlgorithmId::kPpo, AlgorithmId::kPpoM),
        contrast_name(AlgorithmId::kTrpoPlus, AlgorithmId::kTrpo));
  }
  std::cout << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    Tallies tallies;
    std::set<std::string> done_cells, done_aggregates, done_rliable;
    std::vector<std::string> done_verdicts;
    for (const auto& [study, path] : o.scores) {
      const StudyScores d = read_scores(path, o.score);
      if (o.shipped_only) {
        print_shipped_intervals(o, study, d);
        continue;
      }
      if (!o.only_added) simulate_study(o, study, d, done_cells, done_aggregates, tallies);
      if (!o.random_scores.empty()) simulate_rliable(o, study, d, done_rliable, tallies);
      if (o.verdicts) {
        cb::VerdictOptions v;
        v.datasets = o.verdict_datasets;
        v.resamples = o.resamples;
        v.confidence = o.confidence;
        v.paper_agents = o.paper_agents;
        v.seed = o.seed;
        cb::simulate_verdicts(v, study, d, done_verdicts, tallies);
      }
    }
    if (!o.shipped_only && !o.runs_dir.empty()) {
      cb::RunCoverageOptions r;
      r.export_dir = o.runs_dir;
      r.study = o.runs_study;
      r.datasets = o.runs_datasets;
      r.resamples = o.resamples;
      r.confidence = o.confidence;
      r.seed = o.seed;
      r.curves = o.curves;
      r.trust_region = o.trust_region;
      cb::simulate_runs(r, tallies);
    }
    if (!o.shipped_only && !o.attribution_scores.empty()) {
      cb::AttributionCoverageOptions a;
      a.scores = o.attribution_scores;
      a.study_file = o.attribution_study;
      a.score = o.score;
      a.datasets = o.attribution_datasets;
      a.confidence = o.confidence;
      a.seed = o.seed;
      cb::simulate_attribution(a, tallies);
    }
    if (!o.shipped_only && !o.ablation_scores.empty()) {
      cb::AblationCoverageOptions a;
      a.scores = o.ablation_scores;
      a.study_file = o.ablation_study;
      a.datasets = o.ablation_datasets;
      a.resamples = o.resamples;
      a.confidence = o.confidence;
      a.seed = o.seed;
      cb::simulate_ablation(a, tallies);
    }
    if (o.shipped_only) return 0;
    std::cout << fmt::format(
        "| interval | study | target | truth | nominal | coverage | binomial se | data sets | mean "
        "width | note |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (const Tally& t : tallies.rows()) {
      const double p = static_cast<double>(t.hits) / t.total;
      const int sets = t.datasets > 0 ? t.datasets : t.total;
      std::cout << fmt::format("| {} | {} | {} | {} | {:.2f} | {:.3f} | {:.3f} | {} | {} | {} |\n",
                               t.kind, t.study, t.target, fmt_value(t.truth), o.confidence, p,
                               std::sqrt(p * (1.0 - p) / sets), sets,
                               fmt_value(t.width_sum / t.total), t.note);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "codelevel_interval_coverage: " << e.what() << "\n";
    return 2;
  }
}
