#include "report/ablation_factorial_section.h"

#include <cctype>

#include "report/section_vocabulary.h"

namespace codelevel::report {
namespace {

bool excludes_zero(const stats::Interval& i) { return i.lo > 0.0 || i.hi < 0.0; }

// An HTML id from a task name: letters and digits kept, anything else '-'.
std::string id_of(const std::string& env) {
  std::string id = "ablation-factorial-";
  for (char c : env) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return id;
}

}  // namespace

std::vector<std::vector<std::string>> ablation_factorial_rows(const AblationFactorial& f) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t t = 0; t < f.effects.size(); ++t) {
    const ToggleEffects& e = f.effects[t];
    std::vector<std::string> row = {e.toggle.key, factorial_estimate_text(e.main)};
    std::size_t k = 0;
    for (std::size_t q = 0; q < f.toggles.size(); ++q) {
      if (q == t) {
        row.push_back("-");
        continue;
      }
      row.push_back(simple_effects_text(e.simple[k++]));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::string> ablation_factorial_interaction_lines(const AblationFactorial& f) {
  std::vector<std::string> lines;
  for (const FactorialInteraction& x : f.interactions) {
    if (!excludes_zero(x.estimate.ci)) continue;
    lines.push_back(factorial_interaction_text(f.toggles[x.a].key, f.toggles[x.b].key, x.estimate));
  }
  return lines;
}

std::vector<doc::Block> ablation_factorial_section(const std::vector<AblationFactorial>& tasks) {
  if (tasks.empty()) return {};
  doc::Section s{.title = ablation_factorial_heading_text(), .id = "ablation-factorial-section"};
  doc::append_lead_and_list(s.blocks,
                            ablation_factorial_intro_text(
                                tasks.front().confidence, kAblationFactorialCoverageLow,
                                kAblationFactorialCoverageHigh, kAblationFactorialCoverageAgents),
                            "ablation-factorial-legend");
  for (const AblationFactorial& f : tasks) {
    s.blocks.push_back(doc::Paragraph{ablation_factorial_task_text(f)});
    s.blocks.push_back(doc::text_table(id_of(f.env),
                                       ablation_factorial_columns_text(f.toggles, f.confidence),
                                       ablation_factorial_rows(f)));
    const std::vector<std::string> lines = ablation_factorial_interaction_lines(f);
    s.blocks.push_back(doc::Paragraph{
        factorial_interactions_intro_text(f.confidence, lines.size(), f.interactions.size())});
    if (lines.empty()) continue;
    doc::List list{.id = id_of(f.env) + "-interactions"};
    for (const std::string& line : lines) list.items.push_back({line});
    s.blocks.push_back(std::move(list));
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
