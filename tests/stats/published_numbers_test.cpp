// Other implementations' published numbers (stats/published_numbers.h): the shipped file as
// written, and a one-line InputError naming the file, the key and its line for every bad entry.
#include "stats/published_numbers.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"

namespace codelevel::stats {
namespace {

// Writes `text` to a fresh file in the temp directory and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "codelevel_published_tests";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The message of the InputError that loading `text` raises ("" if none).
std::string error_of(const std::string& name, const std::string& text) {
  try {
    load_published_sources(write_temp(name, text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kSource = R"([[source]]
id = "x"
implementation = "X PPO"
citation = "somewhere"
env_version = "v4"
seeds = 3
steps = 1000000
score = "last100"
metric = "last 100 episodes"
[source.results.ppo]
Hopper-v2 = { mean = 2000, sd = 300 }
)";

TEST(PublishedNumbers, TheShippedFileAsWritten) {
  const std::vector<PublishedSource> s = load_published_sources();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].id, "openrlbenchmark-cleanrl-ppo");
  EXPECT_EQ(s[0].score, Score::last100);
  EXPECT_EQ(s[0].seeds, 3);
  EXPECT_DOUBLE_EQ(s[0].results.at("ppo").at("Walker2d-v2").mean, 3312.32);
  EXPECT_DOUBLE_EQ(s[0].results.at("ppo").at("Walker2d-v2").sd, 429.87);
  EXPECT_EQ(s[3].id, "tianshou-ppo-trpo-v3");
  EXPECT_EQ(s[3].score, Score::max);
  EXPECT_EQ(s[3].env_version, "v3");
  EXPECT_EQ(s[3].seeds, 10);
  EXPECT_EQ(s[3].steps, 1000000);
  EXPECT_DOUBLE_EQ(s[3].results.at("trpo").at("Walker2d-v2").mean, 3827);
  EXPECT_DOUBLE_EQ(s[3].results.at("trpo").at("Humanoid-v2").sd, 126);
}

TEST(PublishedNumbers, ReadsASourceAndNamesEveryBadEntry) {
  const std::vector<PublishedSource> s = load_published_sources(write_temp("ok.toml", kSource));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].implementation, "X PPO");
  EXPECT_DOUBLE_EQ(s[0].results.at("ppo").at("Hopper-v2").sd, 300);

  const std::string base(kSource);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = base;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::pair<std::string, std::string> cases[] = {
      {with("citation = \"somewhere\"\n", ""), "missing key 'source x.citation'"},
      {with("seeds = 3", "seeds = 0"), "'source x.seeds' is not a positive integer (line 6)"},
      {with("steps = 1000000", "steps = 1.5"), "'source x.steps' is not a positive integer"},
      {with("score = \"last100\"", "score = \"best\""),
       "'source x.score': unknown score 'best' (expected final5, max or last100) (line 8)"},
      {with("sd = 300", "sd = -1"), "'source x.results.ppo.Hopper-v2.sd' is negative (line 11)"},
      {with("mean = 2000", "mean = \"high\""),
       "'source x.results.ppo.Hopper-v2.mean' is not a number"},
      {with("[source.results.ppo]\nHopper-v2 = { mean = 2000, sd = 300 }\n", "results = {}\n"),
       "'source x.results' is empty"},
      {base + base, "duplicate source id 'x'"},
      {"source = 3\n", "'source' is not an array of tables ([[source]])"},
      {"id = \"x\"\n", "missing key 'source'"},
  };
  int i = 0;
  for (const auto& [text, want] : cases) {
    const std::string name = "bad" + std::to_string(i++) + ".toml";
    const std::string e = error_of(name, text);
    EXPECT_NE(e.find("published numbers file "), std::string::npos) << text << " -> " << e;
    EXPECT_NE(e.find(name), std::string::npos) << e;
    EXPECT_NE(e.find(want), std::string::npos) << text << " -> " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  EXPECT_NE(error_of("malformed.toml", "[[source]\n").find("malformed TOML at line 1"),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel::stats
