// `env replay --actions FILE.csv` keeps every data row: only a first line none of whose cells is a
// number is a header. A UTF-8 byte-order mark, a denormal (1e-320) or a typo on the first line no
// longer makes the first action row vanish (9 steps instead of 10, every action shifted by one).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "cli_run.h"

namespace {

using codelevel::testing::Result;
using codelevel::testing::run;

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

// Four small action rows after `first` (a row of three cells).
std::string actions(const std::string& first) {
  return first + "\n0.01,0.02,0.03\n-0.01,0,0.02\n0,0,0\n0.02,-0.02,0\n";
}

Result replay(const std::string& file) {
  return run("env replay --env Hopper-v2 --reset-noise 0 --actions " + file + " --out " +
             ::testing::TempDir() + "/replay_out.csv");
}

TEST(ReplayActions, FirstDataRowIsKept) {
  for (const auto& [name, first] :
       std::vector<std::pair<std::string, std::string>>{{"plain.csv", "0.1,0.2,0.3"},
                                                        {"bom.csv",
                                                         "\xEF\xBB\xBF"
                                                         "0.1,0.2,0.3"},
                                                        {"denormal.csv", "1e-320,0.2,0.3"},
                                                        {"crlf.csv", "0.1,0.2,0.3\r"}}) {
    const Result r = replay(temp_file(name, actions(first)));
    EXPECT_EQ(r.status, 0) << name << ": " << r.output;
    EXPECT_NE(r.output.find(": 5 steps"), std::string::npos) << name << ": " << r.output;
  }
  // The BOM file replays exactly as the plain one.
  replay(temp_file("plain.csv", actions("0.1,0.2,0.3")));
  std::ifstream a(::testing::TempDir() + "/replay_out.csv");
  const std::string plain((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  replay(temp_file("bom.csv", actions("\xEF\xBB\xBF"
                                      "0.1,0.2,0.3")));
  std::ifstream b(::testing::TempDir() + "/replay_out.csv");
  const std::string bom((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_EQ(bom, plain);
}

TEST(ReplayActions, HeaderIsSkippedAndATypoIsAnError) {
  const Result header = replay(temp_file("header.csv", "a0,a1,a2\n" + actions("0.1,0.2,0.3")));
  EXPECT_EQ(header.status, 0) << header.output;
  EXPECT_NE(header.output.find(": 5 steps"), std::string::npos) << header.output;
  const Result bom_header = replay(temp_file("bomh.csv",
                                             "\xEF\xBB\xBF"
                                             "a0,a1,a2\n" +
                                                 actions("0.1,0.2,0.3")));
  EXPECT_NE(bom_header.output.find(": 5 steps"), std::string::npos) << bom_header.output;
  const Result typo = replay(temp_file("typo.csv", actions("0.1,O.2,0.3")));
  EXPECT_EQ(typo.status, 2) << typo.output;
  EXPECT_NE(typo.output.find("typo.csv:1: non-numeric"), std::string::npos) << typo.output;
}

}  // namespace
