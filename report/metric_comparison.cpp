#include "report/metric_comparison.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace codelevel::report {

std::string metric_display_name(const std::string& metric) {
  return metric == "aai" ? "AAI" : "ACLI";
}

const CellSummary* MetricCells::of(const std::string& algo) const {
  if (algo == "ppo") return ppo;
  if (algo == "ppo-m") return ppo_m;
  if (algo == "trpo") return trpo;
  if (algo == "trpo-plus") return trpo_plus;
  return nullptr;
}

std::array<std::pair<std::string, std::string>, 2> metric_contrasts(const std::string& metric) {
  if (metric == "aai") return {{{"ppo", "trpo-plus"}, {"ppo-m", "trpo"}}};
  if (metric == "acli") return {{{"ppo", "ppo-m"}, {"trpo-plus", "trpo"}}};
  throw InputError("report: unknown metric '" + metric + "' (expected aai or acli)");
}

const stats::ArmSummary& MetricArms::of(const std::string& algo) const {
  if (algo == "ppo") return ppo;
  if (algo == "ppo-m") return ppo_m;
  if (algo == "trpo") return trpo;
  if (algo == "trpo-plus") return trpo_plus;
  throw InputError("report: unknown algorithm '" + algo + "' in a metric's cells");
}

MetricVsPaper metric_vs_paper(const std::string& metric, const MetricArms& ours,
                              const MetricArms& paper, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("report: the metric test's confidence must lie in (0, 1)");
  }
  const auto contrasts = metric_contrasts(metric);
  const double alpha = 1.0 - stats::sidak_level(confidence, 2);
  MetricVsPaper t;
  t.confidence = confidence;
  for (int i = 0; i < 2; ++i) {
    const auto& [a, b] = contrasts[i];
    const stats::WelchPower w =
        stats::welch_power(stats::contrast_arm(ours.of(a), ours.of(b)),
                           stats::contrast_arm(paper.of(a), paper.of(b)), alpha);
    ContrastVsPaper& c = t.contrasts[i];
    c.ours = ours.of(a).mean - ours.of(b).mean;
    c.paper = paper.of(a).mean - paper.of(b).mean;
    c.orientation = c.paper < 0.0 ? -1 : 1;
    c.diff = c.orientation * w.diff;
    c.lo = c.orientation > 0 ? w.ci_lo : -w.ci_hi;
    c.hi = c.orientation > 0 ? w.ci_hi : -w.ci_lo;
    c.se = w.se;
    c.df = w.df;
  }
  t.lo = std::min(t.contrasts[0].lo, t.contrasts[1].lo);
  t.hi = std::max(t.contrasts[0].hi, t.contrasts[1].hi);
  return t;
}

Verdict metric_vs_paper_verdict(const MetricVsPaper& t) {
  if (!std::isfinite(t.lo) || !std::isfinite(t.hi)) return Verdict::not_resolved;
  if (t.lo > 0.0) return Verdict::higher;
  if (t.hi < 0.0) return Verdict::lower;
  return Verdict::overlap;
}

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
