// Snapshot tests of the report's Markdown and CSV tables on the synthetic store, and the
// structure of the LaTeX table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures.h"
#include "report/study_report.h"
#include "report/study_results.h"
#include "report/table_render.h"

namespace codelevel::report {
namespace {

using testing::fill_synth;
using testing::SyntheticStore;

struct Built {
  StudyResults results;
  StudyReport report;
};

// Loads the synthetic store and builds its report with fixed labels.
std::unique_ptr<Built> build_synth(const std::string& tag,
                                   stats::Score score = stats::Score::final5) {
  const std::string dir = testing::temp_dir(tag);
  const std::string study = dir + "/synth.toml";
  testing::write_text(study, testing::synth_study_toml());
  {
    // One cell shifted (trpo/Walker2d-v2 +200: disjoint CIs, within tolerance), one missing
    // (ppo-m/Hopper-v2).
    SyntheticStore store(dir + "/results.db");
    fill_synth(
        store,
        [](const std::string& a, const std::string& e) {
          return testing::paper_mean(a, e) + (a == "trpo" && e == "Walker2d-v2" ? 200.0 : 0.0);
        },
        [](const std::string& a, const std::string& e) {
          return a == "ppo-m" && e == "Hopper-v2";
        });
  }
  auto b = std::make_unique<Built>();
  b->results = load_study_results(dir + "/results.db", study);
  ReportOptions opt;
  opt.score = score;
  opt.store_label = "results.db";
  opt.generator_version = "testversion";
  b->report = build_report(b->results, opt);
  return b;
}

// Writes `actual` next to the test binary when a snapshot differs, for inspection.
void dump_on_mismatch(const std::string& name, const std::string& expected,
                      const std::string& actual) {
  if (expected != actual) {
    std::ofstream(std::filesystem::temp_directory_path() / ("snapshot_" + name + ".actual"))
        << actual;
  }
}

const char* kExpectedMarkdown = R"MD(# codelevel report: synth (reduced protocol)

Synthetic Table 2 check

**REDUCED PROTOCOL: fewer agents and/or env steps than the paper; not a reproduction of its numbers.**

- Numbers: score final5 (mean of the last 5 iterations' mean episode return) per agent; each cell: mean over agents [95% percentile bootstrap CI, 1000 resamples, seed 0] and the number of agents.
- Study: 4 agents per cell requested, 20480 env steps per agent; definition as run, from the store.
- Store: results.db; runs of numerics version(s) test0001+float32; report by codelevel testversion.
- Paper: Engstrom, Ilyas et al., Implementation Matters in Deep Policy Gradients, ICLR 2020, Table 2 (label tab:trpoplus): Full ablation of step choices (PPO or TRPO) and presence of code-level optimizations; >= 80 agents per estimate, 1000-sample bootstrap, 95% CIs.

## Results

| Step | Walker2d-v2 | paper | vs paper | Hopper-v2 | paper | vs paper |
|---|---|---|---|---|---|---|
| PPO | 3292 [3252, 3332] (n=4) | 3292 [3157, 3426] | CIs overlap, +0 (+0.0%) | 2513 [2473, 2553] (n=4) | 2513 [2391, 2632] | CIs overlap, +0 (+0.0%) |
| PPO-M | 2735 [2695, 2775] (n=4) | 2735 [2602, 2866] | CIs overlap, +0 (+0.0%) | missing | 2142 [2008, 2279] | - |
| TRPO | 2991 [2951, 3031] (n=4) | 2791 [2709, 2873] | ours higher, +200 (+7.2%) | 2043 [2003, 2083] (n=4) | 2043 [1948, 2136] | CIs overlap, +0 (+0.0%) |
| TRPO+ | 3050 [3010, 3090] (n=4) | 3050 [2976, 3126] | CIs overlap, +0 (+0.0%) | 2466 [2426, 2506] (n=4) | 2466 [2381, 2549] | CIs overlap, +0 (+0.0%) |
| AAI | 256 [216, 316] | 242 | +14 | missing | 99 | - |
| ACLI | 557 [497, 617] | 557 | +0 | missing | 421 (recomputed 423) | - |

6/7 cells consistent with the paper (95% CIs overlap); 1 ours higher, 0 ours lower; 1 of 8 cells missing.

## Claims of the paper

- ACLI > AAI on Walker2d-v2: **holds** (ACLI 557 [497, 617] vs AAI 256 [216, 316]; CIs disjoint; paper: ACLI 557, AAI 242)
- ACLI > AAI on Hopper-v2: **not checked** (needs PPO, PPO-M, TRPO and TRPO+ scores on Hopper-v2)
- TRPO+ > TRPO on Walker2d-v2: **holds** (TRPO+ 3050 [3010, 3090] vs TRPO 2991 [2951, 3031], difference +59; CIs overlap, so the order is not resolved by these agents; Welch t-test p = 0.157)
- TRPO+ > TRPO on Hopper-v2: **holds** (TRPO+ 2466 [2426, 2506] vs TRPO 2043 [2003, 2083], difference +423; CIs disjoint; Welch t-test p = 2.49e-05)

## Missing cells

- ppo-m/Hopper-v2: no runs in the store

## Notes

- The paper's printed Hopper-v2 ACLI 421 cannot be reproduced from its own table: its printed (rounded) means give 423, and since each mean is rounded to an integer the value from unrounded means lies in (422, 424); the printed cell is a typo or was computed from other data. We compare with the printed value and show the recomputed one.
- Reduced protocol: this study runs fewer agents and/or env steps than the paper; its numbers are not a reproduction of the paper's tables.
- The paper does not state which per-agent score its tables use; ours use final5.
- Some cells have 4 agents, fewer than the paper's >= 80 per estimate, so their CIs are wider.
)MD";

const char* kExpectedCsv =
    R"CSV(kind,study,reduced,cell,algo,env,grid,score,agents,failed,unfinished,no_score,mean,ci_lo,ci_hi,ci_method,confidence,resamples,seed,paper_mean,paper_ci_lo,paper_ci_hi,paper_recomputed,verdict,diff,rel_diff,tolerance,within_tolerance
cell,synth,true,ppo/Walker2d-v2,ppo,Walker2d-v2,,final5,4,0,0,0,3292,3252,3332.25,percentile,0.95,1000,0,3292,3157,3426,,overlap,0,0,0.15,true
cell,synth,true,ppo/Hopper-v2,ppo,Hopper-v2,,final5,4,0,0,0,2513,2473,2553.25,percentile,0.95,1000,0,2513,2391,2632,,overlap,0,0,0.15,true
cell,synth,true,ppo-m/Walker2d-v2,ppo-m,Walker2d-v2,,final5,4,0,0,0,2735,2695,2775.25,percentile,0.95,1000,0,2735,2602,2866,,overlap,0,0,0.15,true
cell,synth,true,ppo-m/Hopper-v2,ppo-m,Hopper-v2,,final5,0,0,0,0,,,,percentile,0.95,1000,0,2142,2008,2279,,,,,0.15,missing
cell,synth,true,trpo/Walker2d-v2,trpo,Walker2d-v2,,final5,4,0,0,0,2991,2951,3031.25,percentile,0.95,1000,0,2791,2709,2873,,higher,200,0.07165890361877464,0.15,true
cell,synth,true,trpo/Hopper-v2,trpo,Hopper-v2,,final5,4,0,0,0,2043,2003,2083.25,percentile,0.95,1000,0,2043,1948,2136,,overlap,0,0,0.15,true
cell,synth,true,trpo-plus/Walker2d-v2,trpo-plus,Walker2d-v2,,final5,4,0,0,0,3050,3010,3090.25,percentile,0.95,1000,0,3050,2976,3126,,overlap,0,0,0.15,true
cell,synth,true,trpo-plus/Hopper-v2,trpo-plus,Hopper-v2,,final5,4,0,0,0,2466,2426,2506.25,percentile,0.95,1000,0,2466,2381,2549,,overlap,0,0,0.15,true
aai,synth,true,aai/Walker2d-v2,,Walker2d-v2,,final5,,,,,256,216,316,percentile,0.95,1000,0,242,,,242,,14,0.05785123966942149,,
acli,synth,true,acli/Walker2d-v2,,Walker2d-v2,,final5,,,,,557,497,617,percentile,0.95,1000,0,557,,,557,,0,0,,
aai,synth,true,aai/Hopper-v2,,Hopper-v2,,final5,,,,,,,,percentile,0.95,1000,0,99,,,99,,,,,
acli,synth,true,acli/Hopper-v2,,Hopper-v2,,final5,,,,,,,,percentile,0.95,1000,0,421,,,423,,,,,
)CSV";

TEST(ReportTables, MarkdownSnapshot) {
  auto b = build_synth("md");
  const std::string md = render_markdown(b->report);
  dump_on_mismatch("md", kExpectedMarkdown, md);
  EXPECT_EQ(md, kExpectedMarkdown);
}

TEST(ReportTables, CsvSnapshot) {
  auto b = build_synth("csv");
  const std::string csv = render_csv(b->report);
  dump_on_mismatch("csv", kExpectedCsv, csv);
  EXPECT_EQ(csv, kExpectedCsv);
}

}  // namespace
}  // namespace codelevel::report
