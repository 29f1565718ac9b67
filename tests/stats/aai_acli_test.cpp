#include "stats/aai_acli.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/data_path.h"
#include "common/error.h"
#include "common/rng.h"
#include "stats/paper_reference.h"

namespace codelevel::stats {
namespace {

std::vector<double> normal_sample(std::size_t n, std::uint64_t seed, double mu, double sigma) {
  Rng rng(seed);
  std::vector<double> v(n);
  for (double& x : v) x = mu + sigma * rng.normal();
  return v;
}

TEST(AaiAcli, Definitions) {
  // AAI = max{|10 - 4|, |7 - 1|} = 6 (tie of both terms); ACLI = max{|10 - 7|, |4 - 1|} = 3.
  EXPECT_DOUBLE_EQ(aai({10, 7, 1, 4}), 6.0);
  EXPECT_DOUBLE_EQ(acli({10, 7, 1, 4}), 3.0);
  // Absolute values: PPO below TRPO+ counts the same.
  EXPECT_DOUBLE_EQ(aai({1, 5, 5, 9}), 8.0);
  EXPECT_DOUBLE_EQ(acli({1, 5, 5, 9}), 4.0);
}

// Paper Table 2 means (loaded from reference/paper/table2.toml):
//   Walker2d-v2 AAI = max{|3292-3050|, |2735-2791|} = max{242, 56} = 242,
//               ACLI = max{|3292-2735|, |3050-2791|} = max{557, 259} = 557;
//   Hopper-v2   AAI = max{|2513-2466|, |2142-2043|} = max{47, 99} = 99,
//               ACLI = max{|2513-2142|, |2466-2043|} = max{371, 423} = 423 (printed: 421);
//   Humanoid-v2 AAI = max{|806-1030|, |674-586|} = max{224, 88} = 224,
//               ACLI = max{|806-674|, |1030-586|} = max{132, 444} = 444.
TEST(AaiAcli, PaperTable2MeansReproducePrintedRows) {
  const PaperTable t = load_paper_table(data_path("reference/paper/table2.toml"));
  const std::vector<std::string> envs = {"Walker2d-v2", "Hopper-v2", "Humanoid-v2"};
  const std::vector<double> want_aai = {242, 99, 224};
  const std::vector<double> want_acli = {557, 423, 444};
  for (std::size_t i = 0; i < envs.size(); ++i) {
    const CellMeans m = paper_cell_means(t, envs[i]);
    EXPECT_DOUBLE_EQ(aai(m), want_aai[i]) << envs[i];
    EXPECT_DOUBLE_EQ(acli(m), want_acli[i]) << envs[i];
    EXPECT_DOUBLE_EQ(t.printed_value("aai", envs[i]), want_aai[i]) << envs[i];
  }
  // The printed ACLI row agrees except Hopper-v2, printed 421 vs 423 from the printed means.
  EXPECT_DOUBLE_EQ(t.printed_value("acli", "Walker2d-v2"), 557);
  EXPECT_DOUBLE_EQ(t.printed_value("acli", "Humanoid-v2"), 444);
  EXPECT_DOUBLE_EQ(t.printed_value("acli", "Hopper-v2"), 421);
  // Rounding to integers moves a difference of two means by less than 1, so 421 is not
  // explained by rounding: |423 - 421| = 2 > 1.
  EXPECT_GT(std::abs(acli(paper_cell_means(t, "Hopper-v2")) - 421.0), 1.0);
}

TEST(AaiAcli, CiOfConstantCellsCollapses) {
  const std::vector<double> a(20, 10.0), b(30, 7.0), c(25, 1.0), d(40, 4.0);
  for (CiMethod m : {CiMethod::percentile, CiMethod::bca}) {
    const AaiAcliCi ci = aai_acli_ci({a, b, c, d}, {300, 0.95, 5, m});
    EXPECT_EQ(ci.aai.value, 6.0);
    EXPECT_EQ(ci.aai.lo, 6.0);
    EXPECT_EQ(ci.aai.hi, 6.0);
    EXPECT_EQ(ci.acli.lo, 3.0);
    EXPECT_EQ(ci.acli.hi, 3.0);
  }
}

TEST(AaiAcli, CiIsDeterministicAndBracketsPoint) {
  // Synthetic Hopper-like cells (means and spreads in the paper's range, 80 agents each).
  const auto ppo = normal_sample(80, 1, 2513, 550);
  const auto ppo_m = normal_sample(80, 2, 2142, 600);
  const auto trpo = normal_sample(80, 3, 2043, 430);
  const auto trpo_plus = normal_sample(80, 4, 2466, 380);
  const CellSamples cells{ppo, ppo_m, trpo, trpo_plus};
  const AaiAcliCi x = aai_acli_ci(cells, {1000, 0.95, 123});
  const AaiAcliCi y = aai_acli_ci(cells, {1000, 0.95, 123});
  const AaiAcliCi z = aai_acli_ci(cells, {1000, 0.95, 124});
  EXPECT_EQ(x.acli.lo, y.acli.lo);
  EXPECT_EQ(x.aai.hi, y.aai.hi);
  EXPECT_NE(x.acli.lo, z.acli.lo);
  EXPECT_DOUBLE_EQ(x.aai.value, aai(cell_means(cells)));
  EXPECT_DOUBLE_EQ(x.acli.value, acli(cell_means(cells)));
  for (const StatCi& s : {x.aai, x.acli}) {
    EXPECT_LT(s.lo, s.value);
    EXPECT_GT(s.hi, s.value);
    EXPECT_EQ(s.resamples, 1000);
    EXPECT_EQ(s.seed, 123u);
  }
  const AaiAcliCi bca = aai_acli_ci(cells, {1000, 0.95, 123, CiMethod::bca});
  EXPECT_EQ(bca.aai.method, CiMethod::bca);
  EXPECT_LT(bca.acli.lo, bca.acli.hi);
}

TEST(AaiAcli, EmptyOrNanCellThrowsNamingIt) {
  const std::vector<double> a = {1, 2}, empty;
  try {
    aai_acli_ci({a, a, a, empty});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trpo-plus"), std::string::npos) << e.what();
  }
  const std::vector<double> bad = {1, std::nan("")};
  EXPECT_THROW(aai_acli_ci({a, bad, a, a}), InputError);
}

}  // namespace
}  // namespace codelevel::stats
