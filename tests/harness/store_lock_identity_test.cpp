// The store lock by the file's identity (results/store_lock.h): a second name of the same store
// file (a hard link) takes the same lock, so two sweeps through two names cannot both write it
// (they did, and lost finished runs), while readers are not affected.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "harness/sweep.h"
#include "harness_test_util.h"
#include "results/store_lock.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::TempDir;

TEST(StoreLockIdentity, AHardLinkTakesTheSameLock) {
  TempDir dir;
  Store::open_or_create(dir / "x.db");
  std::filesystem::create_hard_link(dir / "x.db", dir / "hard.db");
  {
    StoreLock held(dir / "x.db");
    const std::string error = testing::input_error_of([&] { StoreLock second(dir / "hard.db"); });
    EXPECT_NE(error.find("'" + dir / "hard.db" + "' is in use by another codelevel process"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("hard link"), std::string::npos) << error;
    // Reading is not locked.
    EXPECT_NO_THROW(Store::open_existing(dir / "hard.db", false));
  }
  EXPECT_NO_THROW(StoreLock again(dir / "hard.db"));
}

TEST(StoreLockIdentity, AStoreCreatedUnderTheLockIsLockedByItsIdentity) {
  TempDir dir;
  StoreLock held(dir / "x.db");
  Store::open_or_create(dir / "x.db");
  held.lock_store_file();
  std::filesystem::create_hard_link(dir / "x.db", dir / "hard.db");
  EXPECT_THROW(StoreLock second(dir / "hard.db"), InputError);
}

TEST(StoreLockIdentity, ASweepThroughAHardLinkIsRefused) {
  TempDir dir;
  const Study study = parse_study(testing::tiny_study("h", 1, 256, "\"ppo\""), "h.toml");
  SweepOptions o;
  o.store_path = dir / "x.db";
  o.progress = false;
  std::atomic<bool> stop{false};
  run_sweep(study, o, stop);
  std::filesystem::create_hard_link(dir / "x.db", dir / "hard.db");
  StoreLock held(dir / "x.db");
  o.store_path = dir / "hard.db";
  const std::string error = testing::input_error_of([&] { run_sweep(study, o, stop); });
  EXPECT_NE(error.find("in use"), std::string::npos) << error;
}

}  // namespace
}  // namespace codelevel::harness
