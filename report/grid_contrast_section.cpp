#include "report/grid_contrast_section.h"

#include <fmt/format.h>

#include "report/section_vocabulary.h"
#include "report/text_format.h"

namespace codelevel::report {
namespace {

// The level of a contrast's other arm: the text after "<key>=" in its cell string (none if no
// contrast names it).
std::optional<std::string> other_level(const std::string& key,
                                       const std::vector<GridContrast>& contrasts) {
  for (const GridContrast& c : contrasts) {
    const std::string needle = key + "=";
    const auto at = c.other.cell.find(needle);
    if (at == std::string::npos) continue;
    const auto end = c.other.cell.find('/', at);
    return c.other.cell.substr(at + needle.size(),
                               end == std::string::npos ? end : end - at - needle.size());
  }
  return std::nullopt;
}

std::string fmt_p(double p) { return fmt::format("{:.3g}", p); }

std::string signed_ci(const stats::StatCi& c) {
  return fmt::format("{} [{}, {}]", fmt_signed_int(c.value), fmt_signed_int(c.lo),
                     fmt_signed_int(c.hi));
}

}  // namespace

std::string grid_contrast_heading(const std::string& key, const std::string& baseline,
                                  const std::vector<GridContrast>& contrasts) {
  return grid_contrast_heading_text(key, other_level(key, contrasts), baseline);
}

std::vector<std::string> grid_contrast_intro(const std::string& baseline, double confidence) {
  return grid_contrast_intro_text(baseline, confidence, kTailIntervalMinAgents,
                                  kTailBaselineMinAgents, kTailCoverageLow, kTailCoverageHigh);
}

std::vector<std::string> grid_contrast_columns(const std::string& baseline) {
  return grid_contrast_columns_text(baseline);
}

std::vector<std::vector<std::string>> grid_contrast_rows(
    const std::vector<GridContrast>& contrasts) {
  std::vector<std::vector<std::string>> rows;
  for (const GridContrast& c : contrasts) {
    if (!c.compared) continue;
    const std::string n = fmt::format("{} / {}", c.baseline.scores.size(), c.other.scores.size());
    const std::string p90 =
        signed_ci(c.p90_diff) +
        (c.p90_below_level ? ", " + grid_contrast_below_level_text() : std::string());
    rows.push_back(
        {algo_display_name(c.algo), c.env, n, signed_ci(c.mean_diff), fmt_p(c.mean_p),
         c.sd_compared ? fmt_ratio_ci(c.sd_ratio.value, c.sd_ratio.lo, c.sd_ratio.hi) : "-",
         c.sd_compared ? fmt_p(c.sd_p) : "-", p90, fmt_p(c.p90_p), fmt_int(c.min_detectable)});
  }
  return rows;
}

std::vector<doc::Block> grid_contrast_section(const std::string& key, const std::string& baseline,
                                              const std::vector<GridContrast>& contrasts,
                                              double confidence,
                                              const std::vector<ContrastFamily>& families) {
  if (contrasts.empty()) return {};
  doc::Section s{.title = grid_contrast_heading(key, baseline, contrasts),
                 .id = "contrast-section"};
  doc::append_lead_and_list(s.blocks, grid_contrast_intro(baseline, confidence), "contrast-legend");
  std::vector<std::vector<std::string>> rows = grid_contrast_rows(contrasts);
  if (!rows.empty()) {
    s.blocks.push_back(
        doc::text_table("contrast", grid_contrast_columns(baseline), std::move(rows)));
  }
  std::vector<const GridContrast*> not_compared;
  for (const GridContrast& c : contrasts) {
    if (!c.compared) not_compared.push_back(&c);
  }
  if (!not_compared.empty()) {
    doc::append_lead_and_list(s.blocks, grid_contrast_not_compared_text(baseline, not_compared),
                              "contrast-not-compared");
  }
  if (contrasts.front().registered) {
    const RegisteredContrast& first = *contrasts.front().registered;
    int tested = 0, differ = 0;
    for (const GridContrast& c : contrasts) {
      if (!c.registered || !c.registered->tested) continue;
      for (const RegisteredTest& t : c.registered->tests) {
        tested += 1;
        differ += t.differs;
      }
    }
    s.blocks.push_back(doc::Paragraph{
        contrast_test_intro_text(first.registered, first.family, first.alpha, tested, differ)});
    const std::string label =
        contrast_test_other_label_text(first.other_label, key, other_level(key, contrasts));
    doc::List verdicts{.id = "contrast-verdicts"};
    std::vector<const GridContrast*> untested;
    for (const GridContrast& c : contrasts) {
      if (!c.registered) continue;
      if (c.registered->tested) {
        verdicts.items.push_back(
            doc::ListItem{.text = contrast_test_verdict_text(c.algo, c.env, *c.registered, label)});
      } else {
        untested.push_back(&c);
      }
    }
    for (const auto& [env, cells] : contrasts_by_task(untested)) {
      verdicts.items.push_back(
          doc::ListItem{.text = contrast_test_untested_text(env, cells, label)});
    }
    s.blocks.push_back(std::move(verdicts));
    for (std::size_t i = 0; i < families.size(); ++i) {
      s.blocks.push_back(doc::Paragraph{contrast_family_intro_text(families[i], label)});
      doc::List tests{.id = fmt::format("contrast-family-{}", i + 1)};
      for (const FamilyTest& t : families[i].tests) {
        tests.items.push_back(doc::ListItem{.text = contrast_family_test_text(t, label)});
      }
      s.blocks.push_back(std::move(tests));
    }
    doc::append_lead_and_list(
        s.blocks,
        contrast_tests_legend_text(
            first.permutations,
            families.empty() ? std::nullopt : std::optional(families.front().confidence)),
        "contrast-tests-legend");
  }
  return {std::move(s)};
}

}  // namespace codelevel::report
