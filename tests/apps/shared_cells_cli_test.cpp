// `codelevel sweep --print-plan` marks the runs a second study reuses from the first (runs shared
// by cells: tests/harness/shared_cells_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "../harness/harness_test_util.h"

namespace codelevel::harness {
namespace {

using testing::TempDir;

TEST(SharedCells, PrintPlanMarksReusedRuns) {
  TempDir dir;
  testing::write_file(dir / "first.toml", testing::tiny_study("first", 1, 512, "\"ppo\""));
  testing::write_file(dir / "second.toml",
                      testing::tiny_study("second", 1, 512, "\"ppo\", \"ppo-m\""));
  ASSERT_EQ(
      testing::codelevel("sweep --study " + dir / "first.toml" + " --store " + dir / "s.db" + " -q")
          .status,
      0);
  const auto r = testing::codelevel("sweep --study " + dir / "second.toml" + " --store " +
                                    dir / "s.db" + " -q --print-plan");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("plan ppo/Hopper-v2 #0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(finished: reused from study first)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("plan ppo-m/Hopper-v2 #0 seed"), r.out.find("plan ppo-m/Hopper-v2 #0"));
  const auto line = r.out.substr(r.out.find("plan ppo-m/Hopper-v2 #0"));
  EXPECT_EQ(line.substr(0, line.find('\n')).find("reused"), std::string::npos) << line;
  EXPECT_NE(r.out.find("1 trained now, 1 already finished"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace codelevel::harness
