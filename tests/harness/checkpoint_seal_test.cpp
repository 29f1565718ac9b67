// Checkpoints carry a checksum: every single-bit flip and every truncation of a sealed checkpoint
// is refused by name, and a sweep records a run whose stored checkpoint BLOB is corrupted as failed
// (never silently restarts it), after which --retry-failed trains it from scratch to the
// uninterrupted result (`train --resume` of a corrupted checkpoint.bin:
// tests/apps/checkpoint_seal_cli_test.cpp).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "common/error.h"
#include "harness/checkpoint_seal.h"
#include "harness/sweep.h"
#include "harness_test_util.h"
#include "results/store.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::digests;
using testing::TempDir;

TEST(CheckpointSeal, EveryBitFlipAndTruncationIsDetected) {
  std::string payload;
  for (int i = 0; i < 64; ++i) payload += static_cast<char>(i * 37);
  const std::string sealed = seal_checkpoint(payload);
  EXPECT_EQ(unseal_checkpoint(sealed, "c"), payload);
  for (std::size_t byte = 0; byte < sealed.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = sealed;
      bad[byte] = static_cast<char>(bad[byte] ^ (1 << bit));
      EXPECT_THROW(unseal_checkpoint(bad, "c"), InputError) << byte << ":" << bit;
    }
  }
  for (std::size_t n = 0; n < sealed.size(); ++n) {
    EXPECT_THROW(unseal_checkpoint(sealed.substr(0, n), "c"), InputError) << n;
  }
  try {
    unseal_checkpoint(sealed.substr(0, sealed.size() - 1), "checkpoint of run X");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint of run X is corrupted"), std::string::npos);
  }
}

TEST(CheckpointSeal, SweepRecordsACorruptedStoredCheckpointAsFailed) {
  TempDir dir;
  const Study study = parse_study(testing::tiny_study("cs", 1, 256 * 12, "\"ppo\""), "cs.toml");
  SweepOptions o;
  o.progress = false;
  o.checkpoint_every = 1;
  std::atomic<bool> no{false};
  o.store_path = dir / "ref.db";
  run_sweep(study, o, no);

  // Stop the sweep once its run has committed a checkpoint.
  o.store_path = dir / "cut.db";
  std::atomic<bool> stop{false};
  std::thread trip([&] {
    for (int i = 0; i < 4000 && !stop; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      try {
        Store s = Store::open_existing(o.store_path, false);
        Stmt q(store_connection(s), "SELECT count(*) FROM runs WHERE checkpoint IS NOT NULL");
        if (q.step() && q.int64(0) > 0) stop = true;
      } catch (const std::exception&) {
      }
    }
  });
  const SweepSummary cut = run_sweep(study, o, stop);
  trip.join();
  ASSERT_EQ(cut.interrupted, 1) << "the run finished before it could be stopped";
  {  // Flip one bit in the middle of the stored checkpoint.
    Store s = Store::open_existing(o.store_path, true);
    Stmt q(store_connection(s), "SELECT run_id, checkpoint FROM runs WHERE checkpoint IS NOT NULL");
    ASSERT_TRUE(q.step());
    const std::string id = q.text(0);
    std::string blob = q.text(1);
    blob[blob.size() / 2] = static_cast<char>(blob[blob.size() / 2] ^ 0x01);
    Stmt u(store_connection(s), "UPDATE runs SET checkpoint = ? WHERE run_id = ?");
    u.bind_blob(1, blob).bind(2, id).run();
  }
  const SweepSummary again = run_sweep(study, o, no);
  EXPECT_EQ(again.finished, 0);
  EXPECT_EQ(again.failed, 1);
  ASSERT_EQ(again.failures.size(), 1u);
  EXPECT_NE(again.failures[0].second.find("corrupted (checksum mismatch)"), std::string::npos)
      << again.failures[0].second;
  EXPECT_NE(again.failures[0].second.find("--retry-failed"), std::string::npos);
  o.retry_failed = true;
  const SweepSummary retried = run_sweep(study, o, no);
  EXPECT_EQ(retried.finished, 1);
  EXPECT_EQ(digests(dir / "cut.db"), digests(dir / "ref.db"));
}

}  // namespace
}  // namespace codelevel::harness
