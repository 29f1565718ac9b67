// The one subprocess helper of the tests: runs a shell command line, or the codelevel binary of
// this build with arguments, and captures its output and exit status; or starts the binary in the
// background and waits for it.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace codelevel::testing {

// Exit status and output of a subprocess.
struct Result {
  int status = -1;     // exit status, or 128 + signal
  std::string output;  // stdout and stderr
};

// Exit status of a subprocess and its stdout and stderr apart.
struct SplitResult {
  int status = -1;  // exit status, or 128 + signal
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `CMD` through the shell as it is; returns its exit status and what it wrote to stdout.
inline Result capture_stdout(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  Result r;
  if (p == nullptr) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

// Runs `CMD 2>&1` through the shell; returns its exit status and everything it printed.
inline Result run_shell(const std::string& cmd) { return capture_stdout(cmd + " 2>&1"); }

// Runs `codelevel ARGS 2>&1`; returns its exit status and everything it printed.
inline Result run(const std::string& args) {
  return run_shell(std::string("'") + CODELEVEL_BINARY + "' " + args);
}

// Runs `codelevel ARGS`; returns its exit status, its stdout and, apart, its stderr.
inline SplitResult run_split(const std::string& args) {
  char err_path[] = "/tmp/codelevel-stderr-XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd < 0) return {};
  close(fd);
  const Result r =
      capture_stdout(std::string("'") + CODELEVEL_BINARY + "' " + args + " 2>'" + err_path + "'");
  std::stringstream err;
  err << std::ifstream(err_path, std::ios::binary).rdbuf();
  unlink(err_path);
  return {r.status, r.output, err.str()};
}

// Starts the codelevel binary with `args` (not through a shell), stdout and stderr to `log`;
// returns the pid.
inline pid_t spawn_codelevel(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(CODELEVEL_BINARY));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(127);
    dup2(fd, 1);
    dup2(fd, 2);
    execv(CODELEVEL_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

// Waits for `pid`: its exit status, or 128 + signal when it was killed; -1 when it could not be
// waited for or was still running after `timeout_s` (it is then killed with SIGKILL).
inline int wait_status(pid_t pid, double timeout_s = 600) {
  if (pid <= 0) return -1;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int st = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &st, WNOHANG);
    if (r == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    if (r < 0 && errno != EINTR) return -1;
    if (std::chrono::steady_clock::now() >= end) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace codelevel::testing
