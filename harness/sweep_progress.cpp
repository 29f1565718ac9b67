#include "harness/sweep_progress.h"

#include <unistd.h>

#include <cstdio>

namespace codelevel::harness {
namespace {

std::string duration_text(double s) {
  if (s < 0) return "?";
  const auto t = static_cast<long long>(s + 0.5);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof(buf), "%lldh%02lldm", t / 3600, t / 60 % 60);
  } else if (t >= 60) {
    std::snprintf(buf, sizeof(buf), "%lldm%02llds", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%llds", t);
  }
  return buf;
}

}  // namespace

SweepProgress::SweepProgress(const std::map<std::string, int>& runs_per_cell,
                             std::int64_t total_work)
    : remaining_(runs_per_cell), total_work_(total_work), start_(std::chrono::steady_clock::now()) {
  for (const auto& [cell, n] : runs_per_cell) runs_total_ += n;
}

void SweepProgress::run_started() { ++running_; }

void SweepProgress::run_ended(const std::string& cell, bool started, bool finished, bool failed) {
  if (started) --running_;
  if (finished) ++finished_;
  if (failed) ++failed_;
  if (finished || failed) {
    std::lock_guard lock(mu_);
    auto it = remaining_.find(cell);
    if (it != remaining_.end() && it->second > 0) --it->second;
  }
}

void SweepProgress::add_work(std::int64_t units, bool this_session) {
  done_work_ += units;
  if (this_session) session_work_ += units;
}

int SweepProgress::cells_done() const {
  std::lock_guard lock(mu_);
  int n = 0;
  for (const auto& [cell, left] : remaining_) n += left == 0 ? 1 : 0;
  return n;
}

double SweepProgress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double SweepProgress::eta_seconds() const {
  const double el = elapsed();
  const auto session = session_work_.load();
  if (session <= 0 || el < 1.0) return -1.0;
  const double left = static_cast<double>(total_work_ - done_work_.load());
  return left <= 0 ? 0.0 : left / (static_cast<double>(session) / el);
}

ProgressDisplay::ProgressDisplay(const SweepProgress& progress, std::string label,
                                 double period_seconds)
    : progress_(progress), label_(std::move(label)), tty_(isatty(STDERR_FILENO) != 0) {
  const auto period = std::chrono::duration<double>(tty_ ? 1.0 : period_seconds);
  thread_ = std::thread([this, period] {
    std::unique_lock lock(mu_);
    while (!stop_) {
      cv_.wait_for(lock, period, [this] { return stop_.load(); });
      if (stop_) break;
      if (tty_) {
        std::fprintf(stderr, "\r%s\033[K", line().c_str());
      } else {
        std::fprintf(stderr, "%s\n", line().c_str());
      }
      std::fflush(stderr);
    }
  });
}

ProgressDisplay::~ProgressDisplay() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
  std::fprintf(stderr, tty_ ? "\r%s\033[K\n" : "%s\n", line().c_str());
}

std::string ProgressDisplay::line() const {
  const auto& p = progress_;
  const int pending = p.runs_total() - p.running() - p.finished() - p.failed();
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "[%s] cells %d/%d done | runs: %d running, %d finished, %d failed, %d pending "
                "of %d | elapsed %s, ETA %s",
                label_.c_str(), p.cells_done(), p.cells_total(), p.running(), p.finished(),
                p.failed(), pending, p.runs_total(), duration_text(p.elapsed()).c_str(),
                duration_text(p.eta_seconds()).c_str());
  return buf;
}

}  // namespace codelevel::harness
