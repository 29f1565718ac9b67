// `numerics verify` compares every stored table of a run: a change to any compared value of the
// iterations, diagnostics or episodes rows is reported by field and iteration, wall times are not
// compared (the command: tests/apps/numerics_verify_cli_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "common/numerics_version.h"
#include "harness/numerics_verify.h"
#include "numerics_verify_fixture.h"

namespace codelevel::harness {
namespace {

using testing::NumericsVerify;

TEST_F(NumericsVerify, EveryStoredTableIsCompared) {
  const std::string probe = copy("probe.db");
  const std::string id = run_of(probe, "ppo/Walker2d-v2", 0);
  // The result for run `id` after `sql` is applied to a copy of the store.
  auto verified_after = [&](const std::string& name, const std::string& sql) {
    const std::string store = copy(name, sql);
    VerifyOptions o = options(store, numerics_version());
    o.runs_per_pair = 1;
    for (const auto& r : verify_numerics(plan_numerics_verify(o), 3, 2, nullptr)) {
      if (r.target.run_id == id) return r;
      EXPECT_TRUE(r.identical) << r.difference;
    }
    ADD_FAILURE() << "run " << id << " not verified";
    return VerifyResult{};
  };
  auto starts = [](const std::string& s, const std::string& prefix) {
    EXPECT_EQ(s.rfind(prefix, 0), 0u) << "'" << s << "' does not start with '" << prefix << "'";
  };
  const std::string run = "run_id = '" + id + "'";
  const VerifyResult clean = verified_after("clean.db", "");
  EXPECT_TRUE(clean.identical) << clean.difference;
  EXPECT_EQ(clean.not_stored, 0);
  // 3 iterations rows of 11 values (+ the iteration), diagnostics and episodes.
  EXPECT_GT(clean.compared, 3 * 12);
  EXPECT_EQ(verified_after("steps.db",
                           "UPDATE iterations SET env_steps = 1 WHERE iteration = 0 AND " + run)
                .difference,
            "iteration 0: iterations.env_steps stored 1, recomputed 256");
  starts(
      verified_after("step.db",
                     "UPDATE iterations SET trpo_accepted_step = 0 WHERE iteration = 2 AND " + run)
          .difference,
      "iteration 2: iterations.trpo_accepted_step stored 0, recomputed -1");
  starts(verified_after(
             "kl.db", "UPDATE diagnostics SET max_kl = -max_kl WHERE batch = 'heldout' AND " + run)
             .difference,
         "iteration 0: diagnostics[batch='heldout'].max_kl stored -0x");
  starts(verified_after("ep.db", "UPDATE episodes SET return = return + 1 WHERE idx = 1 AND " + run)
             .difference,
         "iteration 0: episodes[idx=1].return stored ");
  const std::string extra =
      verified_after("extra.db",
                     "INSERT INTO episodes SELECT run_id, 999, 2, 5, 1.0, 0 FROM runs WHERE " + run)
          .difference;
  starts(extra, "iteration 2: ");
  EXPECT_NE(extra.find(" recomputed (first unmatched: episodes[idx=999])"), std::string::npos)
      << extra;
  // Wall times are not compared.
  const VerifyResult timed =
      verified_after("time.db", "UPDATE iterations SET seconds_rollout = 99 WHERE " + run);
  EXPECT_TRUE(timed.identical) << timed.difference;
  EXPECT_EQ(timed.compared, clean.compared);
}

}  // namespace
}  // namespace codelevel::harness
