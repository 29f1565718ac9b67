// The registered test of a study's grid contrast ([report] contrast, report/grid_contrast.h), as
// its [report.contrast_test] declares it before the agents that test it are trained:
//   [report.contrast_test]
//   registered = "2026-12-25, commit 06352c2"  # when, and where the record is (free text)
//   registered_at = 2026-12-25T03:46:23Z       # when, a TOML offset date-time
//   alpha = 0.05                               # the family's level (Holm)
//   statistics = ["mean", "sd"]                # tested per cell: "mean" (permutation of
//                                              # Welch's t) and/or "sd" (Bonett's sd ratio)
//   permutations = 1000                        # the mean test's permutations
//   tests = 30                                 # the family's size: cells x statistics
//   other_from = 0                             # the other level's tested replicates:
//   other_agents = 16                          #   other_from .. other_from + other_agents - 1
//   other_from_cell = { trpo = { Walker2d-v2 = 8 } }  # optional: a cell's own first replicate
//   baseline_agents = { Hopper-v2 = 80 }       # per task: baseline replicates 0 .. n - 1
//   baseline_agents_cell = { ppo-noclip = { Humanoid-v2 = 32 } }  # optional: a cell's own n
//   other_label = "without the push"           # optional: how verdicts name the other level
//   [[report.contrast_test.family]]            # optional, repeatable: a family of its own
//   label = "Walker2d-v2's ACLI"               #   how the report names it
//   env = "Walker2d-v2"                        #   its task
//   pairs = [["ppo", "ppo-m"], ["trpo-plus", "trpo"]]  # one test per contrast a - b
//   alpha = 0.05                               #   its level (Holm over its tests)
// A cell whose tested agents are not all there enters the family with p = 1. Agents beyond the
// tested replicates are shown in the contrast table, not tested. A family's test of pair (a, b)
// compares the contrast a - b at the other level with the same contrast at the baseline, on the
// tested replicates above (report/contrast_family.h).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "report/stored_results.h"

namespace codelevel::report {

// A statistic of the registered contrast test.
enum class ContrastStatistic {
  mean,  // "mean": other - baseline mean, permutation test of Welch's t
  sd,    // "sd": sd(other) / sd(baseline), Bonett's test of ratio 1
};

// The name of a statistic as a study file spells it ("mean", "sd").
const char* contrast_statistic_name(ContrastStatistic statistic);

// A registered family of contrasts of contrasts on one task ([[report.contrast_test.family]]).
struct ContrastFamilyDeclaration {
  std::string label;                                       // how the report names the family
  std::string env;                                         // env id of its task
  std::vector<std::pair<std::string, std::string>> pairs;  // per test, algorithm ids (a, b)
  double alpha = 0.05;                                     // the family's level, in (0, 0.5]
};

// A study's registered contrast test, validated against the study.
struct ContrastTestDeclaration {
  std::string registered;                           // when and where registered (free text)
  std::string registered_at;                        // UTC "YYYY-MM-DDTHH:MM:SSZ"
  double alpha = 0.05;                              // family-wise level, in (0, 0.5]
  std::vector<ContrastStatistic> statistics;        // in declared order, each once
  int permutations = 1000;                          // the mean test's permutations (>= 1)
  int tests = 0;                                    // family size: contrasts x statistics
  int other_from = 0;                               // first tested replicate of the other level
  int other_agents = 0;                             // tested replicates of the other level (>= 2)
  std::map<std::string, int> other_from_cell;       // "<algo>/<env>" -> its first replicate
  std::map<std::string, int> baseline_agents;       // env id -> baseline replicates 0 .. n - 1
  std::map<std::string, int> baseline_agents_cell;  // "<algo>/<env>" -> its n
  std::string other_label;  // the other level in verdicts ("" : "at <key> = <value>")
  std::vector<ContrastFamilyDeclaration> families;  // families of their own, in declared order

  // The first tested replicate of the other level of `algo` on `env`.
  int other_first(const std::string& algo, const std::string& env) const;
  // The number of tested baseline replicates of `algo` on `env`.
  int baseline_size(const std::string& algo, const std::string& env) const;
  // True if `statistic` is tested.
  bool tests_statistic(ContrastStatistic statistic) const;
};

// The [report.contrast_test] table `node` of `study`, whose contrast is on grid key `key`;
// throws InputError naming study.source and the key for a missing, unknown or malformed key, a
// cell or task not of the study, a task without its baseline size, a `tests` other than the
// study's contrasts times the statistics, or a malformed family (a missing or unknown key, a
// task or algorithm not of the study, a pair of one algorithm or named twice, a repeated label,
// a study with a grid key besides `key`).
ContrastTestDeclaration contrast_test_declaration(const Study& study, const toml::node& node,
                                                  const std::string& key);

}  // namespace codelevel::report
