// An exclusive advisory lock (flock) on "<store>.lock", held by the one process that writes a store
// (a sweep or a merge), so two sweeps never run the same runs into the same file. The lock file is
// named after the store's resolved path (symlinks and ".." resolved), so every path to one store
// takes the same lock. The kernel releases it when the process dies, so kill -9 leaves no stale
// lock.
#pragma once

#include <string>

namespace codelevel::results {

// The lock file of a store: "<resolved store path>.lock".
std::string store_lock_path(const std::string& store_path);

// Holds the lock for its lifetime.
class StoreLock {
 public:
  // Takes the lock without waiting; throws InputError if another process holds it.
  explicit StoreLock(const std::string& store_path);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace codelevel::results
