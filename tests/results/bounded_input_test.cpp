// Reading bounded input (results/csv_text.h): a gzip file that inflates past the limit, data after
// its gzip stream, a cut stream and a CSV whose records would take too much memory are errors
// naming the file (and the limit); concatenated gzip members and plain files read as before.
#include <gtest/gtest.h>
#include <zlib.h>

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "../harness/harness_test_util.h"
#include "results/csv_text.h"

namespace codelevel::results {
namespace {

using harness::testing::input_error_of;
using harness::testing::read_file;
using harness::testing::TempDir;
using harness::testing::write_file;

TEST(BoundedInput, AGzipFileMayNotInflatePastTheLimit) {
  TempDir dir;
  const std::string f = dir / "big.csv.gz";
  write_gzip(f, "a\n" + std::string(1 << 20, '1') + "\n");  // 1 MiB of text, 1 KiB compressed
  EXPECT_LT(std::filesystem::file_size(f), 4096u);
  EXPECT_EQ(read_maybe_gzip(f).size(), (1u << 20) + 3);
  const std::string error = input_error_of([&] { read_maybe_gzip(f, 1 << 19); });
  EXPECT_NE(error.find("cannot read '" + f + "': more than 524288 bytes decompressed"),
            std::string::npos)
      << error;
  const std::string plain = dir / "big.csv";
  write_file(plain, std::string(1000, 'x'));
  EXPECT_NE(input_error_of([&] { read_maybe_gzip(plain, 999); }).find("the limit per file"),
            std::string::npos);
  EXPECT_EQ(read_maybe_gzip(plain, 1000).size(), 1000u);
}

// A named pipe nobody writes reads as empty instead of hanging; one with a writer is read to its
// end; a device and a directory are refused by name.
TEST(BoundedInput, PipesAreReadDevicesAndDirectoriesRefused) {
  TempDir dir;
  const std::string fifo = dir / "monitor.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_maybe_gzip(fifo), "");
  std::thread writer([&] { write_file(fifo, "r,l,t\n1,2,3\n"); });
  // The writer may open after the reader: read until it has, each read ends at its close.
  std::string text;
  for (int i = 0; i < 2000 && text.empty(); ++i) {
    text = read_maybe_gzip(fifo);
    if (text.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  writer.join();
  EXPECT_EQ(text, "r,l,t\n1,2,3\n");
  for (const std::string& path : {std::string("/dev/null"), std::string(dir.path())}) {
    const std::string error = input_error_of([&] { read_maybe_gzip(path); });
    EXPECT_EQ(error, "cannot read '" + path + "': not a regular file");
  }
}

TEST(BoundedInput, DataAfterTheGzipStreamOrACutStreamIsAnError) {
  TempDir dir;
  write_gzip(dir / "a.gz", "a,b\n1,2\n");
  write_gzip(dir / "b.gz", "3,4\n");
  const std::string a = read_file(dir / "a.gz"), b = read_file(dir / "b.gz");
  write_file(dir / "two.gz", a + b);  // `cat a.gz b.gz`: two members, one text
  EXPECT_EQ(read_maybe_gzip(dir / "two.gz"), "a,b\n1,2\n3,4\n");
  for (const std::string& tail :
       {std::string("garbage"), std::string(1, '\0'), std::string("\x1f")}) {
    write_file(dir / "tail.gz", a + tail);
    const std::string error = input_error_of([&] { read_maybe_gzip(dir / "tail.gz"); });
    EXPECT_NE(error.find("data after the end of its gzip stream"), std::string::npos) << error;
  }
  for (std::size_t cut : {a.size() - 1, a.size() - 8, std::size_t{12}}) {
    write_file(dir / "cut.gz", a.substr(0, cut));
    const std::string error = input_error_of([&] { read_maybe_gzip(dir / "cut.gz"); });
    EXPECT_NE(error.find("corrupt gzip data"), std::string::npos) << cut << ": " << error;
  }
}

TEST(BoundedInput, ParsedRecordsHaveAMemoryBudget) {
  std::string text = "a,b\n";
  for (int i = 0; i < 1000; ++i) text += "1,2\n";
  EXPECT_EQ(parse_csv(text, "t.csv").records.size(), 1000u);
  const std::string error = input_error_of([&] { parse_csv(text, "t.csv", 10000); });
  EXPECT_NE(error.find("t.csv:"), std::string::npos) << error;
  EXPECT_NE(error.find("too large"), std::string::npos) << error;
  // The budget is shared by the tables alive and given back when they go.
  const std::size_t one = 150000;
  EXPECT_NO_THROW(parse_csv(text, "t.csv", one));
  {
    const CsvTable held = parse_csv(text, "held.csv", one);
    EXPECT_THROW(parse_csv(text, "t.csv", one), InputError);
  }
  EXPECT_NO_THROW(parse_csv(text, "t.csv", one));
}

}  // namespace
}  // namespace codelevel::results
