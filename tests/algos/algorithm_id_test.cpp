// common/algorithm_id.h against algos' canonical preset list: the same ids in the same order,
// the paper's printed names, and an unknown id as an InputError naming it.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "algos/train_config.h"
#include "common/algorithm_id.h"
#include "common/error.h"

namespace codelevel {
namespace {

TEST(AlgorithmId, IdsAreExactlyThePresetNames) {
  std::vector<std::string> ids;
  for (AlgorithmId a : kAllAlgorithms) ids.push_back(algorithm_id_text(a));
  EXPECT_EQ(ids, preset_names());
}

TEST(AlgorithmId, TableOneIsTheFourPaperColumns) {
  std::vector<std::string> ids;
  for (AlgorithmId a : kTableOneAlgorithms) ids.push_back(algorithm_id_text(a));
  EXPECT_EQ(ids, (std::vector<std::string>{"ppo", "ppo-m", "trpo", "trpo-plus"}));
}

TEST(AlgorithmId, DisplayNamesAsThePaperPrintsThem) {
  EXPECT_EQ(algorithm_display_name(AlgorithmId::kPpo), "PPO");
  EXPECT_EQ(algorithm_display_name(AlgorithmId::kPpoM), "PPO-M");
  EXPECT_EQ(algorithm_display_name(AlgorithmId::kPpoNoClip), "PPO-NoClip");
  EXPECT_EQ(algorithm_display_name(AlgorithmId::kTrpo), "TRPO");
  EXPECT_EQ(algorithm_display_name(AlgorithmId::kTrpoPlus), "TRPO+");
}

TEST(AlgorithmId, ParseRoundTripsEveryId) {
  for (AlgorithmId a : kAllAlgorithms) {
    EXPECT_EQ(parse_algorithm_id(algorithm_id_string(a)), a);
    EXPECT_EQ(find_algorithm_id(algorithm_id_string(a)), a);
  }
  EXPECT_EQ(parse_algorithm_id("trpo-plus"), AlgorithmId::kTrpoPlus);
}

TEST(AlgorithmId, UnknownIdIsAnInputErrorNamingIt) {
  EXPECT_EQ(find_algorithm_id("PPO"), std::nullopt);
  EXPECT_EQ(find_algorithm_id(""), std::nullopt);
  try {
    parse_algorithm_id("ppo-x");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown algorithm 'ppo-x' (known: ppo, ppo-m, ppo-noclip, trpo, trpo-plus)");
  }
}

}  // namespace
}  // namespace codelevel
