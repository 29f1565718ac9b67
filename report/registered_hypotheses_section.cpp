#include "report/registered_hypotheses_section.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

namespace {

std::string replicates(int from, int to) {
  return from + 1 == to ? fmt::format("agent {}", from) : fmt::format("agents {}-{}", from, to - 1);
}

std::string group_text(const AgentGroup& g, const stats::PaperCell& paper) {
  if (!g.mean) return "- (n=0)";
  return fmt::format("{} (n={}), {}", fmt_int(*g.mean), g.n,
                     paper.mean != 0.0 ? fmt_percent(*g.mean / paper.mean - 1.0) : "-");
}

std::string cell_label(const std::string& cell) {
  const std::size_t slash = cell.find('/');
  return algo_display_name(cell.substr(0, slash)) + " " + cell.substr(slash + 1);
}

}  // namespace

std::vector<doc::Block> hypotheses_intro(const StudyReport& r) {
  std::vector<std::string> names;
  std::vector<double> levels;
  bool stouffer = false, all = false, not_honoured = false;
  for (const HypothesisResult& h : r.hypotheses) {
    if (std::find(names.begin(), names.end(), h.family_name) == names.end()) {
      names.push_back(h.family_name);
    }
    if (std::find(levels.begin(), levels.end(), h.alpha) == levels.end()) {
      levels.push_back(h.alpha);
    }
    const bool cells = !h.declaration.contrast && h.declaration.cells.size() > 1;
    stouffer = stouffer || (cells && h.declaration.combine == CellCombination::stouffer);
    all = all || (cells && h.declaration.combine == CellCombination::all);
    not_honoured = not_honoured || h.family_note.kind != FamilyNoteKind::none;
  }
  const std::string level = levels.size() == 1 ? fmt::format("level {:g}", levels.front())
                                               : std::string("each at its registered level");
  doc::List how;
  how.items.push_back({fmt::format(
      "Per cell: the held-out agents' mean against the paper's mean, with a one-sided Welch test "
      "(the paper's standard error from its {:g}% CI and stated agent count).",
      r.paper ? r.paper->confidence * 100.0 : 95.0)});
  const std::string stouffer_why =
      " (evidence of the cells together, which one strong cell can carry, not of each).";
  if (all) {
    doc::ListItem several{
        "Per hypothesis of several cells: its statement holds only if it holds in each cell, so "
        "its "
        "p is the largest of its cells' p (an intersection-union test)."};
    if (stouffer) {
      several.items.push_back(
          {"For one whose registration declared it: Stouffer's combination of "
           "its cells' p instead" +
           stouffer_why});
    }
    how.items.push_back(std::move(several));
  } else if (stouffer) {
    how.items.push_back(
        {"Per hypothesis of several cells, as its registration declared: "
         "Stouffer's combination of its cells' p" +
         stouffer_why});
  }
  how.items.push_back(
      {"Per hypothesis about the difference of two cells: the one-sided Welch test of that "
       "difference in the held-out agents against the paper's difference of the same cells. Each "
       "cell's p is then in the direction it moves the difference."});
  if (r.hypotheses.size() == 1) {
    how.items.push_back({fmt::format("The study registers one hypothesis ({}).", level)});
  } else {
    doc::ListItem family{
        "A study's hypotheses are one family, Holm-adjusted together (valid whatever their "
        "dependence, such as shared held-out agents)."};
    family.items.push_back(
        {"The exception is a hypothesis that declares a family of its own with a registered_at "
         "before the store's start of every held-out agent of it and of the hypotheses registered "
         "before it."});
    if (not_honoured) {
      family.items.push_back({"A declaration that fails this is not honoured, and says why."});
    }
    family.items.push_back(
        {names.size() == 1
             ? fmt::format("Here the {} registered hypotheses are one family (Holm, {}).",
                           r.hypotheses.size(), level)
             : fmt::format("Here the {} registered hypotheses form {} families, each Holm-adjusted "
                           "on its own ({}).",
                           r.hypotheses.size(), names.size(), level)});
    how.items.push_back(std::move(family));
  }
  how.items.push_back(
      {"Each level is the one its registration states (0.05 where it states none), whatever the "
       "report's --confidence."});
  how.items.push_back(
      {"Each cell shows the agents that suggested the pattern, the held-out agents and any later "
       "agents (mean, n, and relative difference to the paper). Only the held-out agents enter the "
       "test."});
  return {doc::Paragraph{"Each hypothesis is a pattern noticed in earlier agents. It was "
                         "registered in the study file before the agents that test it were "
                         "trained (each says when), and is tested on those held-out agents only."},
          std::move(how)};
}

doc::ListItem hypothesis_heading(const HypothesisResult& h) {
  const HypothesisDeclaration& d = h.declaration;
  const std::string what =
      h.contrast ? fmt::format("our {} {} the paper's difference", h.contrast->label,
                               d.above ? "above" : "below")
                 : fmt::format("ours {} the paper's mean", d.above ? "above" : "below");
  const bool stop =
      !d.statement.empty() && std::string(".!?").find(d.statement.back()) != std::string::npos;
  doc::ListItem heading{doc::strong(d.id) + doc::Text(": " + d.statement + (stop ? "" : "."))};
  heading.items.push_back({fmt::format(
      "Tested: {}, score {}, on the held-out {} of each cell.", what, stats::score_name(d.score),
      replicates(d.held_out_from, d.held_out_from + d.held_out_agents))});
  heading.items.push_back({fmt::format("Registered {}.", d.registered)});
  if (!h.family_name.empty()) {
    heading.items.push_back({fmt::format("Family {}.", h.family_name)});
  } else if (!d.family.empty()) {
    heading.items.push_back({fmt::format("Declared family {}, not honoured.", d.family)});
  }
  return heading;
}

std::vector<std::string> hypothesis_columns(const HypothesisResult& h) {
  return {"Cell",
          "paper",
          "agents that suggested it",
          "held-out agents (the test)",
          fmt::format("difference [{:g}% CI]", (1.0 - h.alpha) * 100.0),
          "one-sided p",
          "later agents"};
}

std::vector<std::vector<std::string>> hypothesis_rows(const HypothesisResult& h) {
  std::vector<std::vector<std::string>> rows;
  for (const HypothesisCell& c : h.cells) {
    const std::string paper = c.paper.ci_lo && c.paper.ci_hi
                                  ? fmt_mean_ci(c.paper.mean, *c.paper.ci_lo, *c.paper.ci_hi)
                                  : fmt_int(c.paper.mean);
    rows.push_back({cell_label(c.cell), paper, group_text(c.suggested, c.paper),
                    group_text(c.held_out, c.paper),
                    c.test
                        ? fmt::format("{} [{}, {}]", fmt_signed_int(c.test->diff),
                                      fmt_signed_int(c.test->ci_lo), fmt_signed_int(c.test->ci_hi))
                        : "-",
                    c.p ? fmt::format("{:.2g}", *c.p) : "-", group_text(c.later, c.paper)});
  }
  if (h.contrast) {
    const HypothesisContrast& c = *h.contrast;
    const auto group = [&](const std::optional<double>& v, AgentGroup HypothesisCell::*g) {
      if (!v) return std::string("-");
      return fmt::format("{} (n={} and {}), {}", fmt_signed_int(*v), (h.cells[0].*g).n,
                         (h.cells[1].*g).n,
                         c.paper != 0.0 ? fmt_percent((*v - c.paper) / std::abs(c.paper)) : "-");
    };
    rows.push_back(
        {c.label + " (the test)", fmt_signed_int(c.paper),
         group(c.suggested, &HypothesisCell::suggested),
         group(c.held_out, &HypothesisCell::held_out),
         c.test ? fmt::format("{} [{}, {}]", fmt_signed_int(c.test->diff),
                              fmt_signed_int(c.test->ci_lo), fmt_signed_int(c.test->ci_hi))
                : "-",
         c.p ? fmt::format("{:.2g}", *c.p) : "-", group(c.later, &HypothesisCell::later)});
  }
  return rows;
}

doc::ListItem hypothesis_verdict(const HypothesisResult& h) {
  doc::ListItem verdict;
  if (h.status == HypothesisStatus::pending || h.status == HypothesisStatus::not_comparable ||
      h.status == HypothesisStatus::not_testable) {
    verdict.text = doc::strong(hypothesis_status_name(h.status)) +
                   doc::Text(": " + hypothesis_reason_text(h) + ".");
  } else {
    const HypothesisEvidence& e = *h.combined;
    verdict.text = doc::strong(hypothesis_status_name(h.status)) +
                   doc::Text(fmt::format(
                       ": Holm-adjusted p = {:.2g} ({}{} {:g}).", *h.adjusted_p,
                       h.family > 1 ? fmt::format("family of {}, ", h.family) : std::string(),
                       h.status == HypothesisStatus::confirmed ? "<" : ">=", h.alpha));
    verdict.items.push_back(
        {h.contrast ? fmt::format("One-sided Welch t-test of {} against the paper's, p = {:.2g}.",
                                  h.contrast->label, e.p)
         : e.k == 1 ? fmt::format("One-sided p = {:.2g}.", e.p)
         : e.combine == CellCombination::stouffer
             ? fmt::format("Stouffer Z = {:.2f} over {} cells, combined one-sided p = {:.2g} (as "
                           "registered: the cells together, not each).",
                           e.stouffer_z, e.k, e.p)
             : fmt::format("Every one of {} cells, intersection-union p = {:.2g} (the largest "
                           "cell's one-sided p).",
                           e.k, e.p)});
  }
  std::string pattern;
  if (h.suggested_relative) {
    pattern =
        fmt::format("{} among the agents that suggested it", fmt_percent(*h.suggested_relative));
  }
  if (h.held_out_relative) {
    pattern += fmt::format("{}{} among the held-out agents", pattern.empty() ? "" : ", ",
                           fmt_percent(*h.held_out_relative));
  }
  if (!pattern.empty()) {
    verdict.items.push_back({fmt::format("{}: {}.",
                                         h.contrast ? "The difference relative to the paper's"
                                                    : "Mean relative difference to the paper",
                                         pattern)});
  }
  if (h.family_note.kind != FamilyNoteKind::none) {
    verdict.items.push_back({family_note_text(h.family_note)});
  }
  return verdict;
}

}  // namespace codelevel::report
