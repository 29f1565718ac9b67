// The attribution analysis's effects as one data table (report/document.h) for CSV: one row per
// algorithm, env and reported contrast (the full design's effects and higher-order contrasts,
// then each clip half's main effects), every number a typed cell that the CSV renderer
// (report/csv_renderer.h) writes unrounded. `codelevel report --out` writes it as effects.csv.
#pragma once

#include "report/attribution_section.h"
#include "report/document.h"

namespace codelevel::report {

// The effects table: columns algo, env, score, letters, effect, aliases, estimate, ci_lo, ci_hi,
// distinguishable, simultaneous, standard_error, df, error_method, confidence, given. Estimates,
// CI ends and standard errors are in score units; df in degrees of freedom; confidence a
// fraction; given the clip level of a half ("clip_eps=0.2") or empty for the full design.
doc::Table attribution_effects_table(const AttributionAnalysis& analysis);

}  // namespace codelevel::report
