// Sweeps in-process: two sweeps give identical stores (for any --jobs), a rerun trains nothing,
// a stopped sweep resumes to the same results, shards merge into the unsharded store, merge
// detects conflicts, and a diverged run is recorded as failed while the sweep continues.
#include <gtest/gtest.h>

#include <atomic>

#include "common/error.h"
#include "harness/sweep.h"
#include "harness_test_util.h"
#include "results/merge.h"
#include "results/store.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::digests;
using testing::read_file;
using testing::TempDir;

SweepOptions quiet(const std::string& store, int jobs) {
  SweepOptions o;
  o.store_path = store;
  o.jobs = jobs;
  o.progress = false;
  o.checkpoint_every = 1;
  return o;
}

Study tiny(int agents, bool two_envs = false) {
  return parse_study(testing::tiny_study("tiny", agents, 768, "\"ppo\", \"trpo\"", two_envs),
                     "tiny.toml");
}

TEST(Sweep, DeterministicAcrossRunsAndJobCounts) {
  TempDir dir;
  const Study study = tiny(2);
  std::atomic<bool> stop{false};
  const SweepSummary a = run_sweep(study, quiet(dir / "a.db", 1), stop);
  EXPECT_EQ(a.planned, 4);
  EXPECT_EQ(a.finished, 4);
  run_sweep(study, quiet(dir / "b.db", 2), stop);
  const auto da = digests(dir / "a.db");
  ASSERT_EQ(da.size(), 4u);
  EXPECT_EQ(da, digests(dir / "b.db"));
  for (const auto& [id, sd] : da) EXPECT_EQ(sd.first, "finished") << id;
  // Iteration, diagnostic and episode rows are all there.
  Store s = Store::open_existing(dir / "a.db", false);
  Stmt q(store_connection(s), "SELECT count(*) FROM iterations");
  q.step();
  EXPECT_EQ(q.int64(0), 4 * 3);
  Stmt d(store_connection(s), "SELECT count(*) FROM diagnostics");
  d.step();
  EXPECT_GT(d.int64(0), 0);
  Stmt c(store_connection(s), "SELECT count(*) FROM runs WHERE checkpoint IS NOT NULL");
  c.step();
  EXPECT_EQ(c.int64(0), 0);  // finished runs drop their checkpoint
  // Each run's thread CPU time is recorded, and one thread's CPU time is within its wall time.
  Stmt t(store_connection(s),
         "SELECT count(*) FROM runs WHERE cpu_seconds > 0 AND cpu_seconds <= seconds + 1e-3");
  t.step();
  EXPECT_EQ(t.int64(0), 4);
}

TEST(Sweep, RerunReusesFinishedRunsAndChangedConfigDoesNotMix) {
  TempDir dir;
  Study study = tiny(2);
  std::atomic<bool> stop{false};
  run_sweep(study, quiet(dir / "r.db", 2), stop);
  const auto before = digests(dir / "r.db");
  const SweepSummary again = run_sweep(study, quiet(dir / "r.db", 2), stop);
  EXPECT_EQ(again.finished, 0);
  EXPECT_EQ(again.already_finished, 4);
  EXPECT_EQ(digests(dir / "r.db"), before);
  // More agents: the first two replicates are reused.
  study.agents = 3;
  const SweepSummary more = run_sweep(study, quiet(dir / "r.db", 2), stop);
  EXPECT_EQ(more.already_finished, 4);
  EXPECT_EQ(more.finished, 2);
  // A changed configuration gets new runs; the old ones are kept but leave study_runs.
  study.sets.push_back("gamma=0.98");
  const SweepSummary changed = run_sweep(study, quiet(dir / "r.db", 2), stop);
  EXPECT_EQ(changed.finished, 6);
  Store s = Store::open_existing(dir / "r.db", false);
  Stmt q(store_connection(s), "SELECT count(*) FROM runs");
  q.step();
  EXPECT_EQ(q.int64(0), 12);
  Stmt p(store_connection(s), "SELECT count(*) FROM study_runs");
  p.step();
  EXPECT_EQ(p.int64(0), 6);
  Stmt d(store_connection(s), "SELECT definition FROM studies WHERE name = 'tiny'");
  ASSERT_TRUE(d.step());
  EXPECT_NE(d.text(0).find("gamma=0.98"), std::string::npos);
  EXPECT_NE(d.text(0).find("agents = 3"), std::string::npos);
}

TEST(Sweep, StopAndResumeGivesTheSameResults) {
  TempDir dir;
  const Study study = parse_study(testing::tiny_study("tiny", 2, 256 * 6), "tiny.toml");
  std::atomic<bool> no{false};
  run_sweep(study, quiet(dir / "ref.db", 1), no);
  // Stop as soon as the first run has stored a checkpoint.
  std::atomic<bool> stop{false};
  std::thread trip([&] {
    for (int i = 0; i < 2000 && !stop; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      try {
        Store s = Store::open_existing(dir / "cut.db", false);
        Stmt q(store_connection(s), "SELECT count(*) FROM runs WHERE iterations_done > 0");
        if (q.step() && q.int64(0) > 0) stop = true;
      } catch (const std::exception&) {
      }
    }
  });
  const SweepSummary cut = run_sweep(study, quiet(dir / "cut.db", 2), stop);
  trip.join();
  EXPECT_GT(cut.interrupted, 0);
  Store s = Store::open_existing(dir / "cut.db", false);
  Stmt q(store_connection(s),
         "SELECT count(*) FROM runs WHERE status = 'pending' AND iterations_done > 0 "
         "AND checkpoint IS NOT NULL");
  q.step();
  EXPECT_GT(q.int64(0), 0);
  std::atomic<bool> go{false};
  const SweepSummary rest = run_sweep(study, quiet(dir / "cut.db", 2), go);
  EXPECT_EQ(rest.finished + rest.already_finished, 4);
  EXPECT_EQ(digests(dir / "cut.db"), digests(dir / "ref.db"));
}

TEST(Sweep, ShardsMergeIntoTheUnshardedStore) {
  TempDir dir;
  const Study study = tiny(3, true);  // 12 runs
  std::atomic<bool> stop{false};
  run_sweep(study, quiet(dir / "all.db", 2), stop);
  std::vector<std::string> shards;
  int total = 0;
  for (int k = 1; k <= 4; ++k) {
    SweepOptions o = quiet(dir / ("shard-" + std::to_string(k) + ".db"), 1);
    o.shard = Shard{k, 4};
    total += run_sweep(study, o, stop).planned;
    shards.push_back(o.store_path);
  }
  EXPECT_EQ(total, 12);
  const MergeSummary m = merge_stores(shards, dir / "merged.db");
  EXPECT_EQ(m.runs_copied, 12);
  EXPECT_EQ(digests(dir / "merged.db"), digests(dir / "all.db"));
  // Merging again only finds identical duplicates.
  const MergeSummary again = merge_stores(shards, dir / "merged.db");
  EXPECT_EQ(again.runs_copied, 0);
  EXPECT_EQ(again.runs_identical, 12);
}

TEST(Merge, ConflictingDuplicatesAbortAndLeaveTargetIntact) {
  TempDir dir;
  const Study study = tiny(1);
  std::atomic<bool> stop{false};
  run_sweep(study, quiet(dir / "a.db", 1), stop);
  run_sweep(study, quiet(dir / "b.db", 1), stop);
  {  // Tamper one value of one run in b.
    Store b = Store::open_existing(dir / "b.db", true);
    store_connection(b).exec(
        "UPDATE iterations SET mean_return = mean_return + 1e-9 WHERE iteration = 1");
    store_connection(b).exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  merge_stores({dir / "a.db"}, dir / "t.db");
  {
    Store t = Store::open_existing(dir / "t.db", true);
    store_connection(t).exec("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const auto before = digests(dir / "t.db");
  const std::string bytes = read_file(dir / "t.db");
  try {
    merge_stores({dir / "b.db"}, dir / "t.db");
    FAIL() << "conflict not detected";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("conflicting"), std::string::npos) << e.what();
  }
  EXPECT_EQ(digests(dir / "t.db"), before);
  EXPECT_EQ(read_file(dir / "t.db"), bytes);
  // A new target is not left behind after a conflict.
  EXPECT_THROW(merge_stores({dir / "a.db", dir / "b.db"}, dir / "new.db"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "new.db"));
  // A study with another definition under the same name conflicts too.
  Study other = tiny(2);
  run_sweep(other, quiet(dir / "c.db", 1), stop);
  EXPECT_THROW(merge_stores({dir / "c.db"}, dir / "t.db"), InputError);
  EXPECT_EQ(digests(dir / "t.db"), before);
  // Bad sources are InputErrors before anything is written.
  testing::write_file(dir / "junk.db", "junk");
  EXPECT_THROW(merge_stores({dir / "junk.db"}, dir / "t.db"), InputError);
  EXPECT_THROW(merge_stores({dir / "missing.db"}, dir / "t.db"), InputError);
  EXPECT_THROW(merge_stores({dir / "t.db"}, dir / "t.db"), InputError);
  EXPECT_EQ(read_file(dir / "t.db"), bytes);
}

TEST(Sweep, DivergedRunIsRecordedAsFailedAndSweepContinues) {
  TempDir dir;
  Study study = parse_study(testing::tiny_study("div", 2, 768, "\"ppo\"") +
                                "[[grid]]\nkey = \"policy_lr\"\nvalues = [3e-4, 1e6]\n",
                            "div.toml");
  study.sets.push_back("value_lr=1e6");
  std::atomic<bool> stop{false};
  const SweepSummary s = run_sweep(study, quiet(dir / "d.db", 2), stop);
  EXPECT_EQ(s.planned, 4);
  EXPECT_EQ(s.failed + s.finished, 4);
  EXPECT_GE(s.failed, 2);
  ASSERT_FALSE(s.failures.empty());
  EXPECT_NE(s.failures[0].second.find("diverged"), std::string::npos) << s.failures[0].second;
  Store st = Store::open_existing(dir / "d.db", false);
  Stmt q(store_connection(st),
         "SELECT count(*) FROM runs WHERE status = 'failed' AND failure_reason LIKE "
         "'%non-finite%' AND cell LIKE '%policy_lr=1000000%'");
  q.step();
  EXPECT_EQ(q.int64(0), 2);
  // A rerun does not retry failed runs unless asked.
  const SweepSummary again = run_sweep(study, quiet(dir / "d.db", 2), stop);
  EXPECT_EQ(again.finished, 0);
  EXPECT_EQ(again.failed, s.failed);
}

}  // namespace
}  // namespace codelevel::harness
