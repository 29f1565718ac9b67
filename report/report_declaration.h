// What a study reports, as declared in its TOML's [report] section (reference/studies/README.md):
//   [report]
//   claims = ["acli-gt-aai", "trpo-plus-gt-trpo"]   # ids of report/claim_registry.h
//   aggregates = ["aai", "acli", "rliable", "scores"]  # statistics across cells; "scores":
//                                                     # every cell under each score definition
//   attribution = true                              # effects of a [design] study
//   standing = { "Hopper-v2" = 1.5 }                # agents standing still: env id -> max
//                                                   # reward per env step of a standing
//                                                   # episode (report/standing_agents.h)
//   explains = { study = "table2", cell = "trpo/Walker2d-v2", candidate = "..." }
//                                                   # the paper-table cell a targeted study
//                                                   # explains (report/explains_declaration.h)
//   published = ["tianshou-ppo-trpo-v3"]            # other implementations' published numbers
//                                                   # (stats/published_numbers.h), by source id
//   contrast = { key = "...", baseline = "..." }    # two levels of a grid axis compared
//   [report.contrast_test]                          # the contrast's registered test
//                                                   # (report/contrast_test_declaration.h)
//   [[report.hypothesis]]                           # a registered hypothesis, tested on agents
//   id = "..."                                      # trained after it was registered
//                                                   # (report/hypothesis_declaration.h)
//   [[report.figure]]
//   kind = "ablation"                               # learning_curves | performance_profile |
//   lr_axis = "policy_lr"                           # trust_region | ablation | attribution |
//                                                   # paper_table (needs a paper_table)
//   toggles = ["value_clipping", "reward_scaling", "initialization", "lr_annealing"]
// A study without [report] gets default_report_declaration. Every name is checked against the
// registries and the study (algorithms, grid keys, design); a bad one is an InputError naming
// the study file and the key.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "report/claim_registry.h"
#include "report/contrast_test_declaration.h"
#include "report/explains_declaration.h"
#include "report/hypothesis_declaration.h"
#include "report/stored_results.h"
#include "stats/published_numbers.h"

namespace codelevel::report {

// The kinds of figure a study may declare.
enum class FigureKind {
  learning_curves,
  performance_profile,
  trust_region,
  ablation,
  attribution,
  paper_table,  // forest plots of every cell (and AAI/ACLI) against the paper table
};

// The name of a figure kind as written in [[report.figure]] kind.
const char* figure_kind_name(FigureKind kind);

// One declared figure.
struct FigureDeclaration {
  FigureKind kind = FigureKind::learning_curves;
  std::string lr_axis;               // ablation: the grid key whose best value is taken
  std::vector<std::string> toggles;  // ablation: two-valued grid keys, one panel each, in order
};

// A study's report declaration, validated against the study.
struct ReportDeclaration {
  bool declared = false;                   // false: the study has no [report] (the default)
  std::vector<const ClaimSpec*> claims;    // in declared order (registry entries)
  std::vector<std::string> aggregates;     // in declared order: "aai", "acli", "rliable"
  bool attribution = false;                // the attribution section (a [design] study)
  std::map<std::string, double> standing;  // env id -> max reward per env step of a standing
                                           // episode (report/standing_agents.h); empty: none
  std::vector<FigureDeclaration> figures;  // in declared order
  // The paper-table cell this study explains ([report] explains), if it declares one.
  std::optional<ExplainsDeclaration> explains;
  // Other implementations' published numbers ([report] published), in declared order; each
  // reports at least one cell of the study.
  std::vector<stats::PublishedSource> published;
  // The registered hypotheses ([[report.hypothesis]]), in declared order; one family.
  std::vector<HypothesisDeclaration> hypotheses;
  // Two levels of a two-valued grid axis compared cell by cell ([report] contrast = { key = K,
  // baseline = V }; report/grid_contrast.h): the key and its baseline value, if declared.
  std::optional<std::pair<std::string, std::string>> contrast;
  // The contrast's registered test ([report.contrast_test], report/contrast_test_declaration.h),
  // if declared; only with a contrast.
  std::optional<ContrastTestDeclaration> contrast_test;

  // True if `name` is among the aggregates.
  bool has_aggregate(const std::string& name) const;
  // True if a figure of `kind` is declared.
  bool has_figure(FigureKind kind) const;
};

// The known aggregate names, in the order the reports list them.
const std::vector<std::string>& aggregate_names();

// The default of a study without [report]: no claims, the rliable aggregates, the attribution
// section if the study has a [design], and the figures learning_curves, performance_profile,
// trust_region (each drawn only when the data has it) and attribution (a [design] study).
ReportDeclaration default_report_declaration(const Study& study);

// The declaration of `study` (its [report] section, else the default); throws InputError naming
// study.source on an unknown or malformed entry.
ReportDeclaration report_declaration(const Study& study);

}  // namespace codelevel::report
