// The numerics version is computed by cmake/numerics_version.cmake from the files that decide the
// numbers. These tests run that script, with this build's parameters, on a copy of the source
// tree: first checking that it reproduces the version compiled into this binary (so the test
// exercises the real computation), then that edits outside the hashed set keep it and edits inside
// change it.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/numerics_version.h"

namespace fs = std::filesystem;

namespace codelevel {
namespace {

std::vector<std::string> build_args() {
  std::ifstream in(CODELEVEL_NUMERICS_ARGS_FILE);
  std::vector<std::string> args;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) args.push_back(line);
  }
  return args;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs the script on `src` with this build's parameters, `override` replacing one of them.
std::string compute(const std::string& src, const std::string& override_arg = "") {
  std::string cmd = shell_quote(CODELEVEL_CMAKE_COMMAND);
  for (std::string a : build_args()) {
    if (a.rfind("-DSRC=", 0) == 0) a = "-DSRC=" + src;
    if (!override_arg.empty() &&
        a.substr(0, a.find('=')) == override_arg.substr(0, override_arg.find('='))) {
      a = override_arg;
    }
    cmd += " " + shell_quote(a);
  }
  cmd += " -P " + shell_quote(std::string(CODELEVEL_SOURCE_DIR) + "/cmake/numerics_version.cmake");
  FILE* p = popen(cmd.c_str(), "r");
  EXPECT_NE(p, nullptr);
  std::string out;
  char buf[256];
  while (p != nullptr && std::fgets(buf, sizeof(buf), p) != nullptr) out += buf;
  EXPECT_EQ(pclose(p), 0) << cmd;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

void append(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::app) << text;
}

class NumericsVersionTree : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ =
        fs::temp_directory_path() /
        ("codelevel-numerics-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    const fs::path src = CODELEVEL_SOURCE_DIR;
    for (const char* d : {"algos", "envs", "common", "reference", "report", "stats", "harness"}) {
      fs::copy(src / d, root_ / d, fs::copy_options::recursive);
    }
    fs::copy(src / "README.md", root_ / "README.md");
    base_ = compute(root_.string());
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
  std::string base_;
};

TEST(NumericsVersion, ScriptReproducesTheCompiledVersion) {
  EXPECT_EQ(compute(CODELEVEL_SOURCE_DIR), raw_numerics_version());
}

TEST_F(NumericsVersionTree, CopyOfTheTreeHasTheBuildsVersion) {
  EXPECT_EQ(base_, raw_numerics_version());
}

TEST_F(NumericsVersionTree, DocsReportStatsHarnessAndStudiesKeepIt) {
  append(root_ / "README.md", "\nA documentation change.\n");
  append(root_ / "report/table_render.cpp", "\n// a report change\n");
  append(root_ / "stats/bootstrap.cpp", "\n// a statistics change\n");
  append(root_ / "harness/sweep.cpp", "\n// a bookkeeping change\n");
  append(root_ / "harness/README.md", "\nMore harness docs.\n");
  append(root_ / "reference/studies/quick.toml", "\n# a comment\n");
  append(root_ / "common/data_path.cpp", "\n// not a numerics file\n");
  append(root_ / "reference/numerics-equivalences.toml", "\n# equivalences are not hashed\n");
  EXPECT_EQ(compute(root_.string()), base_);
}

TEST_F(NumericsVersionTree, EveryHashedFileChangesIt) {
  for (const char* f : {"algos/trainer.cpp", "algos/CMakeLists.txt", "algos/dense_product.h",
                        "envs/mujoco_task.cpp", "envs/models/hopper.xml", "common/rng.h",
                        "reference/presets/ppo.toml"}) {
    const fs::path file = root_ / f;
    const std::string saved = [&] {
      std::ifstream in(file, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      return ss.str();
    }();
    append(file, "\n");
    EXPECT_NE(compute(root_.string()), base_) << f;
    std::ofstream(file, std::ios::binary | std::ios::trunc) << saved;
  }
  EXPECT_EQ(compute(root_.string()), base_);  // restored
  append(root_ / "algos/new_optimization.h", "// a new file\n");
  EXPECT_NE(compute(root_.string()), base_);
}

TEST_F(NumericsVersionTree, BuildParametersChangeIt) {
  EXPECT_NE(compute(root_.string(), "-DPRECISION=float64"), base_);
  EXPECT_NE(compute(root_.string(), "-DCOMPILER=GNU 99.0"), base_);
  EXPECT_NE(compute(root_.string(), "-DFLAGS=-O2"), base_);
  EXPECT_NE(compute(root_.string(), "-DTARGET=SSE2"), base_);
  EXPECT_NE(compute(root_.string(), "-DMUJOCO=3.1.0"), base_);
  EXPECT_NE(compute(root_.string(), "-DEIGEN=3.3.0"), base_);
}

TEST(NumericsEquivalences, FollowsChainsToTheOldest) {
  const std::vector<NumericsEquivalence> eq = {{"c", "b", "p"}, {"b", "a", "p"}};
  EXPECT_EQ(canonical_numerics_version("c", eq), "a");
  EXPECT_EQ(canonical_numerics_version("b", eq), "a");
  EXPECT_EQ(canonical_numerics_version("a", eq), "a");
  EXPECT_EQ(canonical_numerics_version("z", eq), "z");
}

TEST(NumericsEquivalences, FileParsingAndErrors) {
  const fs::path f = fs::temp_directory_path() / "codelevel-equivalences-test.toml";
  std::ofstream(f) << "[[equivalent]]\nversion = \"n2\"\nsame_as = \"n1\"\nproof = \"x\"\n";
  const auto eq = load_numerics_equivalences(f.string());
  ASSERT_EQ(eq.size(), 1u);
  EXPECT_EQ(eq[0].same_as, "n1");
  std::ofstream(f) << "[[equivalent]]\nversion = \"a\"\nsame_as = \"b\"\nproof = \"x\"\n"
                      "[[equivalent]]\nversion = \"b\"\nsame_as = \"a\"\nproof = \"x\"\n";
  EXPECT_THROW(load_numerics_equivalences(f.string()), InputError);
  std::ofstream(f) << "[[equivalent]]\nversion = \"a\"\nproof = \"x\"\n";
  EXPECT_THROW(load_numerics_equivalences(f.string()), InputError);
  std::ofstream(f) << "[[equivalent]]\nversion = \"a\"\nsame_as = \"b\"\nproof = \"x\"\nfoo = 1\n";
  EXPECT_THROW(load_numerics_equivalences(f.string()), InputError);
  fs::remove(f);
  EXPECT_TRUE(load_numerics_equivalences(f.string()).empty());
}

}  // namespace
}  // namespace codelevel
