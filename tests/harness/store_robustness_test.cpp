// One writer lock per store file whatever path names it: symlinks to the file or to a directory
// above it and ".." reach the same lock (the store under hostile conditions as the command meets
// them: tests/apps/store_robustness_cli_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "common/error.h"
#include "harness_test_util.h"
#include "results/store.h"
#include "results/store_lock.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::TempDir;

TEST(StoreRobustness, LockCoversEveryPathToTheStore) {
  TempDir dir;
  std::filesystem::create_directories(dir / "sub");
  Store::open_or_create(dir / "real.db");
  std::filesystem::create_symlink(dir / "real.db", dir / "link.db");
  std::filesystem::create_directory_symlink(dir.path(), dir / "sub/up");
  StoreLock held(dir / "real.db");
  for (const std::string& other :
       {dir / "link.db", dir / "sub/../real.db", dir / "sub/up/real.db", dir / "sub/up/link.db"}) {
    try {
      StoreLock second(other);
      ADD_FAILURE() << other << " took a second lock on the same store";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("in use"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace codelevel::harness
