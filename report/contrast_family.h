// A registered family of contrasts of contrasts on one task ([[report.contrast_test.family]],
// report/contrast_test_declaration.h): the push study's Walker2d-v2 ACLI family. Per pair (a, b)
// of algorithms, the contrast a - b at the grid key's other level minus the same contrast at the
// baseline level:
//   D = (mean(a other) - mean(b other)) - (mean(a baseline) - mean(b baseline)),
// on each arm's tested replicates (the other level's test.other_first .. + other_agents - 1, the
// baseline's 0 .. baseline_size - 1, as the main family takes them). Its test is the four-arm
// Welch test (stats/power.h: contrast_arm of two contrast_arms, t distribution):
//   se^2 = sum_i s_i^2 / n_i,  df = se^4 / sum_i (s_i^2 / n_i)^2 / (n_i - 1),
//   interval D +- t_{df, (1 + confidence) / 2} se,  p = 2 P(T_df > |D| / se).
// The family's p are Holm-adjusted together (stats/multiple_testing.h); a test whose arms lack a
// tested agent enters with p = 1. Verdict: "differs" when the Holm-adjusted p < alpha.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "report/contrast_test_declaration.h"
#include "report/grid_contrast.h"

namespace codelevel::report {

// The four-arm Welch comparison of two contrasts.
struct FourArmWelch {
  double estimate = 0.0;        // D, score units
  double lo = 0.0;              // lower end of D's interval, score units
  double hi = 0.0;              // upper end of D's interval, score units
  double confidence = 0.0;      // two-sided coverage of [lo, hi], dimensionless
  double se = 0.0;              // standard error of D, score units
  double df = 0.0;              // Welch-Satterthwaite df of the four arms (infinity if se = 0)
  double p = 1.0;               // two-sided p of D = 0, t distribution
  double min_detectable = 0.0;  // |D| detected with 80% power at `alpha`, unadjusted; score units
};

// The four-arm Welch comparison of (a_other - b_other) - (a_base - b_base) with an interval at
// `confidence` and the detectable difference at level `alpha`. Throws InputError if an arm has
// fewer than 2 scores or a non-finite one, or for a level outside (0, 1).
FourArmWelch four_arm_welch(std::span<const double> a_other, std::span<const double> b_other,
                            std::span<const double> a_base, std::span<const double> b_base,
                            double confidence, double alpha);

// One arm of a family's test: an algorithm's cell at one level, its tested replicates.
struct FamilyArm {
  std::string algo;    // algorithm id
  bool other = false;  // the grid key's other level (false: the baseline)
  int from = 0;        // first tested replicate
  int agents = 0;      // tested replicates from .. from + agents - 1
  int found = 0;       // of them, those with a score
};

// One test of a family: the contrast a - b.
struct FamilyTest {
  std::string a;                  // algorithm id of the contrast's first term
  std::string b;                  // algorithm id of the term subtracted
  std::array<FamilyArm, 4> arms;  // a other, b other, a baseline, b baseline
  bool tested = false;            // every arm has all its tested agents
  FourArmWelch welch;             // the comparison, if tested
  double planned_detectable = 0;  // if untested with both baselines of >= 2 agents: the
                                  // detectable difference with the other level's arms of their
                                  // registered sizes and the baselines' sds; 0 otherwise; score
                                  // units
  double p = 1.0;                 // unadjusted two-sided p; 1 if not tested
  double holm_p = 1.0;            // Holm-adjusted over the family
  bool differs = false;           // holm_p < alpha
};

// A family's tests and verdicts.
struct ContrastFamily {
  std::string label;              // how the report names it
  std::string env;                // env id
  double alpha = 0.05;            // the family's level
  double confidence = 0.95;       // the intervals' coverage, dimensionless
  std::vector<FamilyTest> tests;  // in declared pair order
};

// Holm's adjustment of `family`'s p; sets each holm_p and differs (holm_p < alpha).
void adjust_family(ContrastFamily& family);

// The family `declared` computed on `contrasts` (grid_contrasts' output on the study that
// declares `test`), intervals at `confidence`; an arm without a contrast has no agents.
ContrastFamily contrast_family(const std::vector<GridContrast>& contrasts,
                               const ContrastTestDeclaration& test,
                               const ContrastFamilyDeclaration& declared, double confidence);

// Every family `test` declares, in declared order (contrast_family).
std::vector<ContrastFamily> contrast_families(const std::vector<GridContrast>& contrasts,
                                              const ContrastTestDeclaration& test,
                                              double confidence);

}  // namespace codelevel::report
