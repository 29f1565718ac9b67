// The store: embedded schema equals results/schema.sql, WAL mode, validation of foreign files
// (left byte-for-byte intact; a named pipe refused, not read), and safe concurrent writes from
// several threads.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <functional>
#include <optional>
#include <thread>

#include "../harness/harness_test_util.h"
#include "common/data_path.h"
#include "common/error.h"
#include "common/numerics_version.h"
#include "harness/run_plan.h"
#include "results/results_export.h"
#include "results/results_import.h"
#include "results/run_records.h"
#include "results/run_update.h"
#include "results/store.h"
#include "results/store_lock.h"
#include "results/store_schema.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::read_file;
using testing::TempDir;
using testing::write_file;

TEST(Store, EmbeddedSchemaMatchesSchemaSql) {
  EXPECT_EQ(std::string(store_schema_sql()), read_file(data_path("results/schema.sql")));
}

TEST(Store, CreatesWalStoreWithFormat) {
  TempDir dir;
  {
    Store s = Store::open_or_create(dir / "r.db");
    Stmt q(store_connection(s), "PRAGMA journal_mode");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.text(0), "wal");
  }
  Store::validate_file(dir / "r.db");
  Store ro = Store::open_existing(dir / "r.db", false);
  Stmt q(store_connection(ro), "SELECT value FROM meta WHERE key = 'format'");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), kStoreFormat);
}

TEST(Store, ForeignFilesAreRejectedAndLeftIntact) {
  TempDir dir;
  write_file(dir / "text.db", "hello, not a database\n");
  write_file(dir / "empty.db", "");
  {
    Db other(dir / "other.db", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    other.exec("CREATE TABLE meta (key TEXT, value TEXT); INSERT INTO meta VALUES ('format', 'x')");
  }
  {
    Db plain(dir / "plain.db", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    plain.exec("CREATE TABLE t (a)");
  }
  for (const char* name : {"text.db", "empty.db", "other.db", "plain.db"}) {
    const std::string before = read_file(dir / name);
    try {
      Store::open_or_create(dir / name);
      ADD_FAILURE() << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
    EXPECT_EQ(read_file(dir / name), before) << name;
  }
  EXPECT_THROW(Store::open_existing(dir / "missing.db", false), InputError);
  EXPECT_THROW(Store::open_existing(dir.path(), false), InputError);
  // A named pipe nobody writes is refused at once by name (it hung `status` and `sweep`).
  const std::string fifo = (dir / "pipe.db");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& open : {std::function<void()>([&] { Store::validate_file(fifo); }),
                           std::function<void()>([&] { Store::open_existing(fifo, false); }),
                           std::function<void()>([&] { Store::open_or_create(fifo); })}) {
    try {
      open();
      ADD_FAILURE() << "a named pipe was opened as a store";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("store '" + fifo + "': not a regular file"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(Store, LockIsExclusive) {
  TempDir dir;
  StoreLock a(dir / "r.db");
  EXPECT_THROW(StoreLock b(dir / "r.db"), InputError);
}

TEST(Store, ConcurrentWritersAreSafe) {
  TempDir dir;
  Store store = Store::open_or_create(dir / "r.db");
  Study study = parse_study(testing::tiny_study("c", 8), "c.toml");
  const auto plan = plan_study(study);
  store.register_study(study, run_identities(plan), run_identities(plan));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < plan.size(); ++t) {
    threads.emplace_back([&, t] {
      const std::string id = plan[t].run_id;
      store.start_run(id, "h", true);
      for (int batch = 0; batch < 20; ++batch) {
        RunUpdate u;
        u.run_id = id;
        for (int i = 0; i < 5; ++i) {
          IterationMetrics m;
          m.iteration = batch * 5 + i;
          m.mean_return = m.iteration;
          u.iterations.push_back(m);
        }
        u.episodes.resize(3);
        u.first_episode_index = batch * 3;
        u.status = batch == 19 ? "finished" : "running";
        u.checkpoint = std::string(1000, 'x');
        u.iterations_done = batch * 5 + 5;
        store.update_run(u);
      }
    });
  }
  for (auto& t : threads) t.join();
  Stmt q(store_connection(store), "SELECT count(*), count(DISTINCT run_id) FROM iterations");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), static_cast<std::int64_t>(plan.size() * 100));
  EXPECT_EQ(q.int64(1), static_cast<std::int64_t>(plan.size()));
  Stmt e(store_connection(store), "SELECT count(*) FROM episodes");
  ASSERT_TRUE(e.step());
  EXPECT_EQ(e.int64(0), static_cast<std::int64_t>(plan.size() * 60));
  Stmt f(store_connection(store),
         "SELECT count(*) FROM runs WHERE status = 'finished' AND iterations_done = 100");
  ASSERT_TRUE(f.step());
  EXPECT_EQ(f.int64(0), static_cast<std::int64_t>(plan.size()));
}

// A store registered with a tiny study, ppo #0 finished with `cpu` seconds of CPU time.
std::string finished_run(Store& store, std::optional<double> cpu) {
  Study study = parse_study(testing::tiny_study("c", 1), "c.toml");
  const auto plan = plan_study(study);
  store.register_study(study, run_identities(plan), run_identities(plan));
  store.start_run(plan[0].run_id, "h", true);
  RunUpdate u;
  u.run_id = plan[0].run_id;
  for (int i = 0; i < 3; ++i) {
    IterationMetrics m;
    m.iteration = i;
    m.mean_return = i;
    u.iterations.push_back(m);
  }
  u.status = "finished";
  u.iterations_done = 3;
  u.seconds = 4.5;
  u.cpu_seconds = cpu;
  store.update_run(u);
  return plan[0].run_id;
}

// Makes the store at `path` what a format-2 build wrote: no runs.cpu_seconds, meta.format 2.
void downgrade_to_format_2(const std::string& path) {
  Db raw(path, SQLITE_OPEN_READWRITE);
  raw.exec("ALTER TABLE runs DROP COLUMN cpu_seconds");
  raw.exec("UPDATE meta SET value = 'codelevel-store-2' WHERE key = 'format'");
}

std::string format_of(const Store& s) {
  Stmt q(store_connection(s), "SELECT value FROM meta WHERE key = 'format'");
  return q.step() ? q.text(0) : "";
}

TEST(Store, RecordsCpuSecondsAndExportsThem) {
  TempDir dir;
  Store store = Store::open_or_create(dir / "r.db");
  const std::string id = finished_run(store, 1.25);
  ASSERT_TRUE(store.find_run(id)->cpu_seconds.has_value());
  EXPECT_EQ(*store.find_run(id)->cpu_seconds, 1.25);
  const auto timed = timed_finished_runs(store, "h", numerics_version());
  ASSERT_EQ(timed.size(), 1u);
  EXPECT_EQ(timed[0].cpu_seconds, 1.25);
  EXPECT_EQ(timed[0].seconds, 4.5);
  export_results(dir / "r.db", {"c"}, dir / "out");
  const std::string timing = read_file(dir / "out/timing.csv");
  EXPECT_NE(timing.find("run_id,seconds,cpu_seconds,host,started_at,finished_at\n"),
            std::string::npos);
  import_results(dir / "out", dir / "b.db");
  Store b = Store::open_existing(dir / "b.db", false);
  ASSERT_TRUE(b.find_run(id)->cpu_seconds.has_value());
  EXPECT_EQ(*b.find_run(id)->cpu_seconds, 1.25);
  // When each run was trained travels with it, so anyone can check that held-out agents were
  // trained after a hypothesis was registered.
  const auto times = [](const std::string& path, const std::string& run) {
    Db db(path, SQLITE_OPEN_READONLY);
    Stmt q(db, "SELECT started_at, finished_at FROM runs WHERE run_id = ?");
    q.bind(1, run);
    return q.step() ? q.text(0) + " " + q.text(1) : std::string();
  };
  const std::string trained = times(dir / "r.db", id);
  ASSERT_EQ(trained.size(), 41u) << trained;  // "YYYY-MM-DDTHH:MM:SSZ YYYY-MM-DDTHH:MM:SSZ"
  EXPECT_EQ(times(dir / "b.db", id), trained);
  EXPECT_NE(timing.find(trained.substr(0, 20) + "," + trained.substr(21) + "\n"), std::string::npos)
      << timing;
  // A time that is not one is refused, naming the file and line.
  std::string bad = timing;
  bad.replace(bad.find(trained.substr(0, 20)), 20, "2026-13-01T00:00:00Z");
  write_file(dir / "out/timing.csv", bad);
  try {
    import_results(dir / "out", dir / "c.db");
    ADD_FAILURE() << "a month 13 imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("timing.csv:2: started_at '2026-13-01T00:00:00Z' is not a "
                                         "UTC time YYYY-MM-DDTHH:MM:SSZ"),
              std::string::npos)
        << e.what();
  }
}

// The export keeps each run's last 100 episodes and every earlier one that reached the time
// limit: a run of 150 episodes (idx = return = 0..149, every 10th truncated) exports idx 50-149
// and the truncated 0, 10, 20, 30, 40; its last100 score stays the mean of 50..149 = 99.5.
TEST(Store, ExportKeepsTheLast100EpisodesAndEveryTruncatedOne) {
  TempDir dir;
  Store store = Store::open_or_create(dir / "r.db");
  const std::string id = finished_run(store, 1.0);
  RunUpdate u;
  u.run_id = id;
  u.first_episode_index = 0;
  for (int e = 0; e < 150; ++e) u.episodes.push_back({e / 50, 10, double(e), e % 10 == 0});
  u.status = "finished";
  u.iterations_done = 3;
  store.update_run(u);
  export_results(dir / "r.db", {"c"}, dir / "out");
  import_results(dir / "out", dir / "b.db");
  Store b = Store::open_existing(dir / "b.db", false);
  Stmt q(store_connection(b), "SELECT idx FROM episodes WHERE run_id = ? ORDER BY idx");
  q.bind(1, id);
  std::vector<std::int64_t> kept;
  while (q.step()) kept.push_back(q.int64(0));
  std::vector<std::int64_t> want = {0, 10, 20, 30, 40};
  for (int e = 50; e < 150; ++e) want.push_back(e);
  EXPECT_EQ(kept, want);
  EXPECT_NE(read_file(dir / "out/runs.csv").find(",99.5\n"), std::string::npos)
      << read_file(dir / "out/runs.csv");
}

TEST(Store, RunWithoutCpuTimeDoesNotCalibrate) {
  TempDir dir;
  Store store = Store::open_or_create(dir / "r.db");
  const std::string id = finished_run(store, std::nullopt);
  EXPECT_FALSE(store.find_run(id)->cpu_seconds.has_value());
  EXPECT_TRUE(timed_finished_runs(store, "h", numerics_version()).empty());
  export_results(dir / "r.db", {"c"}, dir / "out");
  import_results(dir / "out", dir / "b.db");
  EXPECT_FALSE(Store::open_existing(dir / "b.db", false).find_run(id)->cpu_seconds.has_value());
}

TEST(Store, Format2StoreIsReadAsIsAndUpgradedWhenWritten) {
  TempDir dir;
  std::string id;
  {
    Store store = Store::open_or_create(dir / "r.db");
    id = finished_run(store, 2.0);
  }
  downgrade_to_format_2(dir / "r.db");
  {
    Store ro = Store::open_existing(dir / "r.db", false);
    EXPECT_EQ(format_of(ro), "codelevel-store-2");
    ASSERT_TRUE(ro.find_run(id).has_value());
    EXPECT_FALSE(ro.find_run(id)->cpu_seconds.has_value());
    EXPECT_TRUE(timed_finished_runs(ro, "h", numerics_version()).empty());
    export_results(dir / "r.db", {"c"}, dir / "out");
  }
  {
    Store ro = Store::open_existing(dir / "r.db", false);
    EXPECT_EQ(format_of(ro), "codelevel-store-2");  // reading changed nothing
  }
  Store rw = Store::open_existing(dir / "r.db", true);
  EXPECT_EQ(format_of(rw), kStoreFormat);
  EXPECT_FALSE(rw.find_run(id)->cpu_seconds.has_value());
  EXPECT_EQ(rw.find_run(id)->seconds, 4.5);
  Store again = Store::open_existing(dir / "r.db", true);  // upgrading twice is harmless
  EXPECT_EQ(format_of(again), kStoreFormat);
  import_results(dir / "out", dir / "b.db");
  EXPECT_FALSE(Store::open_existing(dir / "b.db", false).find_run(id)->cpu_seconds.has_value());
}

}  // namespace
}  // namespace codelevel::harness
