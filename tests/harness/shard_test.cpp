// --shard K/N: every run in exactly one shard, balanced, and bad specs rejected.
#include <gtest/gtest.h>

#include <map>

#include "common/error.h"
#include "harness/shard.h"
#include "results/study.h"

namespace codelevel::harness {

using namespace results;
namespace {

TEST(Shard, PartitionCoversEveryRunExactlyOnce) {
  const auto plan = plan_study(load_study("table2"));
  for (int n : {1, 2, 3, 4, 7, 64, 960}) {
    std::map<std::string, int> seen;
    std::size_t largest = 0, smallest = plan.size();
    for (int k = 1; k <= n; ++k) {
      const auto part =
          select_shard(plan, parse_shard(std::to_string(k) + "/" + std::to_string(n)));
      largest = std::max(largest, part.size());
      smallest = std::min(smallest, part.size());
      for (const auto& r : part) ++seen[r.run_id];
    }
    EXPECT_EQ(seen.size(), plan.size()) << n;
    for (const auto& [id, count] : seen) EXPECT_EQ(count, 1) << id;
    EXPECT_LE(largest - smallest, 1u) << n;
  }
}

TEST(Shard, BadSpecsAreInputErrors) {
  for (const char* bad : {"", "1", "0/4", "5/4", "1/0", "a/b", "1/4/2", "-1/4", "1/ 4", "2/1"}) {
    EXPECT_THROW(parse_shard(bad), InputError) << bad;
  }
  EXPECT_EQ(parse_shard("4/4").index, 4);
  EXPECT_EQ(parse_shard("1/1").count, 1);
}

}  // namespace
}  // namespace codelevel::harness
