// Echoed text cannot forge lines or drive the terminal (issue 31, common/printable.h): an error
// that echoes a value with a newline or an escape sequence prints it escaped on one line;
// report.md and report.html escape a stored description's control characters, and a failure
// reason stays on its line.
#include <gtest/gtest.h>

#include <string>

#include "../harness/harness_test_util.h"
#include "results/sqlite.h"

namespace codelevel::harness {
namespace {

using testing::codelevel;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

TEST(PrintableOutput, AnErrorEchoingControlCharactersIsOneEscapedLine) {
  const auto r = codelevel("train --algo \"$(printf 'ppo\\n\\033[2Jforged')\" --env Hopper-v2");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("'ppo\\n\\x1b[2Jforged'"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << r.out;
}

TEST(PrintableOutput, ReportsEscapeStoredControlCharacters) {
  TempDir dir;
  std::string study = testing::tiny_study("p", 2, 768, "\"ppo\"");
  study.replace(study.find("tiny test study"), 15, "tiny \\u001b[31mred\\u001b[0m study");
  write_file(dir / "p.toml", study);
  ASSERT_EQ(codelevel("sweep --study " + dir / "p.toml" + " --store " + dir / "r.db -q").status, 0);
  {
    results::Db db(dir / "r.db", SQLITE_OPEN_READWRITE);
    db.exec(
        "UPDATE runs SET status = 'failed', failure_reason = 'diverged\n- forged line \x1b[2J' "
        "WHERE run_id = (SELECT min(run_id) FROM runs)");
  }
  const auto r = codelevel("report --store " + dir / "r.db" + " --study " + dir / "p.toml" +
                           " --no-figures --format md,html --out " + dir / "rep");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"rep/report.md", "rep/report.html"}) {
    const std::string text = read_file(dir / f);
    EXPECT_EQ(text.find('\x1b'), std::string::npos) << f;
    EXPECT_NE(text.find("\\x1b[31mred\\x1b[0m"), std::string::npos) << f;
  }
  // The failed runs' reasons are listed in report.md, each on its line.
  EXPECT_NE(read_file(dir / "rep/report.md").find("(diverged\\n- forged line \\x1b[2J)\n"),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel::harness
