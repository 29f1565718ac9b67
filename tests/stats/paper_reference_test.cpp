#include "stats/paper_reference.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "common/data_path.h"
#include "common/error.h"

namespace codelevel::stats {
namespace {

const std::vector<std::string> kEnvs = {"Walker2d-v2", "Hopper-v2", "Humanoid-v2"};

// Writes `text` to a fresh file in the temp directory and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "codelevel_stats_tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// Runs `f`, expecting an InputError whose message contains every one of `parts`.
template <typename F>
void expect_input_error(F f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    for (const auto& p : parts) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "'" << p << "' not in: " << e.what();
    }
  }
}

TEST(PaperReference, Table2AsPrinted) {
  const PaperTable t = load_paper_table2();
  EXPECT_NE(t.source.find("tab:trpoplus"), std::string::npos);
  EXPECT_EQ(t.agents, ">= 80");
  EXPECT_EQ(t.bootstrap_resamples, 1000);
  EXPECT_DOUBLE_EQ(t.confidence, 0.95);
  EXPECT_EQ(t.envs, kEnvs);
  EXPECT_EQ(t.results.size(), 4u);
  const PaperCell& c = t.cell("trpo-plus", "Humanoid-v2");
  EXPECT_DOUBLE_EQ(c.mean, 1030);
  EXPECT_DOUBLE_EQ(*c.ci_lo, 979);
  EXPECT_DOUBLE_EQ(*c.ci_hi, 1083);
  EXPECT_DOUBLE_EQ(t.cell("ppo-m", "Hopper-v2").mean, 2142);
  EXPECT_DOUBLE_EQ(*t.cell("trpo", "Walker2d-v2").ci_lo, 2709);
  EXPECT_DOUBLE_EQ(*t.cell("ppo", "Walker2d-v2").ci_hi, 3426);
  EXPECT_THROW(t.cell("ppo-noclip", "Hopper-v2"), InputError);  // Table 3 only
  EXPECT_TRUE(t.baselines_ppo.empty());
}

TEST(PaperReference, Table3AsPrintedAndConsistentWithTable2) {
  const PaperTable t3 = load_paper_table3();
  const PaperTable t2 = load_paper_table2();
  EXPECT_NE(t3.source.find("tab:mundane_step"), std::string::npos);
  const PaperCell& n = t3.cell("ppo-noclip", "Hopper-v2");
  EXPECT_DOUBLE_EQ(n.mean, 2371);
  EXPECT_DOUBLE_EQ(*n.ci_lo, 2316);
  EXPECT_DOUBLE_EQ(*n.ci_hi, 2424);
  EXPECT_DOUBLE_EQ(t3.cell("ppo-noclip", "Walker2d-v2").mean, 2867);
  EXPECT_DOUBLE_EQ(*t3.cell("ppo-noclip", "Humanoid-v2").ci_hi, 869);
  for (const std::string alg : {"ppo", "ppo-m"}) {
    for (const auto& env : kEnvs) {
      EXPECT_EQ(t3.cell(alg, env).mean, t2.cell(alg, env).mean) << alg << env;
      EXPECT_EQ(*t3.cell(alg, env).ci_lo, *t2.cell(alg, env).ci_lo) << alg << env;
      EXPECT_EQ(*t3.cell(alg, env).ci_hi, *t2.cell(alg, env).ci_hi) << alg << env;
    }
  }
  ASSERT_EQ(t3.baselines_ppo.size(), 2u);  // Humanoid-v2 printed as "---"
  EXPECT_DOUBLE_EQ(t3.baselines_ppo.at("Walker2d-v2"), 3424);
  EXPECT_DOUBLE_EQ(t3.baselines_ppo.at("Hopper-v2"), 2316);
  EXPECT_TRUE(t3.printed.empty());
}

TEST(PaperReference, HyperparametersAsPrinted) {
  const PaperHyperparameters h = load_paper_hyperparameters();
  EXPECT_NE(h.source.find("app-tab:hyperparameters_walker"), std::string::npos);
  EXPECT_EQ(h.rows.size(), 20u);
  EXPECT_EQ(h.algorithms.size(), 5u);
  for (const auto& env : kEnvs) {
    for (const auto& alg : h.algorithms) EXPECT_EQ(h.values.at(env).at(alg).size(), 20u);
  }
  EXPECT_NE(h.env_source.at("Humanoid-v2").find("Table 5"), std::string::npos);
  EXPECT_DOUBLE_EQ(*h.number("Walker2d-v2", "ppo-noclip", "policy_lr"), 7.25e-05);
  EXPECT_DOUBLE_EQ(*h.number("Walker2d-v2", "ppo-noclip", "clip_eps"), 1e32);
  EXPECT_DOUBLE_EQ(*h.number("Walker2d-v2", "ppo-noclip", "entropy_coeff"), -0.01);
  EXPECT_DOUBLE_EQ(*h.number("Walker2d-v2", "trpo-plus", "kl_constraint"), 0.07);
  EXPECT_DOUBLE_EQ(*h.number("Hopper-v2", "trpo", "kl_constraint"), 0.13);
  EXPECT_DOUBLE_EQ(*h.number("Hopper-v2", "ppo-m", "policy_lr"), 0.00017);
  EXPECT_DOUBLE_EQ(*h.number("Hopper-v2", "ppo-noclip", "grad_clip_norm"), 4);
  EXPECT_DOUBLE_EQ(*h.number("Humanoid-v2", "trpo-plus", "gae_lambda"), 0.85);
  EXPECT_DOUBLE_EQ(*h.number("Humanoid-v2", "ppo", "policy_lr"), 0.00015);
  EXPECT_DOUBLE_EQ(*h.number("Humanoid-v2", "trpo", "value_lr"), 0.0003);
  EXPECT_FALSE(h.number("Walker2d-v2", "ppo", "kl_constraint").has_value());
  EXPECT_EQ(std::get<std::string>(h.at("Walker2d-v2", "ppo", "kl_constraint")), "N/A");
  EXPECT_EQ(std::get<std::string>(h.at("Hopper-v2", "trpo", "reward_clipping")), "--");
  EXPECT_EQ(std::get<std::string>(h.at("Walker2d-v2", "ppo-noclip", "reward_normalization")),
            "rewards");
  EXPECT_EQ(std::get<std::vector<double>>(h.at("Hopper-v2", "ppo-noclip", "state_clipping")),
            (std::vector<double>{-2.5, 2.5}));
  EXPECT_EQ(std::get<std::vector<double>>(h.at("Humanoid-v2", "ppo", "policy_hidden_layers")),
            (std::vector<double>{64, 64}));
  EXPECT_THROW(h.at("Hopper-v2", "ppo", "batch_size"), InputError);
}

TEST(PaperReference, MissingFileNamesIt) {
  const std::string path = "/nonexistent/dir/table9.toml";
  expect_input_error([&] { load_paper_table(path); }, {path, "not found"});
  expect_input_error([&] { load_paper_hyperparameters(path); }, {path});
}

TEST(PaperReference, MalformedTomlNamesFileAndLine) {
  const std::string path =
      write_temp("malformed.toml", "source = \"x\"\nagents = \">= 80\"\nbootstrap = = 3\n");
  expect_input_error([&] { load_paper_table(path); }, {path, "line 3"});
}

TEST(PaperReference, MissingOrWrongFieldNamesIt) {
  const std::string head =
      "source = \"s\"\nagents = \">= 80\"\nbootstrap_resamples = 1000\nconfidence = 0.95\n"
      "envs = [\"Hopper-v2\"]\nalgorithms = [\"ppo\"]\n";
  const std::string missing =
      write_temp("missing.toml", head + "[results.ppo]\nHopper-v2 = { mean = 1, ci_lo = 0 }\n");
  expect_input_error([&] { load_paper_table(missing); }, {missing, "results.ppo.Hopper-v2.ci_hi"});
  const std::string wrong = write_temp(
      "wrong.toml", head + "[results.ppo]\nHopper-v2 = { mean = \"big\", ci_lo = 0, ci_hi = 2 }\n");
  expect_input_error([&] { load_paper_table(wrong); },
                     {wrong, "results.ppo.Hopper-v2.mean", "not a number", "line 8"});
  const std::string no_env = write_temp("no_env.toml", head + "[results.ppo]\n");
  expect_input_error([&] { load_paper_table(no_env); }, {no_env, "results.ppo.Hopper-v2"});
  const std::string outside = write_temp(
      "outside.toml", head + "[results.ppo]\nHopper-v2 = { mean = 5, ci_lo = 0, ci_hi = 2 }\n");
  expect_input_error([&] { load_paper_table(outside); }, {outside, "outside"});
  const std::string no_source = write_temp("no_source.toml", "agents = \"x\"\n");
  expect_input_error([&] { load_paper_table(no_source); }, {no_source, "'source'"});
}

// A printed cell 100 [90, 110] at 95% from ">= 80" agents: se = 20 / (2 * 1.959964) = 5.102135,
// df 79; a cell without a CI has no standard error.
TEST(PaperReference, ACellsArmComesFromItsCiAndTheStatedAgents) {
  PaperTable t;
  t.confidence = 0.95;
  t.agents = ">= 80";
  const ArmSummary a = paper_cell_arm(t, PaperCell{100.0, 90.0, 110.0});
  EXPECT_DOUBLE_EQ(a.mean, 100.0);
  EXPECT_NEAR(std::sqrt(a.se2), 5.102135, 1e-6);
  EXPECT_DOUBLE_EQ(a.df, 79.0);
  EXPECT_EQ(a.n, 80);
  const ArmSummary b = paper_cell_arm(t, PaperCell{100.0, std::nullopt, std::nullopt});
  EXPECT_DOUBLE_EQ(b.se2, 0.0);
  EXPECT_TRUE(std::isinf(b.df));
}

}  // namespace
}  // namespace codelevel::stats
