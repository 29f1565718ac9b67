// `codelevel train --resume` refuses a corrupted checkpoint.bin (one flipped bit) with a one-line
// error and exit 2 (the seal itself: tests/harness/checkpoint_seal_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "../harness/harness_test_util.h"

namespace codelevel::harness {
namespace {

using testing::read_file;
using testing::TempDir;
using testing::write_file;

TEST(CheckpointSeal, TrainResumeRefusesACorruptedCheckpoint) {
  TempDir dir;
  const std::string train =
      "train --algo ppo --env Hopper-v2 --seed 3 --steps 1024 --set steps_per_iteration=256 "
      "--set num_minibatches=4 --set ppo_epochs=1 --set value_epochs=1 -q --checkpoint-every 2 "
      "--out " +
      dir / "run";
  ASSERT_EQ(testing::codelevel(train).status, 0);
  const std::string path = dir / "run/checkpoint.bin";
  const std::string good = read_file(path);
  ASSERT_GT(good.size(), 1000u);
  std::string bad = good;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x10);  // one bit
  write_file(path, bad);
  const auto r = testing::codelevel(train + " --resume");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("checkpoint.bin' is corrupted (checksum mismatch)"), std::string::npos)
      << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

}  // namespace
}  // namespace codelevel::harness
