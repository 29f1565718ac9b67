// Reading a small file a user names (common/input_file.h): a regular file is read whole; a named
// pipe nobody writes, a device, a directory, a missing file and a file over the bound are errors
// naming it, at once (none of them blocks).
#include "common/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.h"

namespace codelevel {
namespace {

std::string error_of(const std::string& path, std::size_t limit = kMaxInputFileBytes) {
  try {
    read_input_file(path, "study file", limit);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/codelevel-input-file-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_;
};

TEST_F(InputFile, ARegularFileIsReadWhole) {
  const std::string path = dir_ + "/s.toml";
  std::ofstream(path, std::ios::binary) << "name = \"s\"\ntail";
  EXPECT_EQ(read_input_file(path, "study file"), "name = \"s\"\ntail");
  EXPECT_EQ(read_input_file(path, "study file", 15), "name = \"s\"\ntail");
}

TEST_F(InputFile, WhatIsNotARegularFileIsRefusedAtOnce) {
  const std::string fifo = dir_ + "/pipe.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), "study file '" + fifo + "': not a regular file");
  EXPECT_EQ(error_of("/dev/zero"), "study file '/dev/zero': not a regular file");
  EXPECT_EQ(error_of(dir_), "study file '" + dir_ + "': not a regular file");
  EXPECT_EQ(error_of(dir_ + "/none.toml"),
            "study file '" + dir_ + "/none.toml': No such file or directory");
}

TEST_F(InputFile, AFileOverTheBoundIsRefused) {
  const std::string path = dir_ + "/big.toml";
  std::ofstream(path) << std::string(101, 'x');
  EXPECT_EQ(error_of(path, 100), "study file '" + path + "': 101 bytes, more than the 100 allowed");
  EXPECT_EQ(read_input_file(path, "study file", 101).size(), 101u);
}

}  // namespace
}  // namespace codelevel
