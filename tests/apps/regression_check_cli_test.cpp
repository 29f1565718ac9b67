// `codelevel report --check` as a powered regression check, run as a subprocess: exit 0 for a
// consistent, well-powered store, 1 for a regression, 4 for an underpowered (inconclusive) one,
// against the paper and against a reference store; protocol differences are named; --help
// documents the exit codes and shows --confidence as 0.95.
#include <gtest/gtest.h>

#include "../report/fixtures.h"
#include "cli_run.h"

namespace codelevel::report {
namespace {

using ::codelevel::testing::run_split;
using testing::SyntheticStore;

std::string paper_budget_toml() { return testing::synth_paper_budget_toml(); }

// The synthetic study without a paper table (compared with a reference store only).
std::string no_paper_toml() {
  std::string t = testing::synth_study_toml();
  t.erase(t.find("paper_table = \"table2\"\n"), 23);
  return t;
}

// A store of study `toml` ("synth") where cell (algo, env) has agents with final5 scores
// center(algo, env) + spread * z_r, z_r evenly spaced in [-1, 1] for r < agents; agent r has seed
// seed_base + r (another seed_base: other runs, as another build trains them).
std::string make_store(const std::string& path, const std::string& toml, int agents, double spread,
                       const std::function<double(const std::string&, const std::string&)>& center =
                           testing::paper_mean,
                       long long seed_base = 1000) {
  SyntheticStore st(path);
  st.add_study("synth", toml);
  for (const char* algo : {"ppo", "ppo-m", "trpo", "trpo-plus"}) {
    for (const char* env : {"Walker2d-v2", "Hopper-v2"}) {
      for (int r = 0; r < agents; ++r) {
        const double z = agents > 1 ? -1.0 + 2.0 * r / (agents - 1) : 0.0;
        testing::SyntheticRun run;
        run.study = "synth";
        run.cell = std::string(algo) + "/" + env;
        run.algo = algo;
        run.env = env;
        run.replicate = r;
        run.seed = seed_base + r;
        run.run_id =
            testing::synthetic_run_id("synth", run.cell, r) + "-" + std::to_string(seed_base);
        run.mean_returns = std::vector<double>(10, center(algo, env) + spread * z);
        for (int e = 0; e < 20; ++e) run.episodes.push_back(1000.0 + e);
        st.add_run(run);
      }
    }
  }
  return path;
}

// The reference store of the reference-store tests: seeds from 5000, none of ours.
std::string make_reference(const std::string& path, const std::string& toml, int agents,
                           double spread) {
  return make_store(path, toml, agents, spread, testing::paper_mean, 5000);
}

struct Paths {
  std::string dir, study;
};

Paths setup(const std::string& tag, const std::string& toml) {
  Paths p{testing::temp_dir(tag), ""};
  p.study = p.dir + "/synth.toml";
  testing::write_text(p.study, toml);
  return p;
}

std::string check_args(const Paths& p, const std::string& store, const std::string& extra = "") {
  return "report --store '" + store + "' --study '" + p.study + "' --check " + extra;
}

TEST(RegressionCheckCli, ConsistentWellPoweredStoreAgainstThePaperExitsZero) {
  const Paths p = setup("paper-ok", paper_budget_toml());
  const std::string store = make_store(p.dir + "/r.db", paper_budget_toml(), 4, 60);
  const auto r = run_split(check_args(p, store));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("check: OK, 8 cells consistent and adequately powered"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("smallest detectable difference"), std::string::npos) << r.out;
}

TEST(RegressionCheckCli, RegressionAgainstThePaperExitsOne) {
  const Paths p = setup("paper-reg", paper_budget_toml());
  const std::string store = make_store(p.dir + "/r.db", paper_budget_toml(), 4, 60,
                                       [](const std::string& a, const std::string& e) {
                                         const double m = testing::paper_mean(a, e);
                                         return a == "ppo" && e == "Hopper-v2" ? 0.5 * m : m;
                                       });
  const auto r = run_split(check_args(p, store));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("ppo/Hopper-v2: REGRESSION"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("check: REGRESSION, 1 of 8 cells"), std::string::npos) << r.err;
}

TEST(RegressionCheckCli, ReducedBudgetIsAProtocolDifferenceNotAPass) {
  const Paths p = setup("paper-budget", testing::synth_study_toml());
  const std::string store = make_store(p.dir + "/r.db", testing::synth_study_toml(), 4, 60);
  const auto r = run_split(check_args(p, store));
  EXPECT_EQ(r.status, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("protocol difference: budget 20480 env steps per agent, the paper's 999424"),
            std::string::npos)
      << r.err;
}

TEST(RegressionCheckCli, AgainstAReferenceStoreExitCodesAreZeroOneAndFour) {
  const Paths p = setup("ref", no_paper_toml());
  const std::string ref = make_reference(p.dir + "/ref.db", no_paper_toml(), 12, 100);
  // Consistent and powered: the same distribution, 12 agents on each side.
  const std::string same = make_store(p.dir + "/same.db", no_paper_toml(), 12, 100);
  auto r = run_split(check_args(p, same, "--reference-store '" + ref + "'"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("check: OK, 8 cells consistent and adequately powered"), std::string::npos)
      << r.out;
  // A 30% drop in one cell is a regression.
  const std::string worse = make_store(p.dir + "/worse.db", no_paper_toml(), 12, 100,
                                       [](const std::string& a, const std::string& e) {
                                         const double m = testing::paper_mean(a, e);
                                         return a == "trpo" && e == "Walker2d-v2" ? 0.7 * m : m;
                                       });
  r = run_split(check_args(p, worse, "--reference-store '" + ref + "'"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("trpo/Walker2d-v2: REGRESSION"), std::string::npos) << r.err;
  // Against a reference as widely spread, two agents cannot detect every cell shifted by 15%:
  // inconclusive, not a pass.
  const std::string wide = make_reference(p.dir + "/wide.db", no_paper_toml(), 12, 2000);
  const std::string few = make_store(p.dir + "/few.db", no_paper_toml(), 2, 2000);
  r = run_split(check_args(p, few, "--reference-store '" + wide + "'"));
  EXPECT_EQ(r.status, 4) << r.out << r.err;
  EXPECT_NE(r.err.find("INCONCLUSIVE"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("all cells together underpowered"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("smallest detectable difference"), std::string::npos) << r.err;
}

TEST(RegressionCheckCli, ReferenceStoreWithAnotherBudgetIsNamedNotCompared) {
  const Paths p = setup("ref-budget", no_paper_toml());
  std::string other = no_paper_toml();
  other.replace(other.find("steps = 20480"), 13, "steps = 40960");
  const std::string ref = make_store(p.dir + "/ref.db", other, 12, 100, testing::paper_mean, 5000);
  const std::string ours = make_store(p.dir + "/ours.db", no_paper_toml(), 12, 100);
  const auto r = run_split(check_args(p, ours, "--reference-store '" + ref + "'"));
  EXPECT_EQ(r.status, 4) << r.out << r.err;
  EXPECT_NE(
      r.err.find("protocol difference: budget 20480 env steps per agent, the reference's 40960"),
      std::string::npos)
      << r.err;
}

TEST(RegressionCheckCli, ToleranceOptionStandsInForAStudyWithoutOne) {
  std::string toml = no_paper_toml();
  toml.erase(toml.find("[tolerance]"));
  const Paths p = setup("tol", toml);
  const std::string ref = make_store(p.dir + "/ref.db", toml, 12, 100, testing::paper_mean, 5000);
  const std::string ours = make_store(p.dir + "/ours.db", toml, 12, 100);
  const std::string refs = "--reference-store '" + ref + "'";
  auto r = run_split(check_args(p, ours, refs));
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("sets no [tolerance] relative and no --tolerance is given"),
            std::string::npos)
      << r.err;
  r = run_split(check_args(p, ours, refs + " --tolerance 0.15"));
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("tolerance 15% of the reference mean"), std::string::npos) << r.out;
  r = run_split(check_args(p, ours, refs + " --tolerance -1"));
  EXPECT_EQ(r.status, 2) << r.err;
}

TEST(RegressionCheckCli, FamilyWiseModeIsNamedInTheCheckAndAnUnknownOneIsRejected) {
  const Paths p = setup("family", paper_budget_toml());
  const std::string store = make_store(p.dir + "/ours.db", paper_budget_toml(), 40, 40);
  auto r = run_split(check_args(p, store));
  EXPECT_NE(r.out.find("family-wise: the 8 cells compared are one family (Holm's step-down)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("Holm-adjusted p = "), std::string::npos) << r.out;
  r = run_split(check_args(p, store, "--family-wise none"));
  EXPECT_NE(r.out.find("family-wise: none"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("Holm-adjusted"), std::string::npos) << r.out;
  r = run_split(check_args(p, store, "--family-wise bonferroni"));
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("unknown family-wise correction 'bonferroni'"), std::string::npos) << r.err;
}

TEST(RegressionCheckCli, HelpDocumentsExitCodesAndShowsConfidenceAsTyped) {
  const auto r = run_split("report --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--confidence arg (=0.95)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("0.9499999"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--reference-store"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exit status 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" 4 "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace codelevel::report
