// The SQLite wrappers: bind_all binds its arguments to parameters 1..n in order, each by the
// overload of its type.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "results/sqlite.h"

namespace codelevel::results {
namespace {

TEST(Sqlite, BindAllBindsInOrderByType) {
  Db db(":memory:", SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  db.exec("CREATE TABLE t (a TEXT, b INTEGER, c REAL, d REAL)");
  Stmt ins(db, "INSERT INTO t (a, b, c, d) VALUES (?, ?, ?, ?)");
  ins.bind_all(std::string("x"), 7, 2.5, std::optional<double>()).run();
  ins.reset();
  ins.bind_all(std::string("y"), std::int64_t{1} << 40, -1.0, std::optional<double>(3.0)).run();
  Stmt q(db, "SELECT a, b, c, d, typeof(b), typeof(c) FROM t ORDER BY a");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "x");
  EXPECT_EQ(q.int64(1), 7);
  EXPECT_EQ(q.real(2), 2.5);
  EXPECT_TRUE(q.is_null(3));
  EXPECT_EQ(q.text(4), "integer");
  EXPECT_EQ(q.text(5), "real");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "y");
  EXPECT_EQ(q.int64(1), std::int64_t{1} << 40);
  EXPECT_EQ(q.real(2), -1.0);
  EXPECT_EQ(q.real(3), 3.0);
  EXPECT_FALSE(q.step());
}

}  // namespace
}  // namespace codelevel::results
