#include "report/registered_hypotheses.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "common/error.h"
#include "report/cell_summary.h"
#include "report/text_format.h"
#include "stats/multiple_testing.h"
#include "stats/scores.h"

namespace codelevel::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The store's start time of each run, by (cell, replicate) ("" where it has none).
using StartOf = std::map<std::pair<std::string, int>, std::string>;

// One held-out agent that was started: its cell, replicate and start ("" if not recorded).
struct StartedAgent {
  std::string cell;
  int replicate = 0;
  std::string started_at;
};

// The held-out agents of `h` that were started: each in `start_of`, and each finished or failed
// (started, at a time `start_of` may not know); by cell, then replicate.
std::vector<StartedAgent> started_held_out(const StudyResults& results,
                                           const HypothesisDeclaration& h,
                                           const StartOf& start_of) {
  std::vector<StartedAgent> out;
  for (const std::string& name : h.cells) {
    const std::size_t slash = name.find('/');
    const CellResults* cell = results.find(name.substr(0, slash), name.substr(slash + 1));
    std::set<int> trained;
    if (cell != nullptr) {
      for (const AgentRun& run : cell->finished) trained.insert(run.replicate);
      trained.insert(cell->failed_replicates.begin(), cell->failed_replicates.end());
    }
    for (int rep = h.held_out_from; rep < h.held_out_from + h.held_out_agents; ++rep) {
      const auto known = start_of.find({name, rep});
      if (known != start_of.end()) {
        out.push_back({name, rep, known->second});
      } else if (trained.count(rep)) {
        out.push_back({name, rep, ""});
      }
    }
  }
  return out;
}

// Why `declared[i]`'s family declaration is not honoured (kind none if it is, or none is
// declared): it is honoured only if its registered_at precedes the start of every held-out agent
// of it and of each hypothesis not registered after it, and every such start is on record.
FamilyNote family_note(const StudyResults& results,
                       const std::vector<HypothesisDeclaration>& declared, std::size_t i,
                       const StartOf& start_of) {
  const HypothesisDeclaration& h = declared[i];
  FamilyNote n{.family = h.family, .registered_at = h.registered_at};
  if (h.family.empty()) return n;
  if (h.registered_at.empty()) {
    n.kind = FamilyNoteKind::no_registered_at;
    return n;
  }
  std::set<std::pair<std::string, int>> seen;
  std::optional<StartedAgent> earliest;
  int unknown = 0;
  for (const HypothesisDeclaration& other : declared) {
    if (!other.registered_at.empty() && other.registered_at > h.registered_at) continue;
    for (StartedAgent& a : started_held_out(results, other, start_of)) {
      if (!seen.insert({a.cell, a.replicate}).second) continue;
      if (a.started_at.empty()) {
        ++unknown;
      } else if (!earliest || a.started_at < earliest->started_at) {
        earliest = std::move(a);
      }
    }
  }
  if (earliest && earliest->started_at < h.registered_at) {
    n.kind = FamilyNoteKind::started_before;
    n.cell = earliest->cell;
    n.replicate = earliest->replicate;
    n.started_at = earliest->started_at;
  } else if (unknown > 0) {
    n.kind = FamilyNoteKind::unknown_starts;
    n.unknown = unknown;
  }
  return n;
}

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
std::vector<LostAgent> lost_agents(const std::string& name, const CellResults* cell,
                                   stats::Score score, int from, int to) {
  std::vector<LostAgent> out;
  if (cell == nullptr) return out;
  for (int replicate : cell->failed_replicates) {
    if (replicate >= from && replicate < to) out.push_back({name, replicate, true});
  }
  for (const AgentRun& run : cell->finished) {
    if (run.replicate < from || run.replicate >= to) continue;
    if (!std::isfinite(agent_score(run, score))) out.push_back({name, run.replicate, false});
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

// The test of `h` at level `alpha` (its family's); `started` are its started held-out agents.
HypothesisResult test_one(const StudyResults& results, const HypothesisDeclaration& h,
                          const stats::PaperTable& paper, double alpha,
                          const std::vector<StartedAgent>& started) {
  HypothesisResult r;
  r.declaration = h;
  r.alpha = alpha;
  const int from = h.held_out_from, to = h.held_out_from + h.held_out_agents;
  r.reason.from = from;
  r.reason.to = to;
  std::vector<ShortCell> short_cells;
  std::vector<LostAgent> lost;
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
    for (LostAgent& l : lost_agents(name, cell, h.score, from, to)) lost.push_back(std::move(l));
    c.suggested = group_of(group_scores(cell, h.score, 0, from));
    c.held_out = group_of(held);
    c.later = group_of(group_scores(cell, h.score, to, std::numeric_limits<int>::max()));
    if (c.held_out.n < h.held_out_agents) {
      short_cells.push_back({name, c.held_out.n, h.held_out_agents});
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
    r.reason.kind = HypothesisReason::budget_differs;
    r.reason.study_steps = results.study.steps;
    r.reason.paper_steps = *paper.steps;
    return r;
  }
  if (!lost.empty()) {
    r.status = HypothesisStatus::not_testable;
    r.reason.kind = HypothesisReason::agents_lost;
    r.reason.lost = std::move(lost);
    return r;
  }
  for (const StartedAgent& a : started) {
    if (!h.registered_at.empty() && !a.started_at.empty() && a.started_at < h.registered_at) {
      r.status = HypothesisStatus::not_testable;
      r.reason.kind = HypothesisReason::started_before;
      r.reason.cell = a.cell;
      r.reason.replicate = a.replicate;
      r.reason.started_at = a.started_at;
      r.reason.registered_at = h.registered_at;
      return r;
    }
  }
  if (short_cells.empty()) {
    HypothesisEvidence e;
    e.combine = h.combine;
    if (r.contrast) {
      e.p = *r.contrast->p;
      e.k = 1;
    } else {
      std::vector<double> p;
      for (const HypothesisCell& c : r.cells) p.push_back(*c.p);
      e.k = static_cast<int>(p.size());
      if (h.combine == CellCombination::stouffer) {
        const stats::StoufferResult st = stats::stouffer(p);
        e.p = st.p;
        e.stouffer_z = st.z;
      } else {
        e.p = stats::intersection_union_p(p);
      }
    }
    r.combined = e;
  } else {
    r.reason.kind = HypothesisReason::waiting_for_agents;
    r.reason.short_cells = std::move(short_cells);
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
                                              const stats::PaperTable& paper,
                                              const std::vector<RunStart>& starts) {
  StartOf start_of;
  for (const RunStart& s : starts) {
    // Of two runs of one agent, the earlier start counts, and an unknown one before any.
    const auto [at, fresh] = start_of.emplace(std::pair{s.cell, s.replicate}, s.started_at);
    if (!fresh && !at->second.empty() && (s.started_at.empty() || s.started_at < at->second)) {
      at->second = s.started_at;
    }
  }
  // Each hypothesis's family: its declared one if honoured, else the study's (""); each family's
  // level, the smallest alpha its members registered.
  std::vector<std::string> family_of;
  std::vector<FamilyNote> notes;
  std::map<std::string, double> level;
  for (std::size_t i = 0; i < declared.size(); ++i) {
    notes.push_back(family_note(results, declared, i, start_of));
    family_of.push_back(notes.back().kind == FamilyNoteKind::none ? declared[i].family : "");
    const auto [at, fresh] = level.emplace(family_of.back(), declared[i].alpha);
    if (!fresh) at->second = std::min(at->second, declared[i].alpha);
  }
  std::vector<HypothesisResult> out;
  for (std::size_t i = 0; i < declared.size(); ++i) {
    out.push_back(test_one(results, declared[i], paper, level.at(family_of[i]),
                           started_held_out(results, declared[i], start_of)));
    out.back().family_name = family_of[i];
    out.back().family_note = notes[i];
  }
  // Each family is decided on its own, in the order of its first member.
  std::vector<std::string> families;
  for (const std::string& f : family_of) {
    if (std::find(families.begin(), families.end(), f) == families.end()) families.push_back(f);
  }
  for (const std::string& name : families) {
    // A hypothesis that is not testable leaves its family: the others are adjusted without it.
    std::vector<HypothesisResult*> members;
    for (HypothesisResult& r : out) {
      if (r.family_name == name && r.status != HypothesisStatus::not_testable) {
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
          r->reason.kind = HypothesisReason::waiting_for_family;
        }
      }
      continue;
    }
    const std::vector<double> adjusted = stats::holm_adjusted(p);
    for (std::size_t i = 0; i < members.size(); ++i) {
      HypothesisResult& r = *members[i];
      r.adjusted_p = adjusted[i];
      r.status =
          adjusted[i] < r.alpha ? HypothesisStatus::confirmed : HypothesisStatus::not_confirmed;
    }
  }
  return out;
}

std::vector<RunStart> run_starts(const StudyResults& results) {
  std::vector<RunStart> out;
  for (const CellResults& c : results.cells) {
    if (!c.key.grid.empty()) continue;
    const std::string name = c.key.algo + "/" + c.key.env;
    for (const results::RunStartTime& s : c.starts) {
      if (s.started_at.empty() && s.status == "pending") continue;
      out.push_back({name, s.replicate, s.started_at});
    }
  }
  return out;
}

}  // namespace codelevel::report
