// `codelevel bench peer` with no peer installed (both peer lookups pointed at missing files):
// one line naming the missing packages and scripts/install-peers.sh, exit status 1, no traceback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "cli_run.h"

namespace {

using codelevel::testing::run;

TEST(BenchPeer, NoPeerInstalledIsOneLineErrorNamingThePackages) {
  setenv("CODELEVEL_PEER_PYTHON", "/nonexistent/python3", 1);
  setenv("CODELEVEL_LIBTORCH_PEER", "/nonexistent/codelevel_libtorch_peer", 1);
  const auto r = run("bench peer --reps 1");
  unsetenv("CODELEVEL_PEER_PYTHON");
  unsetenv("CODELEVEL_LIBTORCH_PEER");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(r.output.rfind("codelevel bench: error: no peer is installed", 0), 0) << r.output;
  EXPECT_NE(r.output.find("python3-torch"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libtorch-dev"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("scripts/install-peers.sh"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << r.output;
}

TEST(BenchPeer, PythonWithoutTorchCountsAsMissing) {
  setenv("CODELEVEL_PEER_PYTHON", "/bin/false", 1);
  setenv("CODELEVEL_LIBTORCH_PEER", "/nonexistent/codelevel_libtorch_peer", 1);
  const auto r = run("bench peer --reps 1");
  unsetenv("CODELEVEL_PEER_PYTHON");
  unsetenv("CODELEVEL_LIBTORCH_PEER");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("no peer is installed"), std::string::npos) << r.output;
}

}  // namespace
