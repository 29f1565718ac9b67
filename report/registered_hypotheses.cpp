#include "report/registered_hypotheses.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "common/error.h"
#include "report/cell_summary.h"
#include "report/text_format.h"
#include "stats/multiple_testing.h"
#include "stats/scores.h"

namespace codelevel::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The finite scores of `cell`'s agents whose replicate is in [from, to).
std::vector<double> group_scores(const CellResults* cell, stats::Score score, int from, int to) {
  std::vector<double> out;
  if (cell == nullptr) return out;
  for (const AgentRun& run : cell->finished) {
    if (run.replicate < from || run.replicate >= to) continue;
    const double v = agent_score(run, score);
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

// The held-out agents of `cell` (replicates in [from, to)) that cannot enter the test: each failed
// run, and each finished agent without a finite score.
std::vector<std::string> lost_agents(const std::string& name, const CellResults* cell,
                                     stats::Score score, int from, int to) {
  std::vector<std::string> out;
  if (cell == nullptr) return out;
  for (int replicate : cell->failed_replicates) {
    if (replicate >= from && replicate < to) {
      out.push_back(fmt::format("{} replicate {} failed", name, replicate));
    }
  }
  for (const AgentRun& run : cell->finished) {
    if (run.replicate < from || run.replicate >= to) continue;
    if (!std::isfinite(agent_score(run, score))) {
      out.push_back(fmt::format("{} replicate {} has no finite score", name, run.replicate));
    }
  }
  return out;
}

AgentGroup group_of(const std::vector<double>& scores) {
  AgentGroup g;
  g.n = static_cast<int>(scores.size());
  if (!scores.empty()) g.mean = stats::mean_of(scores);
  return g;
}

// Mean over cells of (group mean / paper mean - 1), if every cell has the group.
std::optional<double> relative(const std::vector<HypothesisCell>& cells,
                               AgentGroup HypothesisCell::*group) {
  double sum = 0.0;
  for (const HypothesisCell& c : cells) {
    const AgentGroup& g = c.*group;
    if (!g.mean || c.paper.mean == 0.0) return std::nullopt;
    sum += *g.mean / c.paper.mean - 1.0;
  }
  return cells.empty() ? std::nullopt : std::optional<double>(sum / cells.size());
}

// The difference of a group's two cell means, if both cells have the group.
std::optional<double> difference(const HypothesisCell& a, const HypothesisCell& b,
                                 AgentGroup HypothesisCell::*group) {
  const AgentGroup& ga = a.*group;
  const AgentGroup& gb = b.*group;
  if (!ga.mean || !gb.mean) return std::nullopt;
  return *ga.mean - *gb.mean;
}

// The contrast cells[0] - cells[1] of a hypothesis per group, and its test (in direction `above`)
// once both cells have all their held-out agents; `held` is each cell's held-out scores.
HypothesisContrast contrast_of(const std::vector<HypothesisCell>& cells,
                               const std::vector<std::vector<double>>& held,
                               const stats::PaperTable& paper, bool above, double alpha) {
  const HypothesisCell& a = cells[0];
  const HypothesisCell& b = cells[1];
  const auto algo_env = [](const std::string& cell) {
    const std::size_t slash = cell.find('/');
    return std::pair{cell.substr(0, slash), cell.substr(slash + 1)};
  };
  const auto [algo_a, env_a] = algo_env(a.cell);
  const auto [algo_b, env_b] = algo_env(b.cell);
  HypothesisContrast c;
  c.label = algo_display_name(algo_a) + (env_a == env_b ? "" : " " + env_a) + " - " +
            algo_display_name(algo_b) + " " + env_b;
  c.paper = a.paper.mean - b.paper.mean;
  c.suggested = difference(a, b, &HypothesisCell::suggested);
  c.held_out = difference(a, b, &HypothesisCell::held_out);
  c.later = difference(a, b, &HypothesisCell::later);
  if (!a.test || !b.test) return c;
  const stats::ArmSummary ours =
      stats::contrast_arm(stats::arm_from_sample(held[0]), stats::arm_from_sample(held[1]));
  const stats::ArmSummary theirs = stats::contrast_arm(stats::paper_cell_arm(paper, a.paper),
                                                       stats::paper_cell_arm(paper, b.paper));
  c.test = stats::welch_power(ours, theirs, alpha);
  c.p = stats::one_sided_p(c.test->diff, c.test->se, c.test->df, above);
  return c;
}

HypothesisResult test_one(const StudyResults& results, const HypothesisDeclaration& h,
                          const stats::PaperTable& paper, double alpha) {
  HypothesisResult r;
  r.declaration = h;
  r.alpha = alpha;
  const int from = h.held_out_from, to = h.held_out_from + h.held_out_agents;
  std::vector<std::string> short_cells;
  std::vector<std::string> lost;
  std::vector<std::vector<double>> held_scores;  // per cell, its held-out agents' scores
  for (const std::string& name : h.cells) {
    const std::size_t slash = name.find('/');
    const std::string algo = name.substr(0, slash), env = name.substr(slash + 1);
    HypothesisCell c;
    c.cell = name;
    try {
      c.paper = paper.cell(algo, env);
    } catch (const InputError& e) {
      throw InputError("study " + results.file_study.source + ": [report] hypothesis '" + h.id +
                       "': cell '" + name + "' has no paper value (" + e.what() + ")");
    }
    const CellResults* cell = results.find(algo, env);
    const std::vector<double> held = group_scores(cell, h.score, from, to);
    for (std::string& l : lost_agents(name, cell, h.score, from, to)) lost.push_back(std::move(l));
    c.suggested = group_of(group_scores(cell, h.score, 0, from));
    c.held_out = group_of(held);
    c.later = group_of(group_scores(cell, h.score, to, std::numeric_limits<int>::max()));
    if (c.held_out.n < h.held_out_agents) {
      short_cells.push_back(fmt::format("{} has {} of {}", name, c.held_out.n, h.held_out_agents));
    } else {
      const stats::ArmSummary ours = stats::arm_from_sample(held);
      c.test = stats::welch_power(ours, stats::paper_cell_arm(paper, c.paper), alpha);
      // In a contrast cells[0] - cells[1], the second cell moves the difference the other way.
      const bool above = h.contrast && !r.cells.empty() ? !h.above : h.above;
      c.p = stats::one_sided_p(c.test->diff, c.test->se, c.test->df, above);
    }
    r.cells.push_back(std::move(c));
    held_scores.push_back(held);
  }
  if (h.contrast) {
    r.contrast = contrast_of(r.cells, held_scores, paper, h.above, alpha);
    const HypothesisContrast& c = *r.contrast;
    if (c.paper != 0.0) {
      if (c.suggested) r.suggested_relative = (*c.suggested - c.paper) / std::abs(c.paper);
      if (c.held_out) r.held_out_relative = (*c.held_out - c.paper) / std::abs(c.paper);
    }
  } else {
    r.suggested_relative = relative(r.cells, &HypothesisCell::suggested);
    r.held_out_relative = relative(r.cells, &HypothesisCell::held_out);
  }
  if (paper.steps && *paper.steps != results.study.steps) {
    r.status = HypothesisStatus::not_comparable;
    r.reason = fmt::format("the study's budget is {} env steps per agent, the paper's {}",
                           results.study.steps, *paper.steps);
    return r;
  }
  if (!lost.empty()) {
    std::string list;
    for (const std::string& l : lost) list += (list.empty() ? "" : ", ") + l;
    r.status = HypothesisStatus::not_testable;
    r.reason = fmt::format(
        "held-out agents lost: {}; the registration fixed replicates {}-{}, so the test cannot "
        "run as registered",
        list, from, to - 1);
    return r;
  }
  if (short_cells.empty()) {
    std::vector<double> p;
    if (r.contrast) {
      p.push_back(*r.contrast->p);
    } else {
      for (const HypothesisCell& c : r.cells) p.push_back(*c.p);
    }
    r.combined = stats::stouffer(p);
  } else {
    std::string list;
    for (const std::string& s : short_cells) list += (list.empty() ? "" : ", ") + s;
    r.reason =
        fmt::format("waiting for held-out agents (replicates {}-{}): {}", from, to - 1, list);
  }
  return r;
}

}  // namespace

const char* hypothesis_status_name(HypothesisStatus status) {
  switch (status) {
    case HypothesisStatus::pending:
      return "pending";
    case HypothesisStatus::confirmed:
      return "confirmed";
    case HypothesisStatus::not_confirmed:
      return "not confirmed";
    case HypothesisStatus::not_comparable:
      return "not comparable";
    case HypothesisStatus::not_testable:
      return "not testable";
  }
  return "?";
}

std::vector<HypothesisResult> test_hypotheses(const StudyResults& results,
                                              const std::vector<HypothesisDeclaration>& declared,
                                              const stats::PaperTable& paper, double alpha) {
  std::vector<HypothesisResult> out;
  for (const HypothesisDeclaration& h : declared) out.push_back(test_one(results, h, paper, alpha));
  // Each family (the hypotheses with the same declared `family`) is decided on its own.
  std::vector<std::string> families;
  for (const HypothesisDeclaration& h : declared) {
    if (std::find(families.begin(), families.end(), h.family) == families.end()) {
      families.push_back(h.family);
    }
  }
  for (const std::string& name : families) {
    // A hypothesis that lost held-out agents leaves its family: the others are adjusted without it.
    std::vector<HypothesisResult*> members;
    for (HypothesisResult& r : out) {
      if (r.declaration.family == name && r.status != HypothesisStatus::not_testable) {
        members.push_back(&r);
      }
    }
    if (members.empty()) continue;
    bool all_testable = true;
    std::vector<double> p;
    for (HypothesisResult* r : members) {
      r->family = static_cast<int>(members.size());
      all_testable = all_testable && r->combined.has_value();
      p.push_back(r->combined ? r->combined->p : kNaN);
    }
    if (!all_testable) {
      for (HypothesisResult* r : members) {
        if (r->combined) {
          r->reason = "tested once every hypothesis of its family has its held-out agents";
        }
      }
      continue;
    }
    const std::vector<double> adjusted = stats::holm_adjusted(p);
    for (std::size_t i = 0; i < members.size(); ++i) {
      HypothesisResult& r = *members[i];
      r.adjusted_p = adjusted[i];
      r.status =
          adjusted[i] < alpha ? HypothesisStatus::confirmed : HypothesisStatus::not_confirmed;
    }
  }
  return out;
}

}  // namespace codelevel::report
