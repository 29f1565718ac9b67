// Exit statuses of failures outside the input: a file-size limit (ulimit -f) no longer kills the
// command with SIGXFSZ and no message; the write fails, the command prints one error line and exits
// with status 1 (the status of disk full and other I/O failures), and finished runs stay stored.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.h"

namespace {

using codelevel::testing::Result;

// Runs a bash command line; its exit status (128 + signal when killed) and output.
Result bash(const std::string& script) {
  return codelevel::testing::run_shell("bash -c '" + script + "'");
}

TEST(ExitStatus, FileSizeLimitIsAnErrorNotASignal) {
  const std::string dir = ::testing::TempDir() + "/exit_status_fsize";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/f.toml")
      << "name = \"f\"\ndescription = \"d\"\nagents = 2\nsteps = 5120\nenvs = [\"Hopper-v2\"]\n"
         "algos = [\"ppo\"]\nset = [\"steps_per_iteration=256\", \"num_minibatches=4\", "
         "\"ppo_epochs=1\", \"value_epochs=1\"]\n";
  // 200 KiB: the store's WAL outgrows it within the first run's checkpoints.
  const Result r =
      bash("ulimit -f 200; exec \"" + std::string(CODELEVEL_BINARY) + "\" sweep --study " + dir +
           "/f.toml --store " + dir + "/f.db --checkpoint-every 1 -q");
  EXPECT_EQ(r.status, 1) << r.output;  // not -1 (killed by SIGXFSZ)
  EXPECT_NE(r.output.find("codelevel sweep: error:"), std::string::npos) << r.output;
}

}  // namespace
