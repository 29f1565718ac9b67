#include "stats/scores.h"

#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"

namespace codelevel::stats {
namespace {

TEST(Scores, NamesRoundTrip) {
  for (Score s : {Score::final5, Score::max, Score::last100}) {
    EXPECT_EQ(parse_score(score_name(s)), s);
  }
  EXPECT_EQ(score_name(Score::final5), "final5");
  EXPECT_EQ(score_name(Score::max), "max");
  EXPECT_EQ(score_name(Score::last100), "last100");
}

TEST(Scores, UnknownNameThrowsNamingIt) {
  try {
    parse_score("best");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'best'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_score("Final5"), InputError);  // ids are case-sensitive
}

TEST(Scores, Final5IsMeanOfLastFive) {
  const std::vector<double> it = {100, 1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(score_final5(it), 3.0);
  const std::vector<double> short_run = {10, 20};
  EXPECT_DOUBLE_EQ(score_final5(short_run), 15.0);
}

TEST(Scores, Final5SkipsSentinelInsideWindowOnly) {
  // Window = last 5 = {-1, 6, -1, 8, 10}; skipping the sentinels averages {6, 8, 10} = 8 (the
  // earlier 1000 stays outside the window).
  const std::vector<double> it = {1000, -1, 6, -1, 8, 10};
  EXPECT_DOUBLE_EQ(score_final5(it), 8.0);
  // Released-code behaviour: (-1 + 6 - 1 + 8 + 10) / 5 = 4.4.
  EXPECT_DOUBLE_EQ(score_final5(it, Sentinel::include), 4.4);
  const std::vector<double> none = {5, -1, -1, -1, -1, -1};
  EXPECT_TRUE(std::isnan(score_final5(none)));
  EXPECT_TRUE(std::isnan(score_final5(std::vector<double>{})));
}

TEST(Scores, MaxSkipsSentinel) {
  const std::vector<double> it = {-1, -3, -2, -1};
  EXPECT_DOUBLE_EQ(score_max(it), -2.0);  // a real negative mean return stays
  EXPECT_DOUBLE_EQ(score_max(it, Sentinel::include), -1.0);
  EXPECT_TRUE(std::isnan(score_max(std::vector<double>{-1, -1})));
  EXPECT_DOUBLE_EQ(score_max(std::vector<double>{3, 9, 4}), 9.0);
}

TEST(Scores, Last100UsesLastHundredEpisodes) {
  std::vector<double> ep(150);
  std::iota(ep.begin(), ep.end(), 1.0);  // 1..150; last 100 = 51..150, mean 100.5
  EXPECT_DOUBLE_EQ(score_last100(ep), 100.5);
  const std::vector<double> few = {2, 4, 9};
  EXPECT_DOUBLE_EQ(score_last100(few), 5.0);
  EXPECT_TRUE(std::isnan(score_last100(std::vector<double>{})));
}

TEST(Scores, ComputeScoreDispatches) {
  const std::vector<double> it = {1, 2, 3, 4, 5, 60};
  const std::vector<double> ep = {7, 9};
  const AgentCurve c{it, ep};
  EXPECT_DOUBLE_EQ(compute_score(Score::final5, c), 14.8);
  EXPECT_DOUBLE_EQ(compute_score(Score::max, c), 60.0);
  EXPECT_DOUBLE_EQ(compute_score(Score::last100, c), 8.0);
}

}  // namespace
}  // namespace codelevel::stats
