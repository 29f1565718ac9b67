// The printed algorithm names of report/text_format.h: the paper's spelling for the five
// presets (common/algorithm_id.h), any other id unchanged.
#include <gtest/gtest.h>

#include "report/text_format.h"

namespace codelevel::report {
namespace {

TEST(TextFormat, AlgorithmNamesAsThePaperPrintsThem) {
  EXPECT_EQ(algo_display_name("ppo"), "PPO");
  EXPECT_EQ(algo_display_name("ppo-m"), "PPO-M");
  EXPECT_EQ(algo_display_name("ppo-noclip"), "PPO-NoClip");
  EXPECT_EQ(algo_display_name("trpo"), "TRPO");
  EXPECT_EQ(algo_display_name("trpo-plus"), "TRPO+");
}

TEST(TextFormat, AStudyDescriptionEndsAsASentence) {
  EXPECT_EQ(as_sentence("Humanoid-v2 first"), "Humanoid-v2 first.");
  EXPECT_EQ(as_sentence("Done."), "Done.");
  EXPECT_EQ(as_sentence("Why?"), "Why?");
  EXPECT_EQ(as_sentence(""), "");
}

TEST(TextFormat, OtherAlgorithmIdsAreShownAsGiven) {
  EXPECT_EQ(algo_display_name("sb3-ppo"), "sb3-ppo");
  EXPECT_EQ(algo_display_name("PPO"), "PPO");
  EXPECT_EQ(algo_display_name(""), "");
}

}  // namespace
}  // namespace codelevel::report
