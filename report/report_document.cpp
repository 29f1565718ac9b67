#include "report/report_document.h"

#include <functional>
#include <vector>

#include "report/ablation_claims_section.h"
#include "report/ablation_factorial_section.h"
#include "report/aggregates_section.h"
#include "report/attribution_section.h"
#include "report/cell_status_section.h"
#include "report/check_section.h"
#include "report/explained_differences_section.h"
#include "report/figures_section.h"
#include "report/foreign_standing_section.h"
#include "report/grid_contrast_section.h"
#include "report/hypotheses_section.h"
#include "report/notes_section.h"
#include "report/paper_claims_section.h"
#include "report/provenance_section.h"
#include "report/published_section.h"
#include "report/results_section.h"
#include "report/score_definitions_section.h"
#include "report/score_spread_section.h"
#include "report/standing_section.h"
#include "report/trust_region_section.h"

namespace codelevel::report {

namespace {

// A section builder: the blocks it adds (none if the report has nothing for it).
using SectionBuilder = std::function<std::vector<doc::Block>(const StudyReport&, const FigureSet*)>;

// Adapts a builder that needs only the report.
SectionBuilder of(std::vector<doc::Block> (*builder)(const StudyReport&)) {
  return [builder](const StudyReport& r, const FigureSet*) { return builder(r); };
}

// Every section in report order.
const std::vector<SectionBuilder>& registry() {
  static const std::vector<SectionBuilder> sections = {
      of(front_matter),
      of(results_section),
      [](const StudyReport& r, const FigureSet*) {
        return r.attribution ? attribution_section(*r.attribution) : std::vector<doc::Block>{};
      },
      of(score_definitions_section),
      of(score_spread_section),
      of(explained_differences_section),
      of(standing_section),
      of(trust_region_section),
      [](const StudyReport& r, const FigureSet*) {
        return ablation_claims_section(r.ablation_claims);
      },
      [](const StudyReport& r, const FigureSet*) {
        return ablation_factorial_section(r.ablation_factorials);
      },
      [](const StudyReport& r, const FigureSet*) {
        if (!r.declaration.contrast) return std::vector<doc::Block>{};
        return grid_contrast_section(r.declaration.contrast->first, r.declaration.contrast->second,
                                     r.contrasts, r.options.bootstrap.confidence,
                                     r.contrast_families);
      },
      of(hypotheses_section),
      of(paper_claims_section),
      of(aggregates_section),
      of(published_section),
      of(check_sections),
      of(foreign_standing_section),
      of(cell_status_sections),
      of(notes_section),
      [](const StudyReport&, const FigureSet* figures) { return figures_section(figures); },
      of(provenance_section),
  };
  return sections;
}

}  // namespace

doc::Document build_document(const StudyReport& report, const FigureSet* figures) {
  doc::Document d{report_title(report), {}};
  for (const SectionBuilder& build : registry()) {
    for (doc::Block& b : build(report, figures)) d.blocks.push_back(std::move(b));
  }
  return d;
}

}  // namespace codelevel::report
