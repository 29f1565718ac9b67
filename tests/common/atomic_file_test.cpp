// Writing a file whole or not at all (common/atomic_file.h) and appending with every write
// checked (common/append_file.h): a failed write throws FileWriteError naming the file and leaves
// no partial file; devices are written in place, never replaced.
#include "common/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/append_file.h"
#include "common/file_write_error.h"

namespace fs = std::filesystem;

namespace codelevel {
namespace {

std::string read(const fs::path& p) {
  std::stringstream ss;
  ss << std::ifstream(p, std::ios::binary).rdbuf();
  return ss.str();
}

// A fresh directory, removed at destruction.
struct Dir {
  fs::path path;
  Dir() {
    char tmpl[] = "/tmp/codelevel-atomic-XXXXXX";
    path = ::mkdtemp(tmpl);
  }
  ~Dir() { fs::remove_all(path); }
};

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  Dir d;
  const fs::path f = d.path / "a.txt";
  write_file_atomically(f, "first");
  write_file_atomically(f, "second");
  EXPECT_EQ(read(f), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(d.path), fs::directory_iterator()), 1);
}

TEST(AtomicFile, AFailedWriteNamesTheFileAndKeepsTheEarlierOne) {
  Dir d;
  const fs::path f = d.path / "a.txt";
  write_file_atomically(f, "kept");
  fs::create_directory(atomic_temporary_path(f));  // the temporary name cannot be a file
  try {
    write_file_atomically(f, "lost");
    FAIL() << "no error";
  } catch (const FileWriteError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '" + f.string() + "'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read(f), "kept");
  EXPECT_THROW(write_file_atomically(d.path / "no/such/dir.txt", "x"), FileWriteError);
}

TEST(AtomicFile, ADeviceIsWrittenInPlaceAndAFullOneIsAnError) {
  EXPECT_NO_THROW(write_file_atomically("/dev/null", "x"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_THROW(write_file_atomically("/dev/full", "x"), FileWriteError);
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(AtomicFile, ASymlinkKeepsPointingAtItsReplacedTarget) {
  Dir d;
  write_file_atomically(d.path / "target", "old");
  fs::create_symlink(d.path / "target", d.path / "link");
  write_file_atomically(d.path / "link", "new");
  EXPECT_TRUE(fs::is_symlink(d.path / "link"));
  EXPECT_EQ(read(d.path / "target"), "new");
}

TEST(AppendFile, EveryAppendIsCheckedAtOnce) {
  Dir d;
  AppendFile f;
  f.open(d.path / "log.csv", true);
  f.append("a\n");
  EXPECT_EQ(read(d.path / "log.csv"), "a\n");  // a reader sees it at once
  f.close();
  AppendFile again;
  again.open(d.path / "log.csv", false);
  again.append("b\n");
  again.close();
  EXPECT_EQ(read(d.path / "log.csv"), "a\nb\n");
  AppendFile full;
  full.open("/dev/full", false);
  EXPECT_THROW(full.append("x"), FileWriteError);
}

}  // namespace
}  // namespace codelevel
