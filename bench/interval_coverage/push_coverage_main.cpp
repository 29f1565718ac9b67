// codelevel_push_coverage --scores table2/scores.csv [--scores table3/scores.csv]
//     [--other-agents 16,32,80] [--datasets 1000] [--resamples 1000] [--confidence 0.95]
//     [--alpha 0.05] [--spread 2] [--shifts 0.5,1] [--seed 1] [--acli-env Walker2d-v2]
//     [--acli-pairs ppo:ppo-m,trpo-plus:trpo] [--acli-shift 432]
// The push study's interval coverage and verdict error rates (push_coverage.h), as two Markdown
// tables: per (row, cell, other-arm size) the rate, and the Holm family's rows.
#include <cmath>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "bench/interval_coverage/push_coverage.h"

namespace cb = codelevel::bench;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');) out.push_back(x);
  return out;
}

cb::PushCoverageOptions parse(int argc, char** argv) {
  cb::PushCoverageOptions o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw std::invalid_argument("missing value after " + a);
    const std::string v = argv[++i];
    if (a == "--scores") {
      o.scores.push_back(v);
    } else if (a == "--other-agents") {
      o.other_agents.clear();
      for (const auto& x : split(v)) o.other_agents.push_back(std::stoi(x));
    } else if (a == "--datasets") {
      o.datasets = std::stoi(v);
    } else if (a == "--resamples") {
      o.resamples = std::stoi(v);
    } else if (a == "--confidence") {
      o.confidence = std::stod(v);
    } else if (a == "--alpha") {
      o.alpha = std::stod(v);
    } else if (a == "--spread") {
      o.spread = std::stod(v);
    } else if (a == "--shifts") {
      o.shifts.clear();
      for (const auto& x : split(v)) o.shifts.push_back(std::stod(x));
    } else if (a == "--seed") {
      o.seed = std::stoull(v);
    } else if (a == "--acli-env") {
      o.acli_env = v;
    } else if (a == "--acli-pairs") {
      o.acli_pairs.clear();
      for (const auto& x : split(v)) {
        const std::size_t colon = x.find(':');
        if (colon == std::string::npos) throw std::invalid_argument("--acli-pairs: a:b,c:d");
        o.acli_pairs.emplace_back(x.substr(0, colon), x.substr(colon + 1));
      }
    } else if (a == "--acli-shift") {
      o.acli_shift = std::stod(v);
    } else {
      throw std::invalid_argument("unknown option " + a);
    }
  }
  if (o.scores.empty()) throw std::invalid_argument("--scores is required");
  return o;
}

std::string fmt_value(double v) {
  if (std::isnan(v)) return "-";
  return std::abs(v) >= 10.0 ? fmt::format("{:.0f}", v) : fmt::format("{:.3g}", v);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const cb::PushCoverageOptions o = parse(argc, argv);
    cb::Tallies tallies;
    std::vector<std::string> holm;
    cb::simulate_push(o, tallies, holm);
    std::cout << "| row | cell | other agents | truth | nominal | rate | binomial se | data sets "
                 "| mean width |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const cb::Tally& t : tallies.rows()) {
      const double p = static_cast<double>(t.hits) / t.total;
      std::cout << fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3f} | {} | {} |\n", t.kind,
                               t.study, t.target, fmt_value(t.truth), t.note, p,
                               std::sqrt(p * (1.0 - p) / t.total), t.total,
                               std::isnan(t.truth) ? "-" : fmt_value(t.width_sum / t.total));
    }
    std::cout << "\n| other agents | Holm family (alpha " << o.alpha
              << ") | rate |\n|---|---|---|\n";
    for (const std::string& line : holm) std::cout << line << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "codelevel_push_coverage: " << e.what() << "\n";
    return 2;
  }
}
