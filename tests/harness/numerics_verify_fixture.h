// The fixture of the `numerics verify` tests: one tiny store swept once per test suite (ppo, trpo x
// Hopper-v2, Walker2d-v2, 2 agents), copied and edited by each test.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

#include "harness/numerics_verify.h"
#include "harness/sweep.h"
#include "harness_test_util.h"
#include "results/sqlite.h"
#include "results/store.h"
#include "results/study.h"

namespace codelevel::harness::testing {

// One tiny store swept once for the whole suite: ppo, trpo x Hopper-v2, Walker2d-v2, 2 agents.
class NumericsVerify : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    SweepOptions o;
    o.store_path = *dir_ / "swept.db";
    o.jobs = 2;
    o.progress = false;
    std::atomic<bool> stop{false};
    const results::Study study =
        results::parse_study(tiny_study("tiny", 2, 768, "\"ppo\", \"trpo\"", true), "tiny.toml");
    const SweepSummary s = run_sweep(study, o, stop);
    ASSERT_EQ(s.finished, 8);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  // A copy of the swept store at `name` in this test's directory, with `sql` applied.
  std::string copy(const std::string& name, const std::string& sql = "") const {
    const std::string path = tmp_ / name;
    std::filesystem::copy_file(*dir_ / "swept.db", path);
    if (!sql.empty()) {
      results::Db db(path, SQLITE_OPEN_READWRITE);
      db.exec(sql);
    }
    return path;
  }

  // The run id of replicate `replicate` of `cell`.
  static std::string run_of(const std::string& store, const std::string& cell, int replicate) {
    results::Store s = results::Store::open_existing(store, false);
    results::Stmt q(store_connection(s),
                    "SELECT run_id FROM runs WHERE cell = ? AND replicate = ?");
    q.bind(1, cell).bind(2, replicate);
    EXPECT_TRUE(q.step());
    return q.text(0);
  }

  // Options verifying `store` (runs of `version`) with two jobs.
  static VerifyOptions options(const std::string& store, std::optional<std::string> version) {
    VerifyOptions o;
    o.store_path = store;
    o.version = std::move(version);
    o.jobs = 2;
    return o;
  }

  inline static TempDir* dir_ = nullptr;
  TempDir tmp_;
};

}  // namespace codelevel::harness::testing
