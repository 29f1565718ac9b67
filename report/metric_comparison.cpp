#include "report/metric_comparison.h"

#include <algorithm>
#include <cmath>

#include "common/algorithm_id.h"
#include "common/error.h"

namespace codelevel::report {

std::string metric_display_name(const std::string& metric) {
  return metric == "aai" ? "AAI" : "ACLI";
}

namespace {

// The member of a four-cell record (MetricCells, MetricArms) that holds algorithm `algo`, or
// nullptr for an id outside the paper's four.
template <class Record, class Member>
const Member* table_one_member(const Record& r, const std::string& algo) {
  const std::optional<AlgorithmId> id = find_algorithm_id(algo);
  if (!id) return nullptr;
  switch (*id) {
    case AlgorithmId::kPpo:
      return &r.ppo;
    case AlgorithmId::kPpoM:
      return &r.ppo_m;
    case AlgorithmId::kTrpo:
      return &r.trpo;
    case AlgorithmId::kTrpoPlus:
      return &r.trpo_plus;
    case AlgorithmId::kPpoNoClip:
      return nullptr;
  }
  return nullptr;
}

// The contrast a - b of two algorithms, as their ids.
std::pair<std::string, std::string> contrast(AlgorithmId a, AlgorithmId b) {
  return {algorithm_id_text(a), algorithm_id_text(b)};
}

}  // namespace

const CellSummary* MetricCells::of(const std::string& algo) const {
  const CellSummary* const* cell = table_one_member<MetricCells, const CellSummary*>(*this, algo);
  return cell ? *cell : nullptr;
}

std::array<std::pair<std::string, std::string>, 2> metric_contrasts(const std::string& metric) {
  using enum AlgorithmId;
  if (metric == "aai") return {contrast(kPpo, kTrpoPlus), contrast(kPpoM, kTrpo)};
  if (metric == "acli") return {contrast(kPpo, kPpoM), contrast(kTrpoPlus, kTrpo)};
  throw InputError("report: unknown metric '" + metric + "' (expected aai or acli)");
}

const stats::ArmSummary& MetricArms::of(const std::string& algo) const {
  const stats::ArmSummary* arm = table_one_member<MetricArms, stats::ArmSummary>(*this, algo);
  if (!arm) throw InputError("report: unknown algorithm '" + algo + "' in a metric's cells");
  return *arm;
}

double metric_pair_confidence(double confidence) { return 1.0 - (1.0 - confidence) / 2.0; }

namespace {

// The arm of |x| for a contrast arm x: the sign flipped to make the mean >= 0 (se and df kept).
stats::ArmSummary abs_arm(stats::ArmSummary x) {
  x.mean = std::abs(x.mean);
  return x;
}

// max_i min_j of `f` over the 2 x 2 pairs.
template <typename F>
double max_min(F f) {
  return std::max(std::min(f(0, 0), f(0, 1)), std::min(f(1, 0), f(1, 1)));
}

}  // namespace

MetricVsPaper metric_vs_paper(const std::string& metric, const MetricArms& ours,
                              const MetricArms& paper, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("report: the metric test's confidence must lie in (0, 1)");
  }
  const auto contrasts = metric_contrasts(metric);
  std::array<stats::ArmSummary, 2> c, d;
  for (int i = 0; i < 2; ++i) {
    const auto& [a, b] = contrasts[i];
    c[i] = abs_arm(stats::contrast_arm(ours.of(a), ours.of(b)));
    d[i] = abs_arm(stats::contrast_arm(paper.of(a), paper.of(b)));
  }
  MetricVsPaper t;
  t.confidence = confidence;
  t.pair_confidence = metric_pair_confidence(confidence);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      const stats::WelchPower w = stats::welch_power(c[i], d[j], 1.0 - t.pair_confidence);
      t.pairs[i][j] = PairVsPaper{c[i].mean, d[j].mean, w.diff, w.ci_lo, w.ci_hi, w.se, w.df};
    }
  }
  t.diff = max_min([&](int i, int j) { return t.pairs[i][j].diff; });
  t.lo = max_min([&](int i, int j) { return t.pairs[i][j].lo; });
  t.hi = max_min([&](int i, int j) { return t.pairs[i][j].hi; });
  return t;
}

stats::Interval metric_vs_paper_contrastwise(const std::string& metric, const MetricArms& ours,
                                             const MetricArms& paper, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("report: the metric test's confidence must lie in (0, 1)");
  }
  const auto contrasts = metric_contrasts(metric);
  const double alpha = 1.0 - stats::sidak_level(confidence, 2);
  std::array<double, 2> lo{}, hi{};
  for (int i = 0; i < 2; ++i) {
    const auto& [a, b] = contrasts[i];
    const stats::ArmSummary p = stats::contrast_arm(paper.of(a), paper.of(b));
    const stats::WelchPower w =
        stats::welch_power(stats::contrast_arm(ours.of(a), ours.of(b)), p, alpha);
    lo[i] = p.mean < 0.0 ? -w.ci_hi : w.ci_lo;
    hi[i] = p.mean < 0.0 ? -w.ci_lo : w.ci_hi;
  }
  return {std::min(lo[0], lo[1]), std::max(hi[0], hi[1])};
}

Verdict difference_verdict(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return Verdict::not_resolved;
  if (lo > 0.0) return Verdict::higher;
  if (hi < 0.0) return Verdict::lower;
  return Verdict::overlap;
}

Verdict metric_vs_paper_verdict(const MetricVsPaper& t) { return difference_verdict(t.lo, t.hi); }

Verdict metric_verdict(const stats::StatCi& ours, double printed) {
  if (!std::isfinite(ours.lo) || !std::isfinite(ours.hi) || !std::isfinite(printed)) {
    return Verdict::not_resolved;
  }
  if (ours.lo > printed) return Verdict::higher;
  if (ours.hi < printed) return Verdict::lower;
  return Verdict::overlap;
}

int metrics_compared(const std::vector<MetricRow>& metrics) {
  int n = 0;
  for (const MetricRow& m : metrics) n += m.verdict != Verdict::not_resolved;
  return n;
}

std::optional<MetricDifference> metric_difference(const MetricRow& row, const MetricCells& cells,
                                                  const stats::PaperTable& paper, double alpha) {
  if (row.verdict != Verdict::higher && row.verdict != Verdict::lower) return std::nullopt;
  const auto contrasts = metric_contrasts(row.metric);
  for (const auto& [a, b] : contrasts) {
    for (const std::string& algo : {a, b}) {
      const CellSummary* s = cells.of(algo);
      if (!s || !s->ci) return std::nullopt;  // a CI needs >= 2 agents
      if (!paper.results.count(algo) || !paper.results.at(algo).count(row.env)) {
        return std::nullopt;
      }
    }
  }
  MetricDifference d;
  d.row = row;
  for (int i = 0; i < 2; ++i) {
    const auto& [a, b] = contrasts[i];
    d.ours_contrasts[i] = std::abs(cells.of(a)->ci->mean - cells.of(b)->ci->mean);
    d.paper_contrasts[i] = std::abs(paper.cell(a, row.env).mean - paper.cell(b, row.env).mean);
  }
  d.paper_max = d.paper_contrasts[1] > d.paper_contrasts[0] ? 1 : 0;
  d.ours_max = d.ours_contrasts[1] > d.ours_contrasts[0] ? 1 : 0;
  std::string a = contrasts[d.paper_max].first;
  std::string b = contrasts[d.paper_max].second;
  if (paper.cell(a, row.env).mean < paper.cell(b, row.env).mean) std::swap(a, b);
  stats::ArmSummary ours_arms[2];
  stats::ArmSummary paper_arms[2];
  int i = 0;
  for (const std::string& algo : {a, b}) {
    const CellSummary& s = *cells.of(algo);
    const stats::PaperCell& p = paper.cell(algo, row.env);
    const std::optional<PaperComparison> vs = compare_cell_with_paper(s, p);
    if (!vs) return std::nullopt;
    d.parts[i] = ContrastPart{algo, i == 0 ? 1 : -1, s, *vs};
    ours_arms[i] = stats::arm_from_sample(s.scores);
    paper_arms[i] = stats::paper_cell_arm(paper, p);
    ++i;
  }
  d.test = stats::welch_power(stats::contrast_arm(ours_arms[0], ours_arms[1]),
                              stats::contrast_arm(paper_arms[0], paper_arms[1]), alpha);
  return d;
}

}  // namespace codelevel::report
