// The store: embedded schema equals results/schema.sql, WAL mode, validation of foreign files
// (left byte-for-byte intact), and safe concurrent writes from several threads.
#include <gtest/gtest.h>

#include <thread>

#include "../harness/harness_test_util.h"
#include "common/data_path.h"
#include "common/error.h"
#include "harness/run_plan.h"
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

}  // namespace
}  // namespace codelevel::harness
