// codelevel_check_calibration --store REF.db [--study quick] [--agents 2,3,4,8] [--subsets 1000]
//     [--power-subsets 200] [--tolerance 0.15] [--shift -0.15] [--seed 1]
//
// The calibration of `report --check --reference-store` (report/regression_check.h) on a
// reference store: for each n, `subsets` times, n agents per cell drawn at random from the
// reference (without replacement, independently per cell) play "ours" and are checked against
// the same store, as `report --check --tolerance T --reference-store REF.db` checks them (the
// check leaves our runs out of the reference arm, so a subset is checked against the rest of
// the reference). Every such check is a check under H0 (ours and the reference's agents from one
// distribution), so its exit status 1 is a false alarm. The power: `power-subsets` further
// subsets whose every stored return (iterations and episodes, so every score definition) is
// moved by `shift` x |the reference cell's mean|, a synthetic shift of every cell, checked the
// same way (a detection is exit status 1). For comparison, each null subset is also decided by
// the rule the check used before (Welch's test of the subset against the whole reference cell,
// Holm over the cells at alpha, the tolerance judged by the cell's CI). Prints a Markdown table.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "report/cell_summary.h"
#include "report/regression_check.h"
#include "results/study_results.h"
#include "stats/multiple_testing.h"
#include "stats/power.h"
#include "stats/proportion_ci.h"
#include "stats/scores.h"

namespace cl = codelevel;

namespace {

struct Options {
  std::string store, study = "quick";
  std::vector<int> agents{2, 3, 4, 8};
  int subsets = 1000, power_subsets = 200;
  double tolerance = 0.15, shift = -0.15, confidence = 0.95;
  std::uint64_t seed = 1;
};

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    out.push_back(std::stoi(s.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw cl::InputError("option " + a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--store") {
      o.store = v;
    } else if (a == "--study") {
      o.study = v;
    } else if (a == "--agents") {
      o.agents = parse_list(v);
    } else if (a == "--subsets") {
      o.subsets = std::stoi(v);
    } else if (a == "--power-subsets") {
      o.power_subsets = std::stoi(v);
    } else if (a == "--tolerance") {
      o.tolerance = std::stod(v);
    } else if (a == "--shift") {
      o.shift = std::stod(v);
    } else if (a == "--seed") {
      o.seed = std::stoull(v);
    } else {
      throw cl::InputError("unknown option " + a);
    }
  }
  if (o.store.empty()) throw cl::InputError("--store is required");
  return o;
}

// A study's results with `n` agents per cell drawn from `ref` (by `rng`), their returns moved by
// shift x |the cell's reference mean| (none when shift is 0).
cl::results::StudyResults draw_subset(const cl::results::StudyResults& ref,
                                      const std::vector<cl::report::CellSummary>& ref_summaries,
                                      int n, double shift, cl::Rng& rng) {
  cl::results::StudyResults ours;
  ours.study = ref.study;
  ours.definition_from_store = ref.definition_from_store;
  ours.file_study = ref.file_study;
  ours.store_path = ref.store_path;
  for (std::size_t c = 0; c < ref.cells.size(); ++c) {
    const cl::results::CellResults& cell = ref.cells[c];
    cl::results::CellResults mine;
    mine.key = cell.key;
    mine.store_cell = cell.store_cell;
    std::vector<std::size_t> idx(cell.finished.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    const std::size_t take = std::min<std::size_t>(static_cast<std::size_t>(n), idx.size());
    for (std::size_t i = 0; i < take; ++i) {
      const std::size_t j = i + static_cast<std::size_t>(rng.below(idx.size() - i));
      std::swap(idx[i], idx[j]);
    }
    const double move = shift * std::abs(ref_summaries[c].mean.value_or(0.0));
    for (std::size_t i = 0; i < take; ++i) {
      cl::results::AgentRun run = cell.finished[idx[i]];
      if (move != 0.0) {
        for (double& r : run.mean_returns) {
          if (r != -1.0) r += move;
        }
        for (cl::results::StoredEpisode& e : run.episodes) e.ret += move;
      }
      mine.finished.push_back(std::move(run));
    }
    ours.cells.push_back(std::move(mine));
  }
  return ours;
}

// The former rule: Welch of ours against the whole reference cell, Holm at alpha, tolerance CI.
bool former_rule_alarm(const std::vector<cl::report::CellSummary>& ours,
                       const std::vector<cl::report::CellSummary>& ref, double tolerance,
                       double alpha) {
  std::vector<double> p;
  std::vector<bool> outside;
  for (std::size_t c = 0; c < ours.size(); ++c) {
    if (ours[c].scores.size() < 2 || ref[c].scores.size() < 2) continue;
    const cl::stats::WelchPower w =
        cl::stats::welch_power(cl::stats::arm_from_sample(ours[c].scores),
                               cl::stats::arm_from_sample(ref[c].scores), alpha, 0.8);
    const double delta = tolerance * std::abs(*ref[c].mean);
    p.push_back(w.p_value);
    outside.push_back(!(w.ci_lo > -delta && w.ci_hi < delta));
  }
  const std::vector<double> adjusted = cl::stats::holm_adjusted(p);
  for (std::size_t i = 0; i < adjusted.size(); ++i) {
    if (adjusted[i] < alpha && outside[i]) return true;
  }
  return false;
}

// Outcome counts of a batch of checks.
struct Tally {
  int checks = 0, alarms = 0, inconclusive = 0, omnibus_alarms = 0, former = 0;
  double power_sum = 0.0;
};

Tally run_batch(const Options& o, const cl::results::StudyResults& ref,
                const std::vector<cl::report::CellSummary>& ref_summaries, cl::stats::Score score,
                const cl::stats::BootstrapParams& boot, int n, int count, double shift) {
  Tally t;
  const double alpha = 1.0 - o.confidence;
  for (int s = 0; s < count; ++s) {
    cl::Rng rng(cl::derive_seed(o.seed, fmt::format("subset/{}/{}/{}", n, shift, s)));
    const cl::results::StudyResults ours = draw_subset(ref, ref_summaries, n, shift, rng);
    const std::vector<cl::report::CellSummary> mine =
        cl::report::summarize_cells(ours, score, boot);
    const cl::report::RegressionCheck check = cl::report::check_against_reference(
        mine, ours.study, ref_summaries, ref.study, o.store, o.tolerance, alpha,
        cl::report::FamilyWise::holm, boot.seed);
    const int status = cl::report::check_exit_status({&check});
    ++t.checks;
    t.alarms += status == 1;
    t.inconclusive += status == 4;
    t.omnibus_alarms +=
        check.omnibus && check.omnibus->outcome == cl::report::CheckOutcome::regression;
    t.power_sum += check.omnibus ? check.omnibus->power : 0.0;
    if (shift == 0.0) t.former += former_rule_alarm(mine, ref_summaries, o.tolerance, alpha);
  }
  return t;
}

std::string rate(int k, int n) {
  const cl::stats::ProportionCi ci = cl::stats::wilson_interval(k, n, 0.95);
  return fmt::format("{:.3f} [{:.3f}, {:.3f}]", ci.value, ci.lo, ci.hi);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse(argc, argv);
    const cl::results::StudyResults ref = cl::results::load_study_results(o.store, o.study);
    const cl::stats::Score score = cl::stats::parse_score(ref.study.score);
    const cl::stats::BootstrapParams boot;
    const std::vector<cl::report::CellSummary> ref_summaries =
        cl::report::summarize_cells(ref, score, boot);
    const double alpha = 1.0 - o.confidence;
    std::cout << fmt::format(
        "Calibration of report --check --tolerance {:g} --reference-store {} (study {}, score "
        "{}, alpha {:g}; subsets of the reference checked against it, our runs left out of its "
        "arm; seed {})\n\n",
        o.tolerance, o.store, o.study, ref.study.score, alpha, o.seed);
    std::cout << "| agents per cell | false alarms / subsets | rate [95% Wilson CI] | former rule "
                 "(Welch + Holm) | exit 4 (inconclusive) | detected, every cell "
              << fmt::format("{:+g}%", o.shift * 100.0)
              << " (synthetic shift) | omnibus power the check states (mean over the null subsets) "
                 "|\n|---|---|---|---|---|---|---|\n";
    for (int n : o.agents) {
      const Tally null = run_batch(o, ref, ref_summaries, score, boot, n, o.subsets, 0.0);
      const Tally alt = run_batch(o, ref, ref_summaries, score, boot, n, o.power_subsets, o.shift);
      std::cout << fmt::format(
          "| {} | {} / {} | {} | {} / {} ({:.3f}) | {} / {} | {} / {} ({}) | "
          "{:.3f} |\n",
          n, null.alarms, null.checks, rate(null.alarms, null.checks), null.former, null.checks,
          static_cast<double>(null.former) / null.checks, null.inconclusive, null.checks,
          alt.alarms, alt.checks, rate(alt.alarms, alt.checks),
          null.power_sum / std::max(1, null.checks));
      std::cout.flush();
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "codelevel_check_calibration: error: " << e.what() << "\n";
    return 2;
  }
}
