// Runs the codelevel binary of this build with arguments and captures its output and exit code.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace codelevel::testing {

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

// Runs `codelevel ARGS 2>&1`; returns its exit status and everything it printed.
inline Result run(const std::string& args) {
  const std::string cmd = std::string(CODELEVEL_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  Result r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

}  // namespace codelevel::testing
