// Thin RAII wrappers over the SQLite C API: an owned connection and a prepared statement. Errors
// throw StoreError (a std::runtime_error) with the store path and SQLite's message.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace codelevel::results {

// A failure of the store itself (I/O, corruption, constraint violation).
class StoreError : public std::runtime_error {
 public:
  explicit StoreError(const std::string& what) : std::runtime_error(what) {}
};

// An owned sqlite3 connection.
class Db {
 public:
  Db() = default;
  // Opens `path` with sqlite3_open_v2 `flags`; throws StoreError on failure.
  Db(const std::string& path, int flags);
  // Takes ownership of an open handle of `path` (extended result codes and busy timeout are set).
  Db(sqlite3* handle, const std::string& path);
  ~Db();
  Db(Db&& o) noexcept;
  Db& operator=(Db&& o) noexcept;
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  // The raw handle.
  sqlite3* get() const { return db_; }
  // The path it was opened with.
  const std::string& path() const { return path_; }
  // Runs one or more SQL statements without results.
  void exec(const std::string& sql) const;
  // Throws StoreError naming `what` with the connection's last message.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

// A prepared statement bound to one Db.
class Stmt {
 public:
  // Prepares `sql` on `db`.
  Stmt(const Db& db, const std::string& sql);
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  // Binders (1-based parameter index); each returns *this.
  Stmt& bind(int i, const std::string& v);
  Stmt& bind(int i, std::int64_t v);
  Stmt& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
  Stmt& bind(int i, double v);
  Stmt& bind_null(int i);
  Stmt& bind_blob(int i, const std::string& bytes);
  // Binds an optional double (null when empty).
  Stmt& bind(int i, std::optional<double> v) { return v ? bind(i, *v) : bind_null(i); }
  // Binds `v...` to parameters 1, 2, ... in order.
  template <typename... Args>
  Stmt& bind_all(const Args&... v) {
    int i = 0;
    (bind(++i, v), ...);
    return *this;
  }

  // Steps once: true if a row is available, false when done.
  bool step();
  // Steps to completion (for statements without rows).
  void run();
  // Resets for re-execution with new bindings.
  void reset();

  // Column accessors of the current row (0-based).
  std::string text(int c) const;
  std::int64_t int64(int c) const;
  double real(int c) const;
  bool is_null(int c) const;
  int columns() const;
  sqlite3_stmt* get() const { return st_; }

 private:
  const Db& db_;
  sqlite3_stmt* st_ = nullptr;
};

// A transaction (BEGIN IMMEDIATE) rolled back unless commit() is called.
class Transaction {
 public:
  // Begins an immediate transaction on `db`.
  explicit Transaction(const Db& db);
  ~Transaction();
  // Commits.
  void commit();

 private:
  const Db& db_;
  bool done_ = false;
};

}  // namespace codelevel::results
