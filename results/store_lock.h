// An exclusive advisory lock held by the one process that writes a store (a sweep, a merge, an
// import), so two writers never run the same runs into the same file. It is taken twice: on
// "<store>.lock", named after the store's resolved path (symlinks and ".." resolved), which also
// serialises the creation of a store that does not exist yet; and on the store file itself, by its
// identity (device and inode), so a second name of the same file (a hard link) takes the same
// lock. The second is an OFD lock (fcntl F_OFD_SETLK) on one byte far beyond any that SQLite
// locks, so readers and SQLite's own locking are not affected. The kernel releases both when the
// process dies, so kill -9 leaves no stale lock.
#pragma once

#include <string>

namespace codelevel::results {

// The lock file of a store: "<resolved store path>.lock".
std::string store_lock_path(const std::string& store_path);

// Holds the lock for its lifetime. Construct it before and destroy it after this process's
// connections to the store: closing a descriptor of the store file drops the POSIX locks SQLite
// holds on it in this process.
class StoreLock {
 public:
  // Takes the lock without waiting (on the store file too if it exists); throws InputError if
  // another process holds it, through this path or another name of the same file.
  explicit StoreLock(const std::string& store_path);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

  // Takes the lock on the store file by its identity if it is not held yet: to call once a store
  // that did not exist at construction has been created. Throws InputError as the constructor.
  void lock_store_file();

 private:
  std::string store_path_;
  int fd_ = -1;       // "<store>.lock"
  int file_fd_ = -1;  // the store file, locked by its identity
};

}  // namespace codelevel::results
