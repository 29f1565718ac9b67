#include "bench/interval_coverage/run_coverage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "algos/config_options.h"
#include "common/algorithm_id.h"
#include "common/error.h"
#include "common/rng.h"
#include "report/trust_region_claims.h"
#include "stats/bootstrap.h"
#include "stats/data_file.h"
#include "stats/scores.h"
#include "stats/share_mean_ci.h"

namespace codelevel::bench {

namespace {

namespace st = codelevel::stats;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNoClipEps = 10.0;  // clip_eps at or above this is PPO-NoClip's (as the report)

// One finished agent of a cell: its curve and its diagnostics.
struct Agent {
  std::vector<double> mean_returns;  // per iteration, episode-return units (-1: no episode)
  std::vector<report::DiagnosticPoint> train, heldout;  // trust-region measurements
};

// One cell of the study with the configuration values the trust-region rules need.
struct Cell {
  std::string algo, env;
  std::string step;           // "ppo" or "trpo"
  double clip_eps = kNaN;     // ratio clip
  double max_kl = kNaN;       // TRPO's KL bound
  std::vector<Agent> agents;  // finished agents, by replicate
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
  if (!line.empty() && line.back() == ',') f.emplace_back();
  return f;
}

// Calls row(fields) for every data row of `path` after checking its header starts with `header`.
template <typename Row>
void read_csv(const std::string& path, const std::string& header, Row row) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open " + path);
  std::string line;
  std::getline(in, line);
  if (line.rfind(header, 0) != 0) throw InputError(path + ": unexpected header " + line);
  while (std::getline(in, line)) row(split(line));
}

double number_or_nan(const toml::table& t, const char* key) {
  const auto v = t[key].value<double>();
  return v ? *v : kNaN;
}

// The study's cells with their finished agents (replicate order).
std::vector<Cell> read_cells(const RunCoverageOptions& o) {
  const std::string& d = o.export_dir;
  std::map<std::string, std::pair<std::string, std::string>> finished;  // run_id -> (hash, status)
  read_csv(d + "/runs.csv", "run_id,algo,env,seed,config_hash", [&](const auto& f) {
    if (f.size() < 8) throw InputError(d + "/runs.csv: malformed row");
    if (f[7] == "finished") finished[f[0]] = {f[4], f[7]};
  });
  std::map<std::string, std::map<int, std::string>> cell_runs;  // cell -> replicate -> run_id
  read_csv(d + "/study_runs.csv", "study,cell,replicate,run_id", [&](const auto& f) {
    if (f.size() != 4) throw InputError(d + "/study_runs.csv: malformed row");
    if (f[0] == o.study && finished.count(f[3])) cell_runs[f[1]][std::stoi(f[2])] = f[3];
  });
  if (cell_runs.empty()) throw InputError("study " + o.study + " has no finished runs in " + d);
  std::map<std::string, Agent> agents;
  for (const auto& [cell, runs] : cell_runs) {
    for (const auto& [rep, id] : runs) agents[id];
  }
  read_csv(d + "/iterations.csv", "run_id,iteration,env_steps,mean_return", [&](const auto& f) {
    const auto it = agents.find(f[0]);
    if (it == agents.end()) return;
    const auto i = static_cast<std::size_t>(std::stoul(f[1]));
    if (i != it->second.mean_returns.size()) throw InputError("iterations out of order: " + f[0]);
    it->second.mean_returns.push_back(std::stod(f[3]));
  });
  read_csv(d + "/diagnostics.csv", "run_id,iteration,batch,mean_kl,max_kl,max_ratio",
           [&](const auto& f) {
             const auto it = agents.find(f[0]);
             if (it == agents.end()) return;
             report::DiagnosticPoint p{std::stoi(f[1]), std::stod(f[3]), std::stod(f[4]),
                                       std::stod(f[5])};
             (f[2] == "train" ? it->second.train : it->second.heldout).push_back(p);
           });
  std::vector<Cell> out;
  for (const auto& [name, runs] : cell_runs) {
    Cell c;
    const auto slash = name.find('/');
    c.algo = name.substr(0, slash);
    c.env = name.substr(slash + 1);
    const std::string hash = finished.at(runs.begin()->second).first;
    const toml::table cfg = st::data_file::parse("config", d + "/configs/" + hash + ".toml");
    c.step = cfg["step"].value_or(std::string());
    c.clip_eps = number_or_nan(cfg, "clip_eps");
    c.max_kl = number_or_nan(cfg, "max_kl");
    for (const auto& [rep, id] : runs) c.agents.push_back(std::move(agents.at(id)));
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::size_t> draw(std::size_t n, Rng& rng) {
  std::vector<std::size_t> idx(n);
  for (auto& i : idx) i = static_cast<std::size_t>(rng.below(n));
  return idx;
}

// The report's thinned curve points of a cell whose shortest agent has n_iter iterations.
std::vector<std::size_t> curve_points(std::size_t n_iter, int max_points) {
  std::vector<std::size_t> out;
  const std::size_t step = std::max<std::size_t>(1, n_iter / std::max(1, max_points));
  for (std::size_t i = 0; i < n_iter; i += step) {
    if (i + step >= n_iter) i = n_iter - 1;
    out.push_back(i);
  }
  return out;
}

// The finite values of agents `idx` at iteration i (the report skips the sentinel).
std::vector<double> curve_values(const Cell& c, const std::vector<std::size_t>& idx,
                                 std::size_t i) {
  std::vector<double> v;
  for (std::size_t a : idx) {
    const double x = c.agents[a].mean_returns[i];
    if (x != st::kNoEpisodeSentinel) v.push_back(x);
  }
  return v;
}

void simulate_curves(const RunCoverageOptions& o, const std::vector<Cell>& cells,
                     Tallies& tallies) {
  for (const Cell& c : cells) {
    if (c.agents.size() < 2) continue;
    std::size_t n_iter = SIZE_MAX;
    for (const Agent& a : c.agents) n_iter = std::min(n_iter, a.mean_returns.size());
    const std::vector<std::size_t> points = curve_points(n_iter, o.max_curve_points);
    std::vector<std::size_t> all(c.agents.size());
    for (std::size_t a = 0; a < all.size(); ++a) all[a] = a;
    std::vector<double> truth(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
      truth[k] = st::mean_of(curve_values(c, all, points[k]));
    }
    const std::string name = c.algo + " " + c.env;
    std::vector<int> hits(points.size(), 0);
    int simultaneous = 0;
    double width = 0.0;
    for (int r = 0; r < o.datasets; ++r) {
      const std::uint64_t seed =
          derive_seed(o.seed, o.study + "/curve/" + name + "/" + std::to_string(r));
      Rng rng(seed);
      const std::vector<std::size_t> idx = draw(c.agents.size(), rng);
      bool every = true;
      for (std::size_t k = 0; k < points.size(); ++k) {
        const std::vector<double> v = curve_values(c, idx, points[k]);
        st::BootstrapParams p;
        p.resamples = o.resamples;
        p.confidence = o.confidence;
        p.seed = derive_seed(seed, "band");
        bool hit = false;
        if (v.size() >= 2) {
          const st::MeanCi ci = st::bootstrap_mean_ci(v, p);
          hit = ci.lo <= truth[k] && truth[k] <= ci.hi;
          width += ci.hi - ci.lo;
        }
        hits[k] += hit ? 1 : 0;
        every = every && hit;
      }
      simultaneous += every ? 1 : 0;
    }
    const auto lowest = std::min_element(hits.begin(), hits.end());
    const std::size_t at = static_cast<std::size_t>(lowest - hits.begin());
    std::vector<int> sorted = hits;
    std::sort(sorted.begin(), sorted.end());
    Tally& pw = tallies.at("learning-curve band, pointwise (all points)", o.study, name, kNaN);
    for (int h : hits) {
      pw.hits += h;
      pw.total += o.datasets;
    }
    pw.width_sum = width;
    pw.datasets = o.datasets;
    pw.note = fmt::format("{} points; lowest {:.3f} at iteration {}; median {:.3f}", points.size(),
                          static_cast<double>(*lowest) / o.datasets, points[at],
                          static_cast<double>(sorted[sorted.size() / 2]) / o.datasets);
    Tally& si = tallies.at("learning-curve band, simultaneous", o.study, name, kNaN);
    si.hits = simultaneous;
    si.total = o.datasets;
    si.width_sum = width / static_cast<double>(points.size());
    si.note = fmt::format("every one of {} points covers", points.size());
  }
}

// One agent's trust-region statistics as the report's table and claims use them.
std::vector<double> agent_stats(const report::TrustRegionAgent& a) {
  return {a.ratio_share,
          a.kl_share,
          a.kl_thirds[0],
          a.kl_thirds[1],
          a.kl_thirds[2],
          a.kl_thirds[2] - a.kl_thirds[0],
          a.kl_thirds[1] - a.kl_thirds[0],
          a.kl_thirds[1] - a.kl_thirds[2]};
}

const char* const kStatNames[] = {"max ratio > 1 + eps: share",    "mean KL <= delta: share",
                                  "mean KL, first third",          "mean KL, middle third",
                                  "mean KL, last third",           "mean KL, last - first third",
                                  "mean KL, middle - first third", "mean KL, middle - last third"};

void simulate_trust_region(const RunCoverageOptions& o, const std::vector<Cell>& cells,
                           Tallies& tallies) {
  std::map<std::string, double> ratio_bound, kl_bound;  // per task, as the report takes them
  for (const Cell& c : cells) {
    if (c.agents.empty()) continue;
    if (c.step == option_name(PolicyStep::kPpo) && c.clip_eps < kNoClipEps &&
        !ratio_bound.count(c.env)) {
      ratio_bound[c.env] = 1.0 + c.clip_eps;
    }
    if (c.algo == algorithm_id_string(AlgorithmId::kTrpo) && !kl_bound.count(c.env)) {
      kl_bound[c.env] = c.max_kl;
    }
  }
  for (const Cell& c : cells) {
    if (!ratio_bound.count(c.env)) continue;
    const double kl = kl_bound.count(c.env) ? kl_bound.at(c.env) : kNaN;
    for (const char* batch : {"train", "heldout"}) {
      std::vector<std::vector<double>> per_agent;  // agent -> statistic
      for (const Agent& a : c.agents) {
        const auto& pts = std::string(batch) == "train" ? a.train : a.heldout;
        if (pts.empty()) continue;
        per_agent.push_back(agent_stats(report::trust_region_agent(
            pts, static_cast<int>(a.mean_returns.size()), ratio_bound.at(c.env), kl)));
      }
      if (per_agent.size() < 2) continue;
      const std::string name = c.algo + " " + c.env + " " + batch;
      const std::size_t n_stats = per_agent.front().size();
      for (std::size_t s = 0; s < n_stats; ++s) {
        std::vector<double> all;
        for (const auto& a : per_agent) {
          if (std::isfinite(a[s])) all.push_back(a[s]);
        }
        if (all.size() < 2) continue;
        Tally& t = tallies.at(std::string("trust region, ") + kStatNames[s], o.study, name,
                              st::mean_of(all));
        for (int r = 0; r < o.datasets; ++r) {
          const std::uint64_t seed =
              derive_seed(o.seed, o.study + "/trust-region/" + name + "/" + std::to_string(s) +
                                      "/" + std::to_string(r));
          Rng rng(seed);
          std::vector<double> v(all.size());
          for (double& x : v) x = all[static_cast<std::size_t>(rng.below(all.size()))];
          if (s < 2) {  // the two shares: the report's Wilson interval over agents
            const st::ProportionCi w = st::share_mean_ci(v, o.confidence);
            t.add(w.lo, w.hi);
            continue;
          }
          st::BootstrapParams p;
          p.resamples = o.resamples;
          p.confidence = o.confidence;
          p.seed = derive_seed(seed, "ci");
          const st::MeanCi ci = st::bootstrap_mean_ci(v, p);
          t.add(ci.lo, ci.hi);
        }
      }
    }
  }
}

}  // namespace

void simulate_runs(const RunCoverageOptions& o, Tallies& tallies) {
  const std::vector<Cell> cells = read_cells(o);
  if (o.curves) simulate_curves(o, cells, tallies);
  if (o.trust_region) simulate_trust_region(o, cells, tallies);
}

}  // namespace codelevel::bench
