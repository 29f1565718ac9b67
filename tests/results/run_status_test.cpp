// results/run_status.h against the store: its texts are exactly the values schema.sql's CHECK
// constraint allows, in the same order; unknown text is an InputError naming it.
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "results/run_status.h"
#include "results/store_schema.h"

namespace codelevel::results {
namespace {

TEST(RunStatus, TextsAreTheSchemaCheckValues) {
  const std::string schema = store_schema_sql();
  std::smatch m;
  ASSERT_TRUE(std::regex_search(schema, m, std::regex(R"(CHECK \(status IN \(([^)]*)\)\))")));
  std::vector<std::string> allowed;
  const std::string list = m[1];
  const std::regex quoted("'([a-z]+)'");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), quoted);
       it != std::sregex_iterator(); ++it) {
    allowed.push_back((*it)[1]);
  }
  std::vector<std::string> ours;
  for (RunStatus s : kAllRunStatuses) ours.emplace_back(run_status_text(s));
  EXPECT_EQ(ours, allowed);
  EXPECT_EQ(ours, (std::vector<std::string>{"pending", "running", "finished", "failed"}));
}

TEST(RunStatus, ParseRoundTripsAndOnlyFinishedAndFailedAreTerminal) {
  for (RunStatus s : kAllRunStatuses) EXPECT_EQ(parse_run_status(run_status_text(s)), s);
  EXPECT_TRUE(is_status("failed", RunStatus::kFailed));
  EXPECT_FALSE(is_status("failed", RunStatus::kFinished));
  EXPECT_FALSE(is_terminal(RunStatus::kPending));
  EXPECT_FALSE(is_terminal(RunStatus::kRunning));
  EXPECT_TRUE(is_terminal(RunStatus::kFinished));
  EXPECT_TRUE(is_terminal("failed"));
  EXPECT_FALSE(is_terminal("running"));
  EXPECT_FALSE(is_terminal("Finished"));  // stored text is lower case
}

TEST(RunStatus, UnknownTextIsAnInputErrorNamingIt) {
  EXPECT_EQ(find_run_status("done"), std::nullopt);
  try {
    parse_run_status("done");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown run status 'done' (known: pending, running, finished, failed)");
  }
}

}  // namespace
}  // namespace codelevel::results
