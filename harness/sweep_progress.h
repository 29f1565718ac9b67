// Live counters of a sweep, updated by the workers and read by the progress display: runs
// running / finished / failed, cells complete, and work done for the ETA.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace codelevel::harness {

// Shared sweep counters (thread-safe).
class SweepProgress {
 public:
  // Sets up counters for `runs_per_cell` (cell -> runs this sweep covers) and the total work.
  SweepProgress(const std::map<std::string, int>& runs_per_cell, std::int64_t total_work);

  // A run of `cell` started (resumed counts too).
  void run_started();
  // A run of `cell` ended: finished (or found finished), failed, or interrupted; `started` if
  // run_started() was called for it.
  void run_ended(const std::string& cell, bool started, bool finished, bool failed);
  // `units` of work were done this session (or found done in the store).
  void add_work(std::int64_t units, bool this_session);

  // Counters for display.
  int cells_total() const { return static_cast<int>(remaining_.size()); }
  int cells_done() const;
  int running() const { return running_.load(); }
  int finished() const { return finished_.load(); }
  int failed() const { return failed_.load(); }
  int runs_total() const { return runs_total_; }
  // Estimated seconds to completion (negative: unknown yet).
  double eta_seconds() const;
  // Seconds since construction.
  double elapsed() const;

 private:
  mutable std::mutex mu_;
  std::map<std::string, int> remaining_;
  int runs_total_ = 0;
  std::atomic<int> running_{0}, finished_{0}, failed_{0};
  std::int64_t total_work_ = 0;
  std::atomic<std::int64_t> done_work_{0}, session_work_{0};
  std::chrono::steady_clock::time_point start_;
};

// Prints a one-line progress summary to stderr every `period` until stopped (a background
// thread; rewrites the line in place on a terminal, appends lines otherwise).
class ProgressDisplay {
 public:
  // Starts printing `progress` for `label`.
  ProgressDisplay(const SweepProgress& progress, std::string label, double period_seconds);
  // Stops and prints the final line.
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  // Formats the current line.
  std::string line() const;

 private:
  const SweepProgress& progress_;
  std::string label_;
  bool tty_;
  std::atomic<bool> stop_{false};
  std::mutex mu_;
  std::condition_variable cv_;
  std::thread thread_;
};

}  // namespace codelevel::harness
