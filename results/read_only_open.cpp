#include "results/read_only_open.h"

#include <cctype>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "common/file_write_error.h"

namespace codelevel::results {
namespace {

// Opens `name` (a path, or a URI with SQLITE_OPEN_URI) read-only; throws StoreError naming
// `path` if SQLite cannot open it at all.
sqlite3* open_handle(const std::string& name, const std::string& path, int flags) {
  sqlite3* db = nullptr;
  const int rc = sqlite3_open_v2(name.c_str(), &db, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    if (db) sqlite3_close_v2(db);
    throw StoreError("store '" + path + "': cannot open: " + msg);
  }
  sqlite3_busy_timeout(db, 30000);
  return db;
}

// The primary result code of a first read of the schema.
int probe(sqlite3* db) {
  return sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr) & 0xFF;
}

// `path` as an SQLite file: URI (RFC 3986 percent-encoding of everything but unreserved and '/').
std::string file_uri(const std::string& path) {
  std::string out = "file:";
  const char* hex = "0123456789ABCDEF";
  for (unsigned char c : std::filesystem::absolute(path).string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// Throws for a first read that failed on the machine, not on the file (an I/O error, a full disk,
// a file-size limit): not a StoreError, which callers report as bad input. SQLite writes the WAL
// index <store>-shm even to read, so a file-size limit below its 32 KiB fails there.
void throw_if_machine_failed(sqlite3* db, const std::string& path, int rc) {
  if (rc != SQLITE_IOERR && rc != SQLITE_FULL && rc != SQLITE_NOMEM) return;
  const int extended = sqlite3_extended_errcode(db);
  const int os_error = sqlite3_system_errno(db);
  const std::string message = sqlite3_errmsg(db);
  sqlite3_close_v2(db);
  if (os_error != 0 && (extended == SQLITE_IOERR_SHMSIZE || extended == SQLITE_IOERR_SHMOPEN ||
                        extended == SQLITE_IOERR_SHMMAP || rc == SQLITE_FULL)) {
    throw FileWriteError("cannot write '" + path + "-shm' (the WAL index SQLite needs to read " +
                         "the store '" + path + "'): " + std::strerror(os_error));
  }
  throw std::runtime_error(
      "store '" + path + "': cannot read: " + message +
      (os_error != 0 ? std::string(" (") + std::strerror(os_error) + ")" : ""));
}

}  // namespace

sqlite3* open_read_only_handle(const std::string& path) {
  sqlite3* db = open_handle(path, path, SQLITE_OPEN_READONLY);
  const int rc = probe(db);
  throw_if_machine_failed(db, path, rc);
  // Readable, or an error (not a database, corrupt, ...) the caller's first query reports.
  if (rc != SQLITE_READONLY && rc != SQLITE_CANTOPEN) return db;
  const std::string message = sqlite3_errmsg(db);
  sqlite3_close_v2(db);
  // The WAL index cannot be created here. Without pending WAL content the main file is complete.
  std::error_code ec;
  const auto wal_size = std::filesystem::file_size(path + "-wal", ec);
  if (!ec && wal_size > 0) {
    throw StoreError("store '" + path + "': cannot read: " + message + " (its directory is " +
                     "read-only and '" + path +
                     "-wal' holds commits not yet in the store; open it " +
                     "once where the directory is writable)");
  }
  db = open_handle(file_uri(path) + "?immutable=1", path, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI);
  if (probe(db) != SQLITE_OK) {
    const std::string again = sqlite3_errmsg(db);
    sqlite3_close_v2(db);
    throw StoreError("store '" + path + "': cannot read: " + message + "; " + again);
  }
  return db;
}

Db open_read_only(const std::string& path) { return Db(open_read_only_handle(path), path); }

}  // namespace codelevel::results
