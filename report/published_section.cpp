#include "report/published_section.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "report/section_vocabulary.h"
#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::vector<std::string> published_intro(const StudyReport& r) {
  return published_intro_text(r.options.bootstrap.confidence);
}

std::vector<std::string> published_columns() { return published_columns_text(); }

std::vector<std::vector<std::string>> published_rows_text(const StudyReport& r) {
  std::vector<std::vector<std::string>> rows;
  for (const PublishedRow& p : r.published) {
    const stats::PublishedSource& src = r.declaration.published[p.source];
    const double diff = p.theirs.mean - *p.ours.mean;
    rows.push_back(
        {src.id, src.implementation, algo_display_name(p.algo) + " " + p.env,
         published_protocol_text(src.env_version, src.seeds, src.steps),
         published_metric_text(src.metric, src.score),
         fmt::format("{} ± {} ({})", fmt_int(p.theirs.mean), fmt_int(p.theirs.sd), src.seeds),
         cell_summary_text(p.ours),
         fmt::format("{} ({}), {}", fmt_signed_int(diff),
                     fmt_percent(diff / std::abs(*p.ours.mean)), published_place_text(p.place))});
  }
  return rows;
}

std::string published_counts(const StudyReport& r) {
  int in = 0, above = 0, below = 0;
  for (const PublishedRow& p : r.published) {
    in += p.place == PublishedPlace::inside;
    above += p.place == PublishedPlace::above;
    below += p.place == PublishedPlace::below;
  }
  return published_counts_text(in, r.published.size(), above, below);
}

std::vector<std::string> published_citations(const StudyReport& r) {
  std::vector<std::string> lines;
  for (const stats::PublishedSource& s : r.declaration.published) {
    lines.push_back(s.id + ": " + s.implementation + "; " + s.citation);
  }
  return lines;
}

std::vector<doc::Block> published_section(const StudyReport& r) {
  if (r.published.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::published),
                 .id = "published-section"};
  doc::append_lead_and_list(s.blocks, published_intro(r), "published-rules");
  s.blocks.push_back(doc::text_table("published", published_columns(), published_rows_text(r)));
  s.blocks.push_back(doc::Paragraph{published_counts(r)});
  s.blocks.push_back(doc::Paragraph{published_sources_text()});
  doc::List sources{.id = "published-sources"};
  for (const std::string& line : published_citations(r)) sources.items.push_back({line});
  s.blocks.push_back(std::move(sources));
  return {std::move(s)};
}

}  // namespace codelevel::report
