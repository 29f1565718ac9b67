// Snapshot tests of the report's Markdown and CSV tables on the synthetic store, and the
// structure of the LaTeX table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fixtures.h"
#include "report/results_data_table.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study_results.h"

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

// The configuration of one finished cell in the report's Markdown, as a collapsed block.
std::string config_details(const std::string& cell, const std::string& config_hash,
                           const std::string& toml) {
  return "<details><summary>" + cell + ": configuration " + config_hash +
         " (numerics version test0001+float32)</summary>\n\n```\n" + toml + "```\n\n</details>\n";
}

const std::string kPpoToml = "step = \"ppo\"\nclip_eps = 0.2\nmax_kl = 0.01\n";
const std::string kTrpoToml = "step = \"trpo\"\nmax_kl = 0.07\nclip_eps = 0.2\n";

const std::string kExpectedMarkdown =
    R"MD(# codelevel report: synth (reduced protocol)

Synthetic Table 2 check.

**REDUCED PROTOCOL: fewer agents and/or env steps than the paper; not a reproduction of its numbers.**

- Numbers: score final5 (mean of the last 5 iterations' mean episode return) per agent; each cell: mean over agents [95% percentile bootstrap CI, 1000 resamples, seed derived from report seed 0 and the cell name] and the number of agents (no CI below 2 agents).
- Study: 4 agents per cell requested, 20480 env steps per agent; definition as run, from the store.
- Store: results.db; runs of numerics version(s) test0001+float32; report by codelevel testversion.
- Compute: 28 finished agents; training CPU time 0.00 core-hours over the 0 with a recorded CPU time (28 trained before it was recorded: 0.10 h of wall time); wall time 0.10 h summed over the agents.
- Paper: Engstrom, Ilyas et al., Implementation Matters in Deep Policy Gradients, ICLR 2020, Table 2 (label tab:trpoplus): Full ablation of step choices (PPO or TRPO) and presence of code-level optimizations; >= 80 agents per estimate, 1000-sample bootstrap, 95% CIs.

## Results

| Step | Walker2d-v2 | paper | vs paper | Hopper-v2 | paper | vs paper |
|---|---|---|---|---|---|---|
| PPO | 3292 [3252, 3332] (n=4) | 3292 [3157, 3426] | CIs overlap, +0 (+0.0%) | 2513 [2473, 2553] (n=4) | 2513 [2391, 2632] | CIs overlap, +0 (+0.0%) |
| PPO-M | 2735 [2695, 2775] (n=4) | 2735 [2602, 2866] | CIs overlap, +0 (+0.0%) | missing | 2142 [2008, 2279] | - |
| TRPO | 2991 [2951, 3031] (n=4) | 2791 [2709, 2873] | ours higher, +200 (+7.2%) | 2043 [2003, 2083] (n=4) | 2043 [1948, 2136] | CIs overlap, +0 (+0.0%) |
| TRPO+ | 3050 [3000, 3090] (n=4) | 3050 [2976, 3126] | CIs overlap, +0 (+0.0%) | 2466 [2426, 2506] (n=4) | 2466 [2381, 2549] | CIs overlap, +0 (+0.0%) |
| AAI | 256 [148, 364] | 242 | consistent with the paper's, +14 (+5.8%) | missing | 99 | - |
| ACLI | 557 [449, 665] | 557 | consistent with the paper's, +0 (+0.0%) | missing | 421 (recomputed 423) | - |

6/7 cells consistent with the paper (95% CIs overlap); 1 ours higher, 0 ours lower; 1 of 8 cells missing.

AAI/ACLI: 2/2 consistent with the paper's at 95%; 0 ours higher, 0 ours lower.

- Each verdict tests ours minus the paper's, counting both sides' sampling error.
- It projects Welch intervals of the four differences between our contrasts' sizes and the paper's (each at 97.5%; the paper's standard errors from its cells' CIs).
- Each of our CIs projects Welch intervals of the metric's two contrasts, each at 97.5%; a bootstrap of the maximum under-covers.

## Differences from the paper and what was tested

Below is each cell whose 95% CI excludes the paper's, and each cell a study declares it explains ([report] explains) after its CI has come to overlap the paper's. Under each are those studies and each of their cells, with:

- its mean [95% CI] (n);
- its verdict against the paper's CI;
- its difference to this table's cell, with a two-sided Welch t-test (p < 0.05 counts as moving the score, not corrected for the number of cells tested).

A cell that shares runs with the table's cell runs the table's own configuration. It is tested against the table cell's other agents only (independent samples) and does not count as a candidate's effect.

- trpo/Walker2d-v2: ours 2991 [2951, 3031] (n=4), paper 2791 [2709, 2873]: ours higher, +200 (+7.2%)
  - **trpo/Walker2d-v2: no candidate tested yet.**

## Trust regions (paper Figure 2)

The stored trust-region diagnostics are measured every diagnostics_every iterations, on the train batch and on a heldout batch of the same policy. Per agent, the table has three measures (KL is KL(old || new)), and each cell is the mean over agents:

- the share of its measurements whose max ratio pi_new / pi_sample exceeds 1 + eps (eps: clip_eps of the task's PPO cells);
- the share whose mean KL stays within delta (a TRPO-step cell's own max_kl; for a PPO-step cell, max_kl of the task's TRPO cell);
- its mean KL over the first, middle and last third of its iterations;
- the cell's 95% CI over agents: a Wilson score interval with the agents as trials for the two shares, a percentile bootstrap for the KL thirds.

The paper's claims (section 5 and Figure 2, on Humanoid-v2, with appendix plots for the other tasks) are checked on the train batch of every task with diagnostics. A share claim holds when its CI lies above 1/2 ("most measurements"). A trend holds when the CI of the difference of thirds lies above 0. A CI on the other side reverses the claim.

| Cell | Task | batch | agents | measurements | max ratio > 1 + eps: share | mean KL <= delta: share | mean KL: first / middle / last third |
|---|---|---|---|---|---|---|---|
| PPO | Walker2d-v2 | train | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| PPO | Walker2d-v2 | heldout | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| PPO-M | Walker2d-v2 | train | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| PPO-M | Walker2d-v2 | heldout | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO | Walker2d-v2 | train | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO | Walker2d-v2 | heldout | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO+ | Walker2d-v2 | train | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO+ | Walker2d-v2 | heldout | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| PPO | Hopper-v2 | train | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| PPO | Hopper-v2 | heldout | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO | Hopper-v2 | train | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO | Hopper-v2 | heldout | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO+ | Hopper-v2 | train | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |
| TRPO+ | Hopper-v2 | heldout | 4 | 20 | 0.80 [0.34, 0.97] (1 + eps = 1.2) | 1.00 [0.51, 1.00] (delta = 0.07) | 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009] |

- PPO, PPO-M and TRPO keep no ratio trust region (max ratio > 1.2 in most measurements) on Walker2d-v2: **not resolved**: share of each agent's measurements: PPO 0.80 [0.34, 0.97] (4 agents, 16 of 20 measurements above 1.2); PPO-M 0.80 [0.34, 0.97] (4 agents, 16 of 20 measurements above 1.2); TRPO 0.80 [0.34, 0.97] (4 agents, 16 of 20 measurements above 1.2)
- TRPO keeps its mean-KL trust region (mean KL <= 0.07 in every measurement) on Walker2d-v2: **holds**: 20 of 20 measurements of 4 agents within 0.07; the largest mean KL 0.009
- PPO and PPO-M keep the mean KL within TRPO's bound 0.07 (in most measurements) on Walker2d-v2: **holds**: share of each agent's measurements: PPO 1.00 [0.51, 1.00] (4 agents, 20 of 20 measurements within 0.07); PPO-M 1.00 [0.51, 1.00] (4 agents, 20 of 20 measurements within 0.07)
- PPO-M's mean KL trends up over training (last third above the first) on Walker2d-v2: **holds**: mean KL by third 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009]; last minus first +0.007 [+0.007, +0.007] (4 agents)
- PPO's mean KL peaks mid-training, then falls (middle third above the first and the last) on Walker2d-v2: **reversed**: mean KL by third 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009]; middle minus first +0.004 [+0.004, +0.004], middle minus last -0.003 [-0.003, -0.003] (4 agents)
- The heldout batch gives the same verdicts (the paper: little qualitative difference) on Walker2d-v2: **holds**: 5 of 5 claims have the same verdict on both batches
- PPO and TRPO keep no ratio trust region (max ratio > 1.2 in most measurements) on Hopper-v2: **not resolved**: share of each agent's measurements: PPO 0.80 [0.34, 0.97] (4 agents, 16 of 20 measurements above 1.2); TRPO 0.80 [0.34, 0.97] (4 agents, 16 of 20 measurements above 1.2)
- TRPO keeps its mean-KL trust region (mean KL <= 0.07 in every measurement) on Hopper-v2: **holds**: 20 of 20 measurements of 4 agents within 0.07; the largest mean KL 0.009
- PPO keeps the mean KL within TRPO's bound 0.07 (in most measurements) on Hopper-v2: **holds**: share of each agent's measurements: PPO 1.00 [0.51, 1.00] (4 agents, 20 of 20 measurements within 0.07)
- PPO's mean KL peaks mid-training, then falls (middle third above the first and the last) on Hopper-v2: **reversed**: mean KL by third 0.002 [0.002, 0.002] / 0.006 [0.006, 0.006] / 0.009 [0.009, 0.009]; middle minus first +0.004 [+0.004, +0.004], middle minus last -0.003 [-0.003, -0.003] (4 agents)
- The heldout batch gives the same verdicts (the paper: little qualitative difference) on Hopper-v2: **holds**: 4 of 4 claims have the same verdict on both batches

## Claims of the paper

- ACLI > AAI on Walker2d-v2: **holds** (CIs disjoint): ACLI 557 [429, 685] vs AAI 256 [128, 384] (each interval 97.5%, so that both hold together at 95%); paper: ACLI 557, AAI 242
- ACLI > AAI on Hopper-v2: **not resolved** (missing cells): needs PPO, PPO-M, TRPO and TRPO+ with >= 2 agents each on Hopper-v2; ppo-m/Hopper-v2
- TRPO+ > TRPO on Walker2d-v2: **not resolved** (CIs overlap): TRPO+ 3050 [3000, 3090] vs TRPO 2991 [2951, 3031], difference +59; Welch t-test p = 0.157
- TRPO+ > TRPO on Hopper-v2: **holds** (CIs disjoint): TRPO+ 2466 [2426, 2506] vs TRPO 2043 [2003, 2083], difference +423; Welch t-test p = 2.49e-05

## Aggregates across tasks (rliable)

Normalised score = (score - random) / (reference - random), per task:

- Walker2d-v2: random 2, a uniform-random policy's mean episode return over 100 episodes (seed 0, reference/random-policy-scores.toml); reference 3292, the paper's PPO mean.
- Hopper-v2: random 16, a uniform-random policy's mean episode return over 100 episodes (seed 0, reference/random-policy-scores.toml); reference 2513, the paper's PPO mean.

Tasks weigh equally, whatever their agent counts.

- IQM: of all agents, each task's agents weighted 1/(tasks x agents).
- Mean and median: of the task means.
- Optimality gap: the mean shortfall below 1 (lower is better).
- CIs: 95% stratified bootstrap (agents resampled within each task), 50000 resamples.

| Algorithm | agents | IQM | mean | median | optimality gap |
|---|---|---|---|---|---|
| PPO | 8 | 1.00 [0.99, 1.01] | 1.00 [0.99, 1.01] | 1.00 [0.99, 1.01] | 0.01 [0.00, 0.01] |
| PPO-M | - | not computed: ppo-m/Hopper-v2 has no agent with a score | - | - | - |
| TRPO | 8 | 0.86 [0.85, 0.87] | 0.86 [0.85, 0.87] | 0.86 [0.85, 0.87] | 0.14 [0.13, 0.15] |
| TRPO+ | 8 | 0.95 [0.94, 0.97] | 0.95 [0.94, 0.96] | 0.95 [0.94, 0.96] | 0.05 [0.04, 0.06] |

- P(TRPO+ > TRPO), averaged over tasks: 0.91 [0.72, 1.00]
- P(PPO > PPO-M), averaged over tasks: not computed (ppo-m/Hopper-v2 has no agent with a score)

## Regression check against the paper

- check against the paper (Engstrom, Ilyas et al., Implementation Matters in Deep Policy Gradients, ICLR 2020, Table 2 (label tab:trpoplus): Full ablation of step choices (PPO or TRPO) and presence of code-level optimizations)
  - tolerance 15% of the reference mean as the minimum effect to detect
  - two-sided Welch test at alpha 0.05, 80% power required
- protocol difference: budget 20480 env steps per agent, the paper's 999424
- protocol note: task set: the paper also reports Humanoid-v2, which this study does not run
- protocol note: score: the paper does not state its per-agent score

- ppo/Walker2d-v2: **INCONCLUSIVE**: not comparable: budget 20480 env steps per agent, the paper's 999424
- ppo/Hopper-v2: **INCONCLUSIVE**: not comparable: budget 20480 env steps per agent, the paper's 999424
- ppo-m/Walker2d-v2: **INCONCLUSIVE**: not comparable: budget 20480 env steps per agent, the paper's 999424
- ppo-m/Hopper-v2: **INCONCLUSIVE**: no runs in the store
- trpo/Walker2d-v2: **INCONCLUSIVE**: not comparable: budget 20480 env steps per agent, the paper's 999424
- trpo/Hopper-v2: **INCONCLUSIVE**: not comparable: budget 20480 env steps per agent, the paper's 999424
- trpo-plus/Walker2d-v2: **INCONCLUSIVE**: not comparable: budget 20480 env steps per agent, the paper's 999424
- trpo-plus/Hopper-v2: **INCONCLUSIVE**: not comparable: budget 20480 env steps per agent, the paper's 999424

## Missing cells

- ppo-m/Hopper-v2: no runs in the store

## Notes

- The paper's printed Hopper-v2 ACLI 421 cannot be reproduced from its own table: its printed (rounded) means give 423, and since each mean is rounded to an integer the value from unrounded means lies in (422, 424); the printed cell is a typo or was computed from other data. We compare with the printed value and show the recomputed one.
- Reduced protocol: this study runs fewer agents and/or env steps than the paper; its numbers are not a reproduction of the paper's tables.
- The paper does not state which per-agent score its tables use; ours use final5.
- Some cells have 4 agents, fewer than the paper's >= 80 per estimate, so their CIs are wider.

## Configuration and numerics version of every cell

| cell | finished | failed | pending/running | seeds | config hash | numerics version | mean wall time [s] | mean CPU time [s] |
|---|---|---|---|---|---|---|---|---|
| ppo/Walker2d-v2 | 4 | 0 | 0 | 1000 1001 1002 1003 | cfg-ppo | test0001+float32 | 12.5 | - |
| ppo/Hopper-v2 | 4 | 0 | 0 | 1000 1001 1002 1003 | cfg-ppo | test0001+float32 | 12.5 | - |
| ppo-m/Walker2d-v2 | 4 | 0 | 0 | 1000 1001 1002 1003 | cfg-ppo-m | test0001+float32 | 12.5 | - |
| ppo-m/Hopper-v2 | 0 | 0 | 0 | - | - | - | - | - |
| trpo/Walker2d-v2 | 4 | 0 | 0 | 1000 1001 1002 1003 | cfg-trpo | test0001+float32 | 12.5 | - |
| trpo/Hopper-v2 | 4 | 0 | 0 | 1000 1001 1002 1003 | cfg-trpo | test0001+float32 | 12.5 | - |
| trpo-plus/Walker2d-v2 | 4 | 0 | 0 | 1000 1001 1002 1003 | cfg-trpo-plus | test0001+float32 | 12.5 | - |
| trpo-plus/Hopper-v2 | 4 | 0 | 0 | 1000 1001 1002 1003 | cfg-trpo-plus | test0001+float32 | 12.5 | - |

)MD" +
    config_details("ppo/Walker2d-v2", "cfg-ppo", kPpoToml) + "\n" +
    config_details("ppo/Hopper-v2", "cfg-ppo", kPpoToml) + "\n" +
    config_details("ppo-m/Walker2d-v2", "cfg-ppo-m", kPpoToml) + "\n" +
    config_details("trpo/Walker2d-v2", "cfg-trpo", kTrpoToml) + "\n" +
    config_details("trpo/Hopper-v2", "cfg-trpo", kTrpoToml) + "\n" +
    config_details("trpo-plus/Walker2d-v2", "cfg-trpo-plus", kTrpoToml) + "\n" +
    config_details("trpo-plus/Hopper-v2", "cfg-trpo-plus", kTrpoToml);

const char* kExpectedCsv =
    R"CSV(kind,study,reduced,cell,algo,env,grid,score,agents,failed,unfinished,no_score,mean,ci_lo,ci_hi,ci_method,confidence,resamples,seed,paper_mean,paper_ci_lo,paper_ci_hi,paper_recomputed,verdict,verdict_reason,diff,rel_diff,tolerance,check,check_reason,min_detectable_diff,power_at_tolerance,check_p,check_adjusted_p
cell,synth,true,ppo/Walker2d-v2,ppo,Walker2d-v2,,final5,4,0,0,0,3292,3252,3332,percentile,0.95,1000,13809922578419486925,3292,3157,3426,,overlap,,0,0,0.15,inconclusive,"not comparable: budget 20480 env steps per agent, the paper's 999424",,,,
cell,synth,true,ppo/Hopper-v2,ppo,Hopper-v2,,final5,4,0,0,0,2513,2473,2553,percentile,0.95,1000,11952852751623194570,2513,2391,2632,,overlap,,0,0,0.15,inconclusive,"not comparable: budget 20480 env steps per agent, the paper's 999424",,,,
cell,synth,true,ppo-m/Walker2d-v2,ppo-m,Walker2d-v2,,final5,4,0,0,0,2735,2695,2775,percentile,0.95,1000,15590283068793233292,2735,2602,2866,,overlap,,0,0,0.15,inconclusive,"not comparable: budget 20480 env steps per agent, the paper's 999424",,,,
cell,synth,true,ppo-m/Hopper-v2,ppo-m,Hopper-v2,,final5,0,0,0,0,,,,percentile,0.95,1000,8215400993627656124,2142,2008,2279,,,,,,0.15,inconclusive,no runs in the store,,,,
cell,synth,true,trpo/Walker2d-v2,trpo,Walker2d-v2,,final5,4,0,0,0,2991,2951,3031,percentile,0.95,1000,14373859132644006163,2791,2709,2873,,higher,,200,0.07165890361877464,0.15,inconclusive,"not comparable: budget 20480 env steps per agent, the paper's 999424",,,,
cell,synth,true,trpo/Hopper-v2,trpo,Hopper-v2,,final5,4,0,0,0,2043,2003,2083,percentile,0.95,1000,16227169190908849435,2043,1948,2136,,overlap,,0,0,0.15,inconclusive,"not comparable: budget 20480 env steps per agent, the paper's 999424",,,,
cell,synth,true,trpo-plus/Walker2d-v2,trpo-plus,Walker2d-v2,,final5,4,0,0,0,3050,3000,3090,percentile,0.95,1000,5014955975842690244,3050,2976,3126,,overlap,,0,0,0.15,inconclusive,"not comparable: budget 20480 env steps per agent, the paper's 999424",,,,
cell,synth,true,trpo-plus/Hopper-v2,trpo-plus,Hopper-v2,,final5,4,0,0,0,2466,2426,2506,percentile,0.95,1000,14118883622924350007,2466,2381,2549,,overlap,,0,0,0.15,inconclusive,"not comparable: budget 20480 env steps per agent, the paper's 999424",,,,
aai,synth,true,aai/Walker2d-v2,,Walker2d-v2,,final5,,,,,256,147.95797003839894,364.04202996160103,projection-welch,0.95,0,,242,,,242,overlap,,14,0.05785123966942149,,,,,,,
acli,synth,true,acli/Walker2d-v2,,Walker2d-v2,,final5,,,,,557,448.95797003839897,665.0420299616011,projection-welch,0.95,0,,557,,,557,overlap,,0,0,,,,,,,
aai,synth,true,aai/Hopper-v2,,Hopper-v2,,final5,,,,,,,,projection-welch,0.95,0,,99,,,99,,,,,,,,,,,
acli,synth,true,acli/Hopper-v2,,Hopper-v2,,final5,,,,,,,,projection-welch,0.95,0,,421,,,423,,,,,,,,,,,
iqm,synth,true,iqm/ppo,ppo,,,final5,8,,,,1,0.9859106760097313,1.0140893239902686,percentile,0.95,50000,7347288557334602577,,,,,,,,,,,,,,,
mean_normalised,synth,true,mean/ppo,ppo,,,final5,8,,,,1,0.9889498097453383,1.0105669929927017,percentile,0.95,50000,17277163271046453084,,,,,,,,,,,,,,,
median_normalised,synth,true,median/ppo,ppo,,,final5,8,,,,1,0.9889498097453383,1.0110501902546618,percentile,0.95,50000,18105163015941779331,,,,,,,,,,,,,,,
optimality_gap,synth,true,optimality-gap/ppo,ppo,,,final5,8,,,,0.007044661995134385,0.0015195668678035235,0.013571139187347092,percentile,0.95,50000,1586806092985076900,,,,,,,,,,,,,,,
iqm,synth,true,iqm/ppo-m,ppo-m,,,final5,,,,,,,,percentile,0.95,50000,,,,,,,,,,,,,,,,
mean_normalised,synth,true,mean/ppo-m,ppo-m,,,final5,,,,,,,,percentile,0.95,50000,,,,,,,,,,,,,,,,
median_normalised,synth,true,median/ppo-m,ppo-m,,,final5,,,,,,,,percentile,0.95,50000,,,,,,,,,,,,,,,,
optimality_gap,synth,true,optimality-gap/ppo-m,ppo-m,,,final5,,,,,,,,percentile,0.95,50000,,,,,,,,,,,,,,,,
iqm,synth,true,iqm/trpo,trpo,,,final5,8,,,,0.8620639122280618,0.8470081937138727,0.87422044717049,percentile,0.95,50000,2207973466600966566,,,,,,,,,,,,,,,
mean_normalised,synth,true,mean/trpo,trpo,,,final5,8,,,,0.8601311231802213,0.8490809329255595,0.8711813134348829,percentile,0.95,50000,4701563139163193937,,,,,,,,,,,,,,,
median_normalised,synth,true,median/trpo,trpo,,,final5,8,,,,0.8601311231802213,0.8490809329255595,0.8711813134348829,percentile,0.95,50000,2828778738014165248,,,,,,,,,,,,,,,
optimality_gap,synth,true,optimality-gap/trpo,trpo,,,final5,8,,,,0.13986887681977875,0.128818686565117,0.1509190670744405,percentile,0.95,50000,7209908597662944986,,,,,,,,,,,,,,,
iqm,synth,true,iqm/trpo-plus,trpo-plus,,,final5,8,,,,0.9518807013414249,0.9397241663989967,0.9669364198556138,percentile,0.95,50000,13523697582787369123,,,,,,,,,,,,,,,
mean_normalised,synth,true,mean/trpo-plus,trpo-plus,,,final5,8,,,,0.9538134903892654,0.9427633001346037,0.9648636806439272,percentile,0.95,50000,11554327609025145235,,,,,,,,,,,,,,,
median_normalised,synth,true,median/trpo-plus,trpo-plus,,,final5,8,,,,0.9538134903892654,0.9427633001346037,0.9648636806439272,percentile,0.95,50000,5753206409923583065,,,,,,,,,,,,,,,
optimality_gap,synth,true,optimality-gap/trpo-plus,trpo-plus,,,final5,8,,,,0.04683740795290775,0.03660581712063225,0.05723669986539631,percentile,0.95,50000,954054038381403753,,,,,,,,,,,,,,,
probability_of_improvement,synth,true,poi/trpo-plus/trpo,trpo-plus>trpo,,,final5,,,,,0.90625,0.71875,1,percentile,0.95,50000,10773775750884570555,,,,,,,,,,,,,,,
probability_of_improvement,synth,true,poi/ppo/ppo-m,ppo>ppo-m,,,final5,,,,,,,,percentile,0.95,50000,,,,,,,,,,,,,,,,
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

// The data table behind the CSV: every row one cell per column, numbers typed (the snapshot
// above is its CSV rendering).
TEST(ReportTables, ResultsDataTableHasTypedNumbersInEveryRow) {
  auto b = build_synth("data-table");
  const doc::Table t = results_data_table(b->report);
  ASSERT_EQ(t.columns.size(), 34u);
  EXPECT_EQ(t.columns[12], "mean");
  ASSERT_FALSE(t.rows.empty());
  for (const std::vector<doc::Cell>& row : t.rows) EXPECT_EQ(row.size(), t.columns.size());
  const std::vector<doc::Cell>& first = t.rows.front();
  EXPECT_EQ(first[0].text.plain(), "cell");
  ASSERT_TRUE(first[12].number.has_value());
  EXPECT_EQ(first[12].number->value, *b->report.summaries[0].mean);
  EXPECT_EQ(first[12].number->format, doc::NumberFormat::integer);
}

}  // namespace
}  // namespace codelevel::report
