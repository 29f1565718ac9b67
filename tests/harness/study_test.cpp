// Study files: parsing, errors naming file and line, overrides, canonical round trip, planning
// (cell names, seeds, run ids) and the shipped studies.
#include <gtest/gtest.h>

#include <set>

#include "common/data_path.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "common/rng.h"
#include "harness/run_plan.h"
#include "harness_test_util.h"
#include "results/study.h"

namespace codelevel::harness {

using namespace results;
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_study(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Study, ParsesEveryKey) {
  const Study s = parse_study(R"(name = "x"
description = "d"
reduced = true
paper_table = "table2"
score = "max"
agents = 4
steps = 2048
envs = ["Hopper-v2"]
algos = ["ppo", "trpo"]
set = ["ppo_epochs=2"]
[tolerance]
relative = 0.2
[[grid]]
key = "policy_lr"
values = [1e-5, 8e-5, 1.5e-4]
[[grid]]
key = "reward_scaling"
values = ["returns", "none"]
)",
                              "s.toml");
  EXPECT_EQ(s.name, "x");
  EXPECT_TRUE(s.reduced);
  EXPECT_EQ(s.score, "max");
  EXPECT_EQ(s.agents, 4);
  ASSERT_TRUE(s.tolerance);
  EXPECT_DOUBLE_EQ(*s.tolerance, 0.2);
  ASSERT_EQ(s.grid.size(), 2u);
  EXPECT_EQ(s.grid[0].values, (std::vector<std::string>{"1e-05", "8e-05", "0.00015"}));
  EXPECT_EQ(s.grid[1].values, (std::vector<std::string>{"returns", "none"}));
  // Canonical TOML reads back to the same study.
  const Study back = parse_study(study_to_toml(s), "back");
  EXPECT_EQ(study_to_toml(back), study_to_toml(s));
  EXPECT_EQ(back.grid[0].values, s.grid[0].values);
}

// A float -0.0 keeps its sign through the canonical form (as "-0", an integer, it read back as 0:
// found by fuzz_study).
TEST(Study, NegativeZeroIsAFixedPointOfTheCanonicalForm) {
  const Study s = parse_study(R"(name = "z"
agents = 1
steps = 2048
envs = ["Hopper-v2"]
algos = ["ppo"]
[[grid]]
key = "observation_clipping"
values = [-0.0, 0, 10.0]
)",
                              "z.toml");
  EXPECT_EQ(s.grid[0].values, (std::vector<std::string>{"-0.0", "0", "10"}));
  const std::string canonical = study_to_toml(s);
  EXPECT_EQ(study_to_toml(parse_study(canonical, "back")), canonical);
}

// A [report] key the canonical form could not write back (its formatter leaves keys unquoted) is
// an error naming it (found by fuzz_study: standing = { "H'pper-v2" = 1.5 }).
TEST(Study, ReportKeysMustBeBare) {
  const std::string head =
      "name = \"r\"\nagents = 1\nsteps = 2048\nenvs = [\"Hopper-v2\"]\n"
      "algos = [\"ppo\"]\n[report]\n";
  EXPECT_NE(error_of(head + "standing = { \"H'pper-v2\" = 1.5 }\n")
                .find("s.toml:7: key 'H'pper-v2' in 'report.standing' may only contain"),
            std::string::npos);
  EXPECT_NE(error_of(head + "[[report.figure]]\n\"a b\" = 1\n").find("'report.figure'"),
            std::string::npos);
  const Study s = parse_study(head + "standing = { \"Hopper-v2\" = 1.5 }\n", "s.toml");
  const std::string canonical = study_to_toml(s);
  EXPECT_EQ(study_to_toml(parse_study(canonical, "back")), canonical);
}

TEST(Study, ErrorsNameFileAndLine) {
  EXPECT_NE(error_of("name = \"x\"\nagents = 3\nsteps = [\n").find("s.toml:"), std::string::npos);
  const std::string bad_line = error_of("name = \"x\"\nagents = 3\nsteps = 10\nenvs = [oops]\n");
  EXPECT_NE(bad_line.find("s.toml:4"), std::string::npos) << bad_line;
  EXPECT_NE(bad_line.find("malformed TOML"), std::string::npos) << bad_line;
  const std::string unknown = error_of(
      "name = \"x\"\nagents = 3\nsteps = 10\nenvs = [\"Hopper-v2\"]\nalgos = "
      "[\"ppo\"]\nagnets = 4\n");
  EXPECT_NE(unknown.find("s.toml:6"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("agnets"), std::string::npos) << unknown;
  EXPECT_NE(error_of("name = \"x\"\nagents = \"3\"\n").find("'agents' must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of("name = \"x\"\n").find("missing key"), std::string::npos);
  EXPECT_NE(error_of("name = \"x\"\nagents = 1\nsteps = 1\nenvs = [\"Hopper-v2\"]\nalgos = "
                     "[\"ppo\"]\nscore = \"best\"\n")
                .find("score"),
            std::string::npos);
}

TEST(Study, UnknownStudyAndBadCellsAreInputErrors) {
  try {
    load_study("no-such-study");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown study 'no-such-study'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("table2"), std::string::npos);  // lists known ones
  }
  Study s = parse_study(testing::tiny_study("t", 1), "t.toml");
  s.algos = {"ppo", "nope"};
  EXPECT_THROW(plan_study(s), InputError);
  s = parse_study(testing::tiny_study("t", 1), "t.toml");
  s.sets.push_back("no_such_key=1");
  EXPECT_THROW(plan_study(s), InputError);
  s = parse_study(testing::tiny_study("t", 1, 100), "t.toml");  // < one iteration
  EXPECT_THROW(plan_study(s), InputError);
}

TEST(Study, OverridesApply) {
  Study s = parse_study(testing::tiny_study("t", 2), "t.toml");
  StudyOverrides o;
  o.agents = 5;
  o.steps = 512;
  o.algos = std::vector<std::string>{"trpo"};
  o.sets = {"gamma=0.9"};
  apply_overrides(s, o);
  EXPECT_EQ(s.agents, 5);
  const auto plan = plan_study(s);
  ASSERT_EQ(plan.size(), 5u);
  EXPECT_EQ(plan[0].config.iterations, 2);
  EXPECT_DOUBLE_EQ(plan[0].config.gamma, 0.9);
  o = {};
  o.agents = 0;
  EXPECT_THROW(apply_overrides(s, o), InputError);
}

TEST(Plan, CellsSeedsAndIds) {
  Study s = parse_study(testing::tiny_study("t", 3) +
                            "[[grid]]\nkey = \"policy_lr\"\nvalues = [1e-5, 2.2e-4]\n"
                            "[[grid]]\nkey = \"lr_annealing\"\nvalues = [true, false]\n",
                        "t.toml");
  const auto plan = plan_study(s);
  ASSERT_EQ(plan.size(), 2u * 2 * 2 * 3);
  EXPECT_EQ(plan[0].cell, "ppo/Hopper-v2/policy_lr=1e-05/lr_annealing=true");
  EXPECT_EQ(plan[3].cell, "ppo/Hopper-v2/policy_lr=1e-05/lr_annealing=false");
  EXPECT_EQ(plan[6].cell, "ppo/Hopper-v2/policy_lr=0.00022/lr_annealing=true");
  EXPECT_EQ(plan[12].cell, "trpo/Hopper-v2/policy_lr=1e-05/lr_annealing=true");
  EXPECT_DOUBLE_EQ(plan[6].config.policy_lr, 2.2e-4);
  EXPECT_FALSE(plan[3].config.opt.lr_annealing);
  EXPECT_EQ(plan[2].replicate, 2);
  EXPECT_EQ(plan[2].seed,
            derive_seed(fnv1a64("codelevel-agent/" + plan[2].config_hash), "replicate#2"));
  EXPECT_EQ(plan[2].run_id,
            plan[2].config_hash + "-" + std::to_string(plan[2].seed) + "-" + numerics_version());
  std::set<std::string> ids;
  for (const auto& r : plan) ids.insert(r.run_id);
  EXPECT_EQ(ids.size(), plan.size());
  // Deterministic, and seeds do not depend on the number of agents.
  const auto again = plan_study(s);
  for (std::size_t i = 0; i < plan.size(); ++i) EXPECT_EQ(again[i].run_id, plan[i].run_id);
  s.agents = 5;
  EXPECT_EQ(plan_study(s)[2].seed, plan[2].seed);
}

TEST(Plan, ShippedStudies) {
  const std::map<std::string, std::size_t> runs = {{"table2", 960},   {"table3", 720},
                                                   {"ablation", 640}, {"trust-region", 90},
                                                   {"quick", 40},     {"push-terminal", 2400}};
  for (const auto& [name, n] : runs) {
    const Study s = load_study(name);
    EXPECT_EQ(plan_study(s).size(), n) << name;
  }
  const Study quick = load_study("quick");
  EXPECT_TRUE(quick.reduced);
  EXPECT_GE(quick.agents, 3);
  EXPECT_EQ(quick.algos.size(), 5u);
  const auto abl = plan_study(load_study("ablation"));
  EXPECT_EQ(abl[0].config.iterations, 488);
  EXPECT_DOUBLE_EQ(abl[0].config.value_lr, 1e-4);
  EXPECT_EQ(abl[0].cell,
            "ppo/Humanoid-v2/value_clipping=true/reward_scaling=returns/"
            "initialization=orthogonal/lr_annealing=true/policy_lr=1e-05");
}

// The push study's push_terminal_observation = true cells are the tables' own cells (the
// released code's default), so they share their runs: same configuration hash, same seeds.
TEST(Plan, PushStudySharesItsBaselineCellsWithTheTables) {
  std::map<std::string, std::string> table;  // algo/env -> config hash
  for (const char* name : {"table2", "table3"}) {
    for (const auto& r : plan_study(load_study(name))) table[r.algo + "/" + r.env] = r.config_hash;
  }
  std::size_t shared = 0, other = 0;
  for (const auto& r : plan_study(load_study("push-terminal"))) {
    const auto it = table.find(r.algo + "/" + r.env);
    ASSERT_NE(it, table.end()) << r.cell;
    if (r.cell.find("push_terminal_observation=true") != std::string::npos) {
      EXPECT_EQ(r.config_hash, it->second) << r.cell;
      ++shared;
    } else {
      EXPECT_NE(r.config_hash, it->second) << r.cell;
      EXPECT_FALSE(r.config.push_terminal_observation) << r.cell;
      ++other;
    }
  }
  EXPECT_EQ(shared, 1200u);
  EXPECT_EQ(other, 1200u);
}

}  // namespace
}  // namespace codelevel::harness
