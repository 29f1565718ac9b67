// The one subprocess helper of the tests: runs a shell command line, or the codelevel binary of
// this build with arguments, and captures its output and exit status.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace codelevel::testing {

// Exit status and output of a subprocess.
struct Result {
  int status = -1;     // exit status, or 128 + signal
  std::string output;  // stdout and stderr
};

// Runs `CMD 2>&1` through the shell; returns its exit status and everything it printed.
inline Result run_shell(const std::string& cmd) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  Result r;
  if (p == nullptr) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  return r;
}

// Runs `codelevel ARGS 2>&1`; returns its exit status and everything it printed.
inline Result run(const std::string& args) {
  return run_shell(std::string("'") + CODELEVEL_BINARY + "' " + args);
}

}  // namespace codelevel::testing
