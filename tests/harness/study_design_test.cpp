// Studies with a [design]: parsing, the cells a design study plans (standard order, factor order,
// resolved configs), the canonical round trip, one-line errors naming file and line, and the two
// shipped attribution studies.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "common/data_path.h"
#include "common/error.h"
#include "harness/run_plan.h"
#include "results/study.h"
#include "results/study_design.h"

namespace codelevel::harness {

using namespace results;
namespace {

// A study head (lines 1-6) followed by `design`.
std::string study_with(const std::string& design) {
  return "name = \"d\"\nagents = 2\nsteps = 4096\nenvs = [\"Hopper-v2\"]\nalgos = "
         "[\"ppo\"]\nset = [\"diagnostics_every=0\"]\n" +
         design;
}

// 2^(4-1) with D = ABC over four switches (lines 7-22).
const char* kHalfFraction = R"([design]
kind = "fractional-factorial"
generators = ["D = ABC"]
resolution = 4
[[design.factor]]
key = "clip_eps"
levels = [1e32, 0.2]
[[design.factor]]
key = "value_clipping"
levels = [false, true]
[[design.factor]]
key = "reward_scaling"
levels = ["none", "returns"]
[[design.factor]]
key = "activation"
levels = ["relu", "tanh"]
)";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string error_of(const std::string& text) {
  try {
    parse_study(text, "s.toml", check_config_value);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The error, which must be one line naming s.toml and `line` (0: no line), and contain `what`.
void expect_error(const std::string& text, int line, const std::string& what) {
  const std::string e = error_of(text);
  const std::string where = line > 0 ? "s.toml:" + std::to_string(line) + ":" : "s.toml";
  EXPECT_NE(e.find(where), std::string::npos) << e;
  EXPECT_NE(e.find(what), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

// The distinct cells of a plan, in plan order.
std::vector<std::string> plan_cells(const std::vector<PlannedRun>& plan) {
  std::vector<std::string> cells;
  for (const auto& r : plan) {
    if (cells.empty() || cells.back() != r.cell) cells.push_back(r.cell);
  }
  return cells;
}

TEST(StudyDesign, PlansOneCellPerDesignPointInStandardOrder) {
  const Study s = parse_study(study_with(kHalfFraction), "s.toml");
  ASSERT_TRUE(s.design);
  EXPECT_EQ(s.design->design.runs(), 8);
  EXPECT_EQ(s.design->design.resolution(), 4);
  const std::vector<PlannedRun> plan = plan_study(s);
  ASSERT_EQ(plan.size(), 16u);  // 8 points x 2 agents
  const std::vector<std::string> cells = plan_cells(plan);
  ASSERT_EQ(cells.size(), 8u);
  // Run 1: A B C low, D = ABC low; run 2: A high, D high; run 8: all high.
  EXPECT_EQ(cells[0],
            "ppo/Hopper-v2/clip_eps=1e+32/value_clipping=false/reward_scaling=none/"
            "activation=relu");
  EXPECT_EQ(cells[1],
            "ppo/Hopper-v2/clip_eps=0.2/value_clipping=false/reward_scaling=none/"
            "activation=tanh");
  EXPECT_EQ(cells[3],
            "ppo/Hopper-v2/clip_eps=0.2/value_clipping=true/reward_scaling=none/"
            "activation=relu");
  EXPECT_EQ(cells[7],
            "ppo/Hopper-v2/clip_eps=0.2/value_clipping=true/reward_scaling=returns/"
            "activation=tanh");
  EXPECT_EQ(plan[0].replicate, 0);
  EXPECT_EQ(plan[1].replicate, 1);
  EXPECT_EQ(plan[0].cell, cells[0]);
  EXPECT_DOUBLE_EQ(plan[0].config.clip_eps, 1e32);
  EXPECT_FALSE(plan[0].config.opt.value_clipping);
  EXPECT_EQ(plan[0].config.opt.reward_scaling, RewardScalingMode::kNone);
  EXPECT_EQ(plan[0].config.opt.activation, Activation::kRelu);
  EXPECT_DOUBLE_EQ(plan[15].config.clip_eps, 0.2);
  EXPECT_EQ(plan[15].config.opt.activation, Activation::kTanh);
  EXPECT_EQ(plan[0].config.iterations, 2);
  EXPECT_NE(plan[0].seed, plan[2].seed);
}

TEST(StudyDesign, CanonicalTomlRoundTrips) {
  const Study s = parse_study(study_with(kHalfFraction), "s.toml");
  const std::string toml = study_to_toml(s);
  EXPECT_NE(toml.find("generators = [\"D = ABC\"]"), std::string::npos) << toml;
  const Study back = parse_study(toml, "back");
  EXPECT_EQ(study_to_toml(back), toml);
  EXPECT_EQ(plan_cells(plan_study(back)), plan_cells(plan_study(s)));
  // A table design's canonical form pins the generators it used.
  const Study table = parse_study(
      study_with("[design]\nkind = \"fractional-factorial\"\nresolution = 3\n" +
                 std::string(kHalfFraction).substr(std::string(kHalfFraction).find("[[design."))),
      "s.toml");
  EXPECT_EQ(table.design->design.runs(), 8);  // 4 factors, resolution >= III: the 2^(4-1)_IV
  EXPECT_NE(study_to_toml(table).find("generators = [\"D = ABC\"]"), std::string::npos);
}

TEST(StudyDesign, PrintPlanTextShowsGeneratorsAliasesAndMatrix) {
  const Study s = parse_study(study_with(kHalfFraction), "s.toml");
  const std::string t = design_plan_text(*s.design);
  EXPECT_NE(t.find("design: 2^(4-1) fractional factorial, 8 runs, resolution IV"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("generators: D = ABC"), std::string::npos);
  EXPECT_NE(t.find("defining relation: I = ABCD"), std::string::npos);
  EXPECT_NE(t.find("  AB = CD\n"), std::string::npos) << t;
  EXPECT_NE(t.find("  A  (+1 longer)\n"), std::string::npos) << t;
  EXPECT_NE(t.find("  A clip_eps: 1e+32 | 0.2"), std::string::npos) << t;
  EXPECT_NE(t.find("    2  + - - +\n"), std::string::npos) << t;
}

TEST(StudyDesign, BadDeclarationsAreOneLineErrorsNamingFileAndLine) {
  std::string d = kHalfFraction;
  auto with = [&](const std::string& from, const std::string& to) {
    std::string x = d;
    x.replace(x.find(from), from.size(), to);
    return study_with(x);
  };
  expect_error(with("resolution = 4", "resoluton = 4"), 10, "unknown key 'design.resoluton'");
  expect_error(with("levels = [false, true]", "values = [false, true]"), 16,
               "unknown key 'design.factor.values'");
  expect_error(with("levels = [false, true]", "levels = [false, true, false]"), 16,
               "must have exactly 2 levels [low, high], got 3");
  expect_error(with("levels = [false, true]", "levels = [true]"), 16,
               "must have exactly 2 levels [low, high], got 1");
  expect_error(with("levels = [false, true]", "levels = [true, true]"), 16, "two equal levels");
  expect_error(with("key = \"activation\"", "key = \"activaton\""), 21,
               "design factor 'activaton': unknown config key 'activaton'");
  expect_error(with("levels = [false, true]", "levels = [\"no\", \"yes\"]"), 15,
               "design factor 'value_clipping': config key 'value_clipping' must be");
  expect_error(with("key = \"activation\"", "key = \"clip_eps\""), 21, "listed twice");
  expect_error(with("generators = [\"D = ABC\"]", "generators = [\"D = AB\"]"), 10,
               "the generators give resolution III, below the declared IV");
  expect_error(with("generators = [\"D = ABC\"]", "generators = [\"E = ABC\"]"), 9,
               "must define factor D");
  expect_error(with("kind = \"fractional-factorial\"", "kind = \"latin-square\""), 8,
               "unknown design kind");
  expect_error(with("resolution = 4", "resolution = 2"), 10, "must be an integer from 3 (III)");
  expect_error(with("generators = [\"D = ABC\"]\nresolution = 4", "runs = 8\nresolution = 5"), 10,
               "resolution V is out of reach in 8 runs: 4 factors in 8 runs reach at most "
               "resolution IV; resolution V needs 16 runs");
  expect_error(with("generators = [\"D = ABC\"]", "runs = 12"), 9, "must be a power of two");
  expect_error(with("generators = [\"D = ABC\"]\nresolution = 4", "runs = 64"), 9,
               "the built-in table has no design of 4 factors in 64 runs");
  expect_error(with("generators = [\"D = ABC\"]\nresolution = 4", ""), 7,
               "needs 'resolution', 'runs' or 'generators'");
  expect_error(study_with(std::string("[[grid]]\nkey = \"policy_lr\"\nvalues = [1e-4]\n") + d), 10,
               "either [[grid]] axes or a [design], not both");
  expect_error(
      "name = \"d\"\nagents = 2\nsteps = 4096\nenvs = [\"Hopper-v2\"]\nalgos = "
      "[\"ppo\"]\nset = [\"clip_eps=0.3\"]\n" +
          d,
      0, "'clip_eps=0.3' sets design factor 'clip_eps'");
}

// The issue's example: the shipped attribution study's ten factors at resolution V in 32 runs.
TEST(StudyDesign, UnreachableResolutionNamesTheRunsNeeded) {
  std::string text = read_text(data_path("reference/studies/attribution.toml"));
  const std::string from = "resolution = 5\nruns = 128";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "resolution = 5\nruns = 32");
  const int line =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + text.find("runs = 32"), '\n'));
  expect_error(text, line - 1,
               "resolution V is out of reach in 32 runs: 10 factors in 32 runs reach at most "
               "resolution IV; resolution V needs 128 runs");
}

TEST(StudyDesign, SetOverrideOfAFactorIsAnError) {
  Study s = parse_study(study_with(kHalfFraction), "s.toml");
  StudyOverrides o;
  o.sets = {"activation=tanh"};
  EXPECT_THROW(apply_overrides(s, o), InputError);
  Study fresh = parse_study(study_with(kHalfFraction), "s.toml");
  StudyOverrides ok;
  ok.sets = {"ppo_epochs=2"};
  EXPECT_NO_THROW(apply_overrides(fresh, ok));
}

TEST(StudyDesign, ShippedAttributionStudies) {
  const Study full = load_study("attribution");
  ASSERT_TRUE(full.design);
  EXPECT_EQ(full.design->design.runs(), 128);
  EXPECT_EQ(full.design->design.resolution(), 5);
  EXPECT_EQ(full.design->factors.size(), 10u);
  EXPECT_EQ(full.steps, 999424);
  EXPECT_EQ(full.agents, 1);
  EXPECT_FALSE(full.reduced);
  EXPECT_EQ(full.envs, (std::vector<std::string>{"Hopper-v2", "Walker2d-v2"}));
  const std::vector<PlannedRun> plan = plan_study(full);
  EXPECT_EQ(plan.size(), 256u);
  EXPECT_EQ(plan[0].config.iterations, 488);
  const Study quick = load_study("attribution-quick");
  ASSERT_TRUE(quick.design);
  EXPECT_EQ(quick.design->design.runs(), 32);
  EXPECT_EQ(quick.design->design.resolution(), 4);
  EXPECT_TRUE(quick.reduced);
  EXPECT_EQ(plan_study(quick).size(), 64u);
  // Same factors and levels in both, low = off and high = on.
  for (std::size_t f = 0; f < 10; ++f) {
    EXPECT_EQ(full.design->factors[f].key, quick.design->factors[f].key);
    EXPECT_EQ(full.design->factors[f].low, quick.design->factors[f].low);
    EXPECT_EQ(full.design->factors[f].high, quick.design->factors[f].high);
  }
  EXPECT_EQ(full.design->factors[0].key, "clip_eps");
  EXPECT_EQ(full.design->factors[0].low, "1e+32");
  EXPECT_EQ(full.design->factors[0].high, "0.2");
}

}  // namespace
}  // namespace codelevel::harness
