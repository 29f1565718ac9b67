#include "report/regression_check.h"
#include "results/run_identity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "report/diverged_run.h"
#include "stats/multiple_testing.h"
#include "stats/permutation_shift.h"

namespace codelevel::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The check of cell `s` before any comparison: its name and our mean, every number of the
// comparison NaN.
CellCheck uncompared(const CellSummary& s) {
  CellCheck c;
  c.cell = cell_string(s.cell->key);
  c.ours_mean = s.mean.value_or(kNaN);
  c.reference_mean = kNaN;
  c.tolerance = kNaN;
  c.power_at_tolerance = kNaN;
  c.adjusted_p = kNaN;
  c.min_detectable = kNaN;
  c.ours_sd = kNaN;
  return c;
}

// The verdict on our side alone, if it decides the cell: a diverged run (finished with a
// non-finite metric, or failed as diverged) or all runs failed is a regression; no agent, no score
// or fewer than 2 agents is inconclusive.
std::optional<CellCheck> own_side(const CellSummary& s) {
  CellCheck c = uncompared(s);
  if (s.excluded) {
    c.outcome = CheckOutcome::regression;
    c.reason.kind = CheckReason::diverged;
    c.reason.excluded = *s.excluded;
    return c;
  }
  if (std::vector<std::string> diverged = divergence_reasons(*s.cell); !diverged.empty()) {
    c.outcome = CheckOutcome::regression;
    c.reason.kind = CheckReason::diverged_failed;
    c.reason.agents = s.cell->failed;
    c.reason.replicates = s.cell->failed_replicates;
    c.reason.failures = std::move(diverged);
    return c;
  }
  if (s.cell->finished.empty()) {
    if (s.cell->failed > 0) {
      c.outcome = CheckOutcome::regression;
      c.reason.kind = CheckReason::all_failed;
      c.reason.agents = s.cell->failed;
      c.reason.failures = s.cell->failure_reasons;
    } else {
      c.outcome = CheckOutcome::inconclusive;
      c.reason.kind = s.cell->unfinished > 0 ? CheckReason::none_finished : CheckReason::no_runs;
      c.reason.agents = s.cell->unfinished;
    }
    return c;
  }
  if (s.scores.size() < kMinAgentsForCi) {
    c.outcome = CheckOutcome::inconclusive;
    c.reason.kind = CheckReason::too_few_scores;
    c.reason.agents = static_cast<int>(s.scores.size());
    return c;
  }
  return std::nullopt;
}

// The check of a cell whose arms both exist; its outcome is decided with the rest of its family
// (decide_family).
CellCheck compare(const CellSummary& s, const stats::ArmSummary& reference,
                  double relative_tolerance, double alpha, double power) {
  CellCheck c;
  c.cell = cell_string(s.cell->key);
  c.ours_mean = *s.mean;
  c.reference_mean = reference.mean;
  c.tolerance = relative_tolerance * std::abs(reference.mean);
  const stats::ArmSummary ours = stats::arm_from_sample(s.scores);
  c.test = stats::welch_power(ours, reference, alpha, power);
  c.ours_sd = std::sqrt(ours.se2 * ours.n);
  c.reference_arm = reference;
  return c;
}

// Decides the outcome of every cell with both arms, as one family (regression_check.h).
void decide_family(RegressionCheck& r) {
  std::vector<double> p;
  for (const CellCheck& c : r.cells) p.push_back(c.test ? c.test->p_value : kNaN);
  r.family = stats::family_size(p);
  const bool holm = r.family_wise == FamilyWise::holm;
  const std::vector<double> adjusted = holm ? stats::holm_adjusted(p) : p;
  r.power_alpha = holm && r.family > 1 ? r.alpha / r.family : r.alpha;
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    CellCheck& c = r.cells[i];
    if (!c.test) continue;
    const stats::WelchPower& w = *c.test;
    c.adjusted_p = adjusted[i];
    c.min_detectable = stats::min_detectable_at(w.se, w.df, r.power_alpha, r.power);
    c.power_at_tolerance = stats::welch_power_at(c.tolerance, w.se, w.df, r.power_alpha);
    const bool detected = holm ? c.adjusted_p < r.alpha : (w.ci_lo > 0.0 || w.ci_hi < 0.0);
    c.outcome = classify(w, c.tolerance, detected, c.min_detectable);
    if (c.outcome == CheckOutcome::inconclusive) {
      c.agents_needed =
          stats::agents_to_detect(c.tolerance, c.ours_sd, c.reference_arm, r.power_alpha, r.power);
    }
    switch (c.outcome) {
      case CheckOutcome::regression:
        c.reason.kind = CheckReason::beyond_tolerance;
        c.reason.lower = w.diff < 0;
        break;
      case CheckOutcome::consistent:
        c.reason.kind = CheckReason::within_tolerance;
        break;
      case CheckOutcome::inconclusive:
        c.reason.kind = CheckReason::underpowered;
        break;
    }
  }
}

// The check of a cell against a reference store's independent agents `reference` (at least 2);
// its outcome is decided with the rest of its family (decide_permutation_family).
CellCheck compare_permutation(const CellSummary& s, const std::vector<double>& reference,
                              int left_out, double relative_tolerance, std::uint64_t seed) {
  CellCheck c;
  c.cell = cell_string(s.cell->key);
  c.ours_mean = *s.mean;
  c.reference_mean = stats::mean_of(reference);
  c.tolerance = relative_tolerance * std::abs(c.reference_mean);
  c.reference_arm = stats::arm_from_sample(reference);
  const stats::ArmSummary ours = stats::arm_from_sample(s.scores);
  c.ours_sd = std::sqrt(ours.se2 * ours.n);
  PermutationCell p;
  p.test = stats::permutation_test(s.scores, reference, kCheckPermutations,
                                   cell_seed(seed, "check/" + c.cell));
  p.reference_left_out = left_out;
  c.permutation = std::move(p);
  return c;
}

// The omnibus of the cells with a permutation test (regression_check.h).
OmnibusCheck decide_omnibus(const RegressionCheck& r, double level) {
  std::vector<const stats::PermutationTest*> tests;
  std::vector<double> means;
  for (const CellCheck& c : r.cells) {
    if (!c.permutation) continue;
    tests.push_back(&c.permutation->test);
    means.push_back(std::abs(c.reference_mean));
  }
  OmnibusCheck o;
  o.alpha = level;
  o.test = stats::combine_permutation_tests(tests);
  double scale = 0.0;
  for (std::size_t k = 0; k < tests.size(); ++k) scale += o.test.weights[k] * means[k];
  const double rho = r.relative_tolerance;
  if (o.test.tests == 0 || !(scale > 0.0)) {
    o.outcome = CheckOutcome::inconclusive;
    o.reason = OmnibusReason::no_spread;
    o.shift = o.ci_lo = o.ci_hi = o.power = kNaN;
    return o;
  }
  o.shift = o.test.statistic / scale;
  const double c = stats::shift_critical(o.test.null, r.alpha) / scale;
  o.ci_lo = o.shift - c;
  o.ci_hi = o.shift + c;
  o.power = std::min(stats::shift_power(o.test.null, rho * scale, level),
                     stats::shift_power(o.test.null, -rho * scale, level));
  const bool detected = o.test.p_value < level;
  const bool within = o.ci_lo > -rho && o.ci_hi < rho;
  if (detected && !within) {
    o.outcome = CheckOutcome::regression;
    o.reason = OmnibusReason::beyond_tolerance;
    o.lower = o.shift < 0;
  } else if (o.power >= r.power) {
    o.outcome = CheckOutcome::consistent;
    o.reason = OmnibusReason::within_tolerance;
  } else {
    o.outcome = CheckOutcome::inconclusive;
    o.reason = OmnibusReason::underpowered;
  }
  return o;
}

// Decides the outcome of every cell with a permutation test, as one family, and of all of them
// together (regression_check.h).
void decide_permutation_family(RegressionCheck& r) {
  std::vector<double> p;
  for (const CellCheck& c : r.cells)
    p.push_back(c.permutation ? c.permutation->test.p_value : kNaN);
  r.family = stats::family_size(p);
  const bool holm = r.family_wise == FamilyWise::holm;
  const std::vector<double> adjusted = holm ? stats::holm_adjusted(p) : p;
  r.cell_alpha = holm ? r.alpha / 2.0 : r.alpha;
  r.power_alpha = holm && r.family > 1 ? r.cell_alpha / r.family : r.cell_alpha;
  for (std::size_t i = 0; i < r.cells.size(); ++i) {
    CellCheck& c = r.cells[i];
    if (!c.permutation) continue;
    PermutationCell& pc = *c.permutation;
    const std::vector<double>& null = pc.test.null_diffs;
    const double crit = stats::shift_critical(null, r.alpha);
    pc.ci_lo = pc.test.diff - crit;
    pc.ci_hi = pc.test.diff + crit;
    c.adjusted_p = adjusted[i];
    c.min_detectable = stats::shift_min_detectable(null, r.power_alpha, r.power);
    c.power_at_tolerance = std::min(stats::shift_power(null, c.tolerance, r.power_alpha),
                                    stats::shift_power(null, -c.tolerance, r.power_alpha));
    const bool detected = c.adjusted_p < r.cell_alpha;
    const bool within = pc.ci_lo > -c.tolerance && pc.ci_hi < c.tolerance;
    if (detected && !within) {
      c.outcome = CheckOutcome::regression;
      c.reason.kind = CheckReason::beyond_tolerance;
      c.reason.lower = pc.test.diff < 0;
    } else {
      c.outcome = CheckOutcome::consistent;
      c.reason.kind = CheckReason::none_detected;
    }
  }
  if (r.family > 0) r.omnibus = decide_omnibus(r, holm ? r.alpha / 2.0 : r.alpha);
}

// An inconclusive cell that is not compared, for `reason`.
CellCheck not_comparable(const CellSummary& s, CheckWhy reason) {
  CellCheck c = uncompared(s);
  c.outcome = CheckOutcome::inconclusive;
  c.reason = std::move(reason);
  return c;
}

// An inconclusive cell that is not compared, for a reason without numbers.
CellCheck not_comparable(const CellSummary& s, CheckReason kind) {
  CheckWhy why;
  why.kind = kind;
  return not_comparable(s, std::move(why));
}

// The tasks of `a` that `b` lacks, in `a`'s order.
std::vector<std::string> env_list_difference(const std::vector<std::string>& a,
                                             const std::vector<std::string>& b) {
  std::vector<std::string> out;
  for (const std::string& x : a) {
    if (std::find(b.begin(), b.end(), x) == b.end()) out.push_back(x);
  }
  return out;
}

// Notes `kind` naming `envs`, if there are any.
void note_envs(RegressionCheck& r, ProtocolNoteKind kind, std::vector<std::string> envs) {
  if (envs.empty()) return;
  ProtocolNote n;
  n.kind = kind;
  n.envs = std::move(envs);
  r.protocol_notes.push_back(std::move(n));
}

}  // namespace

std::vector<double> independent_reference_scores(const CellSummary& ours,
                                                 const CellSummary& reference, int* left_out) {
  const auto shared = [&](const AgentRun& x) {
    return std::any_of(
        ours.cell->finished.begin(), ours.cell->finished.end(), [&](const AgentRun& a) {
          return a.run_id == x.run_id || (a.config_hash == x.config_hash && a.seed == x.seed);
        });
  };
  std::vector<double> out;
  int dropped = 0;
  for (std::size_t i = 0; i < reference.scores.size(); ++i) {
    if (shared(*reference.score_runs[i])) {
      ++dropped;
    } else {
      out.push_back(reference.scores[i]);
    }
  }
  if (left_out != nullptr) *left_out = dropped;
  return out;
}

std::string check_outcome_id(CheckOutcome o) {
  switch (o) {
    case CheckOutcome::consistent:
      return "consistent";
    case CheckOutcome::regression:
      return "regression";
    case CheckOutcome::inconclusive:
      return "inconclusive";
  }
  return "";
}

int RegressionCheck::count(CheckOutcome o) const {
  return static_cast<int>(std::count_if(cells.begin(), cells.end(),
                                        [o](const CellCheck& c) { return c.outcome == o; }));
}

std::string family_wise_id(FamilyWise f) { return f == FamilyWise::holm ? "holm" : "none"; }

FamilyWise parse_family_wise(const std::string& id) {
  if (id == "holm") return FamilyWise::holm;
  if (id == "none") return FamilyWise::none;
  throw InputError("unknown family-wise correction '" + id + "' (expected holm or none)");
}

CheckOutcome classify(const stats::WelchPower& w, double tolerance) {
  return classify(w, tolerance, w.ci_lo > 0.0 || w.ci_hi < 0.0, w.min_detectable);
}

CheckOutcome classify(const stats::WelchPower& w, double tolerance, bool detected,
                      double min_detectable) {
  const bool within = w.ci_lo > -tolerance && w.ci_hi < tolerance;
  if (detected && !within) return CheckOutcome::regression;
  return min_detectable <= tolerance ? CheckOutcome::consistent : CheckOutcome::inconclusive;
}

RegressionCheck check_against_paper(const std::vector<CellSummary>& ours,
                                    const std::vector<std::optional<stats::PaperCell>>& paper_cells,
                                    const Study& study, const stats::PaperTable& paper,
                                    double relative_tolerance, double alpha,
                                    FamilyWise family_wise) {
  RegressionCheck r;
  r.against = CheckReference::paper;
  r.reference_name = paper.source;
  r.relative_tolerance = relative_tolerance;
  r.alpha = alpha;
  r.family_wise = family_wise;
  if (paper.steps && *paper.steps != study.steps) {
    r.protocol_differences.push_back({study.steps, *paper.steps});
  } else if (!paper.steps) {
    r.protocol_notes.push_back({.kind = ProtocolNoteKind::budget_unstated});
  }
  note_envs(r, ProtocolNoteKind::envs_missing, env_list_difference(study.envs, paper.envs));
  note_envs(r, ProtocolNoteKind::envs_extra, env_list_difference(paper.envs, study.envs));
  r.protocol_notes.push_back({.kind = ProtocolNoteKind::score_unstated});
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const CellSummary& s = ours[i];
    if (auto own = own_side(s)) {
      r.cells.push_back(*own);
      continue;
    }
    if (!paper_cells[i]) {
      r.cells.push_back(not_comparable(s, CheckReason::no_paper_value));
      continue;
    }
    if (!r.protocol_differences.empty()) {
      r.cells.push_back(not_comparable(s, CheckReason::protocol_differs));
      continue;
    }
    r.cells.push_back(compare(s, stats::paper_cell_arm(paper, *paper_cells[i]), relative_tolerance,
                              alpha, r.power));
  }
  decide_family(r);
  return r;
}

namespace {

// The cell's permutation test against the reference agents independent of ours
// (independent_reference_scores), or not comparable when fewer than 2 are.
CellCheck compare_independent(const CellSummary& s, const CellSummary& ref,
                              double relative_tolerance, std::uint64_t seed) {
  int left_out = 0;
  const std::vector<double> independent = independent_reference_scores(s, ref, &left_out);
  if (independent.size() < kMinAgentsForCi) {
    CheckWhy why;
    why.kind = CheckReason::too_few_reference;
    why.agents = static_cast<int>(independent.size());
    why.left_out = left_out;
    return not_comparable(s, std::move(why));
  }
  return compare_permutation(s, independent, left_out, relative_tolerance, seed);
}

}  // namespace

RegressionCheck check_against_reference(const std::vector<CellSummary>& ours, const Study& study,
                                        const std::vector<CellSummary>& reference,
                                        const Study& reference_study, const std::string& label,
                                        double relative_tolerance, double alpha,
                                        FamilyWise family_wise, std::uint64_t seed) {
  RegressionCheck r;
  r.permutation = true;
  r.against = CheckReference::store;
  r.reference_name = label;
  r.relative_tolerance = relative_tolerance;
  r.alpha = alpha;
  r.family_wise = family_wise;
  if (study.steps != reference_study.steps) {
    r.protocol_differences.push_back({study.steps, reference_study.steps});
  }
  note_envs(r, ProtocolNoteKind::envs_missing,
            env_list_difference(study.envs, reference_study.envs));
  note_envs(r, ProtocolNoteKind::envs_extra, env_list_difference(reference_study.envs, study.envs));
  if (study.score != reference_study.score) {
    r.protocol_notes.push_back({.kind = ProtocolNoteKind::score_differs,
                                .score = study.score,
                                .reference_score = reference_study.score});
  }
  for (const CellSummary& s : ours) {
    if (auto own = own_side(s)) {
      r.cells.push_back(*own);
      continue;
    }
    const CellSummary* ref = nullptr;
    for (const CellSummary& x : reference) {
      if (x.cell->key == s.cell->key) ref = &x;
    }
    if (ref == nullptr || ref->cell->finished.empty()) {
      r.cells.push_back(not_comparable(s, CheckReason::no_reference_agents));
      continue;
    }
    if (ref->excluded) {
      CheckWhy why;
      why.kind = CheckReason::reference_excluded;
      why.excluded = *ref->excluded;
      r.cells.push_back(not_comparable(s, std::move(why)));
      continue;
    }
    if (!r.protocol_differences.empty()) {
      r.cells.push_back(not_comparable(s, CheckReason::protocol_differs));
      continue;
    }
    // Runs of another implementation (codelevel convert) have no configuration of ours: their
    // cell is compared with the reference's as one implementation with another, at the same
    // budget (checked above), and the check says so.
    const bool foreign = std::all_of(
        s.cell->finished.begin(), s.cell->finished.end(),
        [](const AgentRun& a) { return results::is_foreign_version(a.numerics_version); });
    if (foreign) {
      r.protocol_notes.push_back(
          {.kind = ProtocolNoteKind::foreign_runs, .cell = cell_string(s.cell->key)});
      r.cells.push_back(compare_independent(s, *ref, relative_tolerance, seed));
      continue;
    }
    std::vector<std::string> ours_hashes, ref_hashes;
    for (const AgentRun& a : s.cell->finished) ours_hashes.push_back(a.config_hash);
    for (const AgentRun& a : ref->cell->finished) ref_hashes.push_back(a.config_hash);
    std::sort(ours_hashes.begin(), ours_hashes.end());
    ours_hashes.erase(std::unique(ours_hashes.begin(), ours_hashes.end()), ours_hashes.end());
    std::sort(ref_hashes.begin(), ref_hashes.end());
    ref_hashes.erase(std::unique(ref_hashes.begin(), ref_hashes.end()), ref_hashes.end());
    if (ours_hashes != ref_hashes) {
      CheckWhy why;
      why.kind = CheckReason::configuration_differs;
      why.ours_hashes = std::move(ours_hashes);
      why.reference_hashes = std::move(ref_hashes);
      r.cells.push_back(not_comparable(s, std::move(why)));
      r.cells.back().configuration_differs = true;
      continue;
    }
    r.cells.push_back(compare_independent(s, *ref, relative_tolerance, seed));
  }
  decide_permutation_family(r);
  return r;
}

int check_exit_status(const std::vector<const RegressionCheck*>& checks) {
  bool inconclusive = false, other_configuration = false;
  for (const RegressionCheck* c : checks) {
    if (c->count(CheckOutcome::regression) > 0) return 1;
    if (c->omnibus && c->omnibus->outcome == CheckOutcome::regression) return 1;
    inconclusive = inconclusive || c->count(CheckOutcome::inconclusive) > 0 ||
                   (c->omnibus && c->omnibus->outcome == CheckOutcome::inconclusive);
    for (const CellCheck& cell : c->cells) {
      other_configuration = other_configuration || cell.configuration_differs;
    }
  }
  if (other_configuration) return 5;
  return inconclusive ? 4 : 0;
}

}  // namespace codelevel::report
