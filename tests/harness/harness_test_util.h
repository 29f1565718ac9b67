// Helpers of the harness tests: temp dirs, tiny studies, the codelevel binary run in the
// foreground (through tests/cli_run.h).
#pragma once

#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_run.h"
#include "common/error.h"
#include "results/run_digest.h"
#include "results/store.h"
#include "results/store_connection.h"

namespace codelevel::harness::testing {

using namespace results;

// The tiny per-cell overrides every test study uses (~3 iterations of 256 steps).
inline const char* kTinySets =
    "set = [\"steps_per_iteration=256\", \"num_minibatches=4\", \"ppo_epochs=2\", "
    "\"value_epochs=2\", \"diagnostics_every=2\"]\n";

// A fresh temporary directory, removed at destruction.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/codelevel-harness-XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  // `name` inside the directory.
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Writes `text` to `path`.
inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Reads a whole file.
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A tiny study file: `algos` x Hopper-v2 (and Walker2d-v2 if `two_envs`), `agents` agents.
inline std::string tiny_study(const std::string& name, int agents, int steps = 768,
                              const std::string& algos = "\"ppo\", \"trpo\"",
                              bool two_envs = false) {
  std::string s = "name = \"" + name + "\"\ndescription = \"tiny test study\"\nreduced = true\n";
  s += "agents = " + std::to_string(agents) + "\nsteps = " + std::to_string(steps) + "\n";
  s += two_envs ? "envs = [\"Hopper-v2\", \"Walker2d-v2\"]\n" : "envs = [\"Hopper-v2\"]\n";
  s += "algos = [" + algos + "]\n";
  s += kTinySets;
  return s;
}

// The message of the InputError that `f` throws, or "" when it throws none.
inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Result of a subprocess.
struct ProcResult {
  int status = -1;  // exit status, or 128 + signal
  std::string out;  // stdout + stderr
};

// Runs a shell command line and captures its output (tests/cli_run.h).
inline ProcResult run_shell(const std::string& cmd) {
  const ::codelevel::testing::Result r = ::codelevel::testing::run_shell(cmd);
  return {r.status, r.output};
}

// Runs the codelevel binary with `args` (a shell-quoted string).
inline ProcResult codelevel(const std::string& args) {
  const ::codelevel::testing::Result r = ::codelevel::testing::run(args);
  return {r.status, r.output};
}

// Sweeps the tiny study "tiny" (one ppo agent, written to DIR/tiny.toml) into `store`.
inline void sweep_one_agent(const TempDir& dir, const std::string& store) {
  write_file(dir / "tiny.toml", tiny_study("tiny", 1, 768, "\"ppo\""));
  const ProcResult r =
      codelevel("sweep --study " + dir / "tiny.toml" + " --store " + store + " -q");
  ASSERT_EQ(r.status, 0) << r.out;
}

// Runs codelevel with `args` in a shell whose file-size limit is `blocks` 512-byte blocks.
inline ProcResult codelevel_with_file_limit(int blocks, const std::string& args) {
  return run_shell("sh -c \"ulimit -f " + std::to_string(blocks) + "; exec '" + CODELEVEL_BINARY +
                   "' " + args + "\"");
}

// run_id -> (status, digest) of every run in a store.
inline std::map<std::string, std::pair<std::string, std::string>> digests(
    const std::string& store) {
  Store s = Store::open_existing(store, false);
  std::map<std::string, std::pair<std::string, std::string>> m;
  for (const auto& d : store_digests(s, "")) m[d.run_id] = {d.status, d.digest};
  return m;
}

}  // namespace codelevel::harness::testing
