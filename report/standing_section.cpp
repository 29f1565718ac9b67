#include "report/standing_section.h"

#include <set>

#include <fmt/format.h>

#include "report/section_vocabulary.h"
#include "report/text_format.h"

namespace codelevel::report {

namespace {

std::string onsets_text(const StandingCell& c) {
  std::string out;
  for (const StandingAgent& a : c.agents) {
    if (a.onset) out += (out.empty() ? "" : ", ") + std::to_string(*a.onset);
  }
  return out.empty() ? "-" : out;
}

std::string optional_int(const std::optional<double>& v) { return v ? fmt_int(*v) : "-"; }

std::string fraction_text(const stats::ProportionCi& f) {
  return fmt::format("{:.2f} [{:.2f}, {:.2f}]", f.value, f.lo, f.hi);
}

}  // namespace

std::vector<std::string> standing_intro(const StudyReport& r) {
  std::vector<StandingBound> bounds;
  std::set<std::string> shown;
  for (const StandingCell& c : r.standing) {
    const std::string& env = r.summaries[c.summary].cell->key.env;
    if (shown.insert(env).second) bounds.push_back({env, c.max_reward_per_step});
  }
  return standing_intro_text(bounds, r.options.score,
                             r.paper && !r.standing.empty()
                                 ? std::optional<int>(r.standing.front().paper_agents)
                                 : std::nullopt);
}

std::vector<std::string> standing_columns(const StudyReport& r) {
  return standing_columns_text(r.options.bootstrap.confidence);
}

std::vector<std::vector<std::string>> standing_rows(const StudyReport& r) {
  std::vector<std::vector<std::string>> rows;
  for (const StandingCell& c : r.standing) {
    const Cell& key = r.summaries[c.summary].cell->key;
    const std::string grid = grid_label(key);
    rows.push_back({algo_display_name(key.algo) + (grid.empty() ? "" : " (" + grid + ")"), key.env,
                    std::to_string(c.agents.size()),
                    std::to_string(c.at_end) + " (" + fraction_text(c.fraction) + ")",
                    onsets_text(c), std::to_string(c.stood), optional_int(c.mean_standing),
                    optional_int(c.mean_moving),
                    optional_int(c.count_sd_ours) + " / " + optional_int(c.count_sd_paper),
                    c.paper_fraction ? fmt::format("{:.2f}", *c.paper_fraction) : "-"});
  }
  return rows;
}

std::vector<doc::Block> standing_section(const StudyReport& r) {
  if (r.standing.empty()) return {};
  doc::Section s{.title = section_heading_text(SectionHeading::standing), .id = "standing-section"};
  doc::append_lead_and_list(s.blocks, standing_intro(r), "standing-legend");
  s.blocks.push_back(doc::text_table("standing", standing_columns(r), standing_rows(r)));
  return {std::move(s)};
}

}  // namespace codelevel::report
