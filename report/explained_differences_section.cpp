#include "report/explained_differences_section.h"

#include "report/section_vocabulary.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::vector<doc::Block> explained_differences_section(const StudyReport& r) {
  if (r.explained.cells.empty() && r.metric_differences.empty()) return {};
  const double alpha = 1.0 - r.options.bootstrap.confidence;
  doc::Section s{.title = section_heading_text(SectionHeading::differences), .id = "differences"};
  s.blocks = explained_differences_method(alpha);
  if (!r.explained.cells.empty()) {
    doc::List cells{.id = "explained", .loose = true};
    for (const ExplainedDifference& d : r.explained.cells) {
      doc::ListItem item{difference_text(d)};
      for (const ExplainStudy& study : d.studies) {
        doc::ListItem tested{explain_study_text(study)};
        for (const ExplainCell& c : study.cells) tested.items.push_back({explain_cell_text(c)});
        item.items.push_back(std::move(tested));
      }
      item.items.push_back(explained_conclusion(d));
      cells.items.push_back(std::move(item));
    }
    s.blocks.push_back(std::move(cells));
  }
  if (!r.metric_differences.empty()) {
    s.blocks.push_back(doc::Paragraph{metric_differences_lead(alpha)});
    const int compared = metrics_compared(r.metrics);
    doc::List metrics{.id = "metric-differences", .loose = true};
    for (const MetricDifference& d : r.metric_differences) {
      doc::ListItem item{metric_difference_text(d)};
      item.items.push_back({metric_contrasts_text(d)});
      for (const ContrastPart& p : d.parts) item.items.push_back({contrast_part_text(p, d)});
      item.items.push_back({contrast_test_text(d, *r.paper)});
      item.items.push_back(metric_difference_conclusion(d, compared));
      metrics.items.push_back(std::move(item));
    }
    s.blocks.push_back(std::move(metrics));
    doc::append_lead_and_list(s.blocks, metric_differences_method(alpha),
                              "metric-differences-rules");
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
