// The check every bad-input test of the command makes: exit status 2 and one line naming the
// input.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "../harness/harness_test_util.h"

namespace codelevel::harness::testing {

// Expects exit status 2 and a one-line error containing `needle`.
inline void expect_input_error(const ProcResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

}  // namespace codelevel::harness::testing
