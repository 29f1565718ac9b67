// Results as text keep every bit: exact numbers survive a round trip through their text (extremes,
// subnormals, -0), and a quoted CSV field with commas and quotes parses and writes back (export,
// import and report through the command: tests/apps/results_exchange_cli_test.cpp).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "results/csv_text.h"

namespace codelevel::results {
namespace {

TEST(ResultsExchange, ValuesSurviveTextBitForBit) {
  for (double v : {0.1, -1.0, 2512.3456789012346, 1e-320, 1.7976931348623157e308, -0.0}) {
    double back = 0;
    ASSERT_TRUE(parse_exact_number(exact_number(v), back)) << v;
    EXPECT_EQ(std::memcmp(&v, &back, sizeof v), 0) << exact_number(v);
  }
  const CsvTable t = parse_csv("a,b\n\"x, \"\"y\"\"\",2\n\n", "t.csv");
  ASSERT_EQ(t.records.size(), 1u);
  EXPECT_EQ(t.records[0][0], "x, \"y\"");
  EXPECT_EQ(csv_record({"x, \"y\"", "2"}), "\"x, \"\"y\"\"\",2\n");
}

}  // namespace
}  // namespace codelevel::results
