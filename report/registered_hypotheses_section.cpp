#include "report/registered_hypotheses_section.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "report/section_vocabulary.h"
#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

namespace {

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
  const std::string level = hypotheses_level_text(
      levels.size() == 1 ? std::optional<double>(levels.front()) : std::nullopt);
  doc::List how;
  how.items.push_back({hypotheses_per_cell_text(r.paper ? r.paper->confidence : 0.95)});
  if (all) {
    doc::ListItem several{hypotheses_intersection_union_text()};
    if (stouffer) several.items.push_back({hypotheses_stouffer_exception_text()});
    how.items.push_back(std::move(several));
  } else if (stouffer) {
    how.items.push_back({hypotheses_stouffer_text()});
  }
  how.items.push_back({hypotheses_difference_text()});
  if (r.hypotheses.size() == 1) {
    how.items.push_back({hypotheses_single_text(level)});
  } else {
    doc::ListItem family{hypotheses_family_text()};
    family.items.push_back({hypotheses_family_exception_text()});
    if (not_honoured) family.items.push_back({hypotheses_not_honoured_text()});
    family.items.push_back({hypotheses_families_text(r.hypotheses.size(), names.size(), level)});
    how.items.push_back(std::move(family));
  }
  how.items.push_back({hypotheses_level_rule_text()});
  how.items.push_back({hypotheses_cells_shown_text()});
  return {doc::Paragraph{hypotheses_lead_text()}, std::move(how)};
}

doc::ListItem hypothesis_heading(const HypothesisResult& h) {
  const HypothesisDeclaration& d = h.declaration;
  const bool stop =
      !d.statement.empty() && std::string(".!?").find(d.statement.back()) != std::string::npos;
  doc::ListItem heading{doc::strong(d.id) + doc::Text(": " + d.statement + (stop ? "" : "."))};
  heading.items.push_back({hypothesis_tested_text(h.contrast ? h.contrast->label : "", d.above,
                                                  d.score, d.held_out_from, d.held_out_agents)});
  heading.items.push_back({hypothesis_registered_text(d.registered)});
  if (!h.family_name.empty()) {
    heading.items.push_back({hypothesis_family_text(h.family_name)});
  } else if (!d.family.empty()) {
    heading.items.push_back({hypothesis_family_not_honoured_text(d.family)});
  }
  return heading;
}

std::vector<std::string> hypothesis_columns(const HypothesisResult& h) {
  return hypothesis_columns_text(h.alpha);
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
      return contrast_group_text(
          fmt_signed_int(*v), (h.cells[0].*g).n, (h.cells[1].*g).n,
          c.paper != 0.0 ? fmt_percent((*v - c.paper) / std::abs(c.paper)) : "-");
    };
    rows.push_back(
        {hypothesis_contrast_row_text(c.label), fmt_signed_int(c.paper),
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
                   doc::Text(hypothesis_holm_text(
                       *h.adjusted_p, h.family, h.status == HypothesisStatus::confirmed, h.alpha));
    verdict.items.push_back({hypothesis_evidence_text(
        h.contrast ? std::optional<std::string>(h.contrast->label) : std::nullopt, e)});
  }
  if (const std::string pattern = hypothesis_pattern_text(
          h.contrast.has_value(), h.suggested_relative, h.held_out_relative);
      !pattern.empty()) {
    verdict.items.push_back({pattern});
  }
  if (h.family_note.kind != FamilyNoteKind::none) {
    verdict.items.push_back({family_note_text(h.family_note)});
  }
  return verdict;
}

}  // namespace codelevel::report
