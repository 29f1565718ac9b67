// Memory stays bounded whatever the input (issue 31): `import` of a small gzip file that inflates
// past 256 MiB and `convert` of an absurd --steps / --steps-per-iteration are one-line errors
// naming the file or the options and the limit, before memory runs out (they took gigabytes;
// peak RSS in BENCHMARKS.md). The limits themselves: results/csv_text.h,
// results/conversion_size.h.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "../harness/harness_test_util.h"
#include "common/data_path.h"

namespace fs = std::filesystem;

namespace codelevel::harness {
namespace {

using testing::codelevel;
using testing::TempDir;
using testing::write_file;

// Writes a gzip file at `path` of `header` and then `bytes` more of repeated `line`s, streamed
// (fast compression: a few MB on disk).
void write_inflating_gzip(const std::string& path, const std::string& header,
                          const std::string& line, std::size_t bytes) {
  gzFile f = gzopen(path.c_str(), "wb1");
  ASSERT_NE(f, nullptr);
  gzwrite(f, header.data(), static_cast<unsigned>(header.size()));
  std::string chunk;
  while (chunk.size() < (1u << 20)) chunk += line;
  for (std::size_t done = 0; done < bytes; done += chunk.size()) {
    ASSERT_EQ(gzwrite(f, chunk.data(), static_cast<unsigned>(chunk.size())),
              static_cast<int>(chunk.size()));
  }
  ASSERT_EQ(gzclose(f), Z_OK);
}

TEST(BoundedInputCli, ImportRefusesAFileThatInflatesPastTheLimit) {
  TempDir dir;
  fs::copy(data_path("reference/results/examples/foreign-example"), dir / "ex",
           fs::copy_options::recursive);
  fs::remove(dir / "ex/iterations.csv");
  write_inflating_gzip(dir / "ex/iterations.csv.gz",
                       "run_id,iteration,env_steps,mean_return,episodes\n",
                       "foreign-0,1,2048,100,1\n", std::size_t{300} << 20);
  EXPECT_LT(fs::file_size(dir / "ex/iterations.csv.gz"), std::uintmax_t{8} << 20);
  const auto r = codelevel("import " + dir / "ex" + " --into " + dir / "x.db");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("iterations.csv.gz': more than 256 MiB decompressed (the limit per file)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "x.db"));
}

TEST(BoundedInputCli, ConvertRefusesAnAbsurdIterationCount) {
  TempDir dir;
  write_file(dir / "m.csv", "#{\"t_start\": 0, \"env_id\": \"Hopper-v4\"}\nr,l,t\n10,1000,0\n");
  const auto r = codelevel(
      "convert --format monitor --algo ppo --env Hopper-v2 --implementation x --steps 100000000 "
      "--steps-per-iteration 1 --study t --out " +
      dir / "conv " + dir / "m.csv");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--steps 100000000 / --steps-per-iteration 1 is 100000000 iterations per "
                       "agent, more than the 1000000 iteration rows a conversion may write"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir / "conv"));
}

}  // namespace
}  // namespace codelevel::harness
