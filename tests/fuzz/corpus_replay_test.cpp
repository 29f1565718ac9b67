// The fuzz targets' seed corpora (tests/fuzz/corpus/<target>/) replayed through the entry
// functions the libFuzzer mains call (tests/fuzz/fuzz_entries.h): every input parses or is
// rejected with an InputError, never another exception. The saved findings
// (tests/fuzz/findings/<target>/) replay the same way in DISABLED_Findings, for whoever fixes them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "common/error.h"
#include "tests/fuzz/fuzz_entries.h"

namespace fs = std::filesystem;
using codelevel::fuzz::fuzz_entries;

namespace {

// The bytes of a file.
std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// Replays every file under `root`/<target>/ through its target's entry; returns the files run.
int replay(const fs::path& root) {
  int files = 0;
  for (const auto& [name, entry] : fuzz_entries()) {
    const fs::path dir = root / name;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      const std::vector<std::uint8_t> bytes = read_bytes(e.path());
      SCOPED_TRACE(e.path().string());
      try {
        entry(bytes.data(), bytes.size());
      } catch (const codelevel::InputError&) {
      } catch (const std::exception& ex) {
        ADD_FAILURE() << "not an InputError: " << ex.what();
      }
      ++files;
    }
  }
  return files;
}

TEST(FuzzCorpus, EveryTargetHasASeedCorpus) {
  for (const auto& [name, entry] : fuzz_entries()) {
    const fs::path dir = fs::path(CODELEVEL_FUZZ_DIR) / "corpus" / name;
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    EXPECT_FALSE(fs::is_empty(dir)) << dir;
  }
}

TEST(FuzzCorpus, ReplaysWithoutCrashOrForeignException) {
  EXPECT_GT(replay(fs::path(CODELEVEL_FUZZ_DIR) / "corpus"), 0);
}

TEST(FuzzCorpus, DISABLED_Findings) { replay(fs::path(CODELEVEL_FUZZ_DIR) / "findings"); }

}  // namespace
