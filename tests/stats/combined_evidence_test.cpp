#include "stats/combined_evidence.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"

namespace codelevel::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 1 - Phi(2) and Phi(2), from the complementary error function.
TEST(OneSidedP, NormalTailsOfTwoStandardErrors) {
  EXPECT_NEAR(one_sided_p(2.0, 1.0, kInf, true), 0.02275013194817921, 1e-13);
  EXPECT_NEAR(one_sided_p(2.0, 1.0, kInf, false), 0.9772498680518208, 1e-13);
  EXPECT_NEAR(one_sided_p(-4.0, 2.0, kInf, false), 0.02275013194817921, 1e-13);
}

// t_{0.975, 10} = 2.228138851986: a one-sided p of 0.025 at 10 df.
TEST(OneSidedP, StudentTailAtTenDegreesOfFreedom) {
  EXPECT_NEAR(one_sided_p(2.228138851986 * 3.0, 3.0, 10.0, true), 0.025, 1e-11);
  EXPECT_NEAR(one_sided_p(2.228138851986 * 3.0, 3.0, 10.0, false), 0.975, 1e-11);
}

TEST(OneSidedP, ZeroStandardErrorIsCertain) {
  EXPECT_EQ(one_sided_p(1.0, 0.0, 5.0, true), 0.0);
  EXPECT_EQ(one_sided_p(1.0, 0.0, 5.0, false), 1.0);
  EXPECT_EQ(one_sided_p(0.0, 0.0, 5.0, true), 1.0);
}

TEST(OneSidedP, RejectsInvalidInputs) {
  EXPECT_THROW(one_sided_p(std::nan(""), 1.0, 5.0, true), InputError);
  EXPECT_THROW(one_sided_p(1.0, -1.0, 5.0, true), InputError);
  EXPECT_THROW(one_sided_p(1.0, 1.0, 0.0, true), InputError);
}

// Two p = 0.05: Z = 2 * 1.6448536 / sqrt(2) = 2.3261743, combined p = 0.0100046.
TEST(Stouffer, TwoEqualPValues) {
  const std::vector<double> p = {0.05, 0.05};
  const StoufferResult r = stouffer(p);
  EXPECT_EQ(r.k, 2);
  EXPECT_NEAR(r.z, 2.3261743073533476, 1e-9);
  EXPECT_NEAR(r.p, 0.01000462685805903, 1e-11);
}

// p = 0.1, 0.2, 0.7: z = 1.2815516, 0.8416212, -0.5244005; Z = 1.5987723 / sqrt(3) = 0.9230516.
TEST(Stouffer, MixedDirections) {
  const std::vector<double> p = {0.1, 0.2, 0.7};
  const StoufferResult r = stouffer(p);
  EXPECT_NEAR(r.z, 0.9230516099314235, 1e-9);
  EXPECT_NEAR(r.p, 0.17799015519468697, 1e-10);
}

TEST(Stouffer, NullPValuesCombineToOneHalf) {
  const std::vector<double> p = {0.5, 0.5, 0.5, 0.5};
  const StoufferResult r = stouffer(p);
  EXPECT_NEAR(r.z, 0.0, 1e-15);
  EXPECT_NEAR(r.p, 0.5, 1e-15);
}

TEST(Stouffer, ACertainCellDecides) {
  const std::vector<double> zero = {0.0, 0.3};
  EXPECT_EQ(stouffer(zero).p, 0.0);
  EXPECT_EQ(stouffer(zero).z, kInf);
  const std::vector<double> one = {1.0, 0.3};
  EXPECT_EQ(stouffer(one).p, 1.0);
}

TEST(Stouffer, RejectsInvalidInputs) {
  EXPECT_THROW(stouffer(std::vector<double>{}), InputError);
  EXPECT_THROW(stouffer(std::vector<double>{0.2, 1.2}), InputError);
  EXPECT_THROW(stouffer(std::vector<double>{std::nan("")}), InputError);
  EXPECT_THROW(stouffer(std::vector<double>{0.0, 1.0}), InputError);
}

}  // namespace
}  // namespace codelevel::stats
