#include "splinepace/rules.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "splinepace/error.hpp"
#include "test_support.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

TEST(Rules, UniformPositionsAreTheIndex) {
  const auto u = uniform_positions(5);
  EXPECT_EQ(u, (std::vector<double>{0, 1, 2, 3, 4}));
  EXPECT_THROW(uniform_positions(1), Error);
  EXPECT_THROW(uniform_positions(max_sample_count + 1), Error);
}

TEST(Rules, LinearMapSendsEndsToTheCurveEnds) {
  const std::vector<double> u{3, 4, 4, 7};
  const auto L = map_to_targets(u, 10.0);
  EXPECT_EQ(L.front(), 0.0);
  EXPECT_EQ(L.back(), 10.0);
  EXPECT_DOUBLE_EQ(L[1], 2.5);
  EXPECT_DOUBLE_EQ(L[2], 2.5);
}

TEST(Rules, UniformTargetIsExactAtTheEnd) {
  EXPECT_EQ(uniform_target(1, 7, 3.3), 0.0);
  EXPECT_EQ(uniform_target(7, 7, 3.3), 3.3);
}

TEST(Rules, LinearMapSurvivesHugeValues) {
  const std::vector<double> u{-1.5e308, 0, 1.5e308};
  const auto L = map_to_targets(u, 2.0);
  EXPECT_DOUBLE_EQ(L[1], 1.0);
  EXPECT_EQ(L[2], 2.0);
}

TEST(Rules, LinearMapRejectsBadPositions) {
  EXPECT_THAT([] { map_to_targets(std::vector<double>{0, 2, 1}, 1.0); },
              ThrowsMessage<Error>(HasSubstr("relative position 3 decreases")));
  EXPECT_THAT([] { map_to_targets(std::vector<double>{1, 1, 1}, 1.0); },
              ThrowsMessage<Error>(HasSubstr("all relative positions are equal")));
  EXPECT_THAT([] { map_to_targets(std::vector<double>{0, NAN, 1}, 1.0); },
              ThrowsMessage<Error>(HasSubstr("relative position 2 is not finite")));
  EXPECT_THAT([] { map_to_targets(std::vector<double>{0, 2, 1}, 1.0); },
              test::throws_error_at(ErrorCode::bad_rule_input, 2));
}

TEST(Rules, IncrementsAccumulateFromZero) {
  // Fig. 6: d_i = |cos(pi i / 21)|, i = 1..42, gives 43 positions.
  std::vector<double> d;
  for (int i = 1; i <= 42; ++i) d.push_back(std::fabs(std::cos(M_PI * i / 21.0)));
  const auto u = increments_positions(d);
  ASSERT_EQ(u.size(), 43u);
  EXPECT_EQ(u[0], 0.0);
  // Each u is the exact sum rounded once (compensated), so a difference of neighbours is
  // within one ulp of u_k of the increment.
  for (std::size_t k = 1; k < u.size(); ++k)
    EXPECT_NEAR(u[k] - u[k - 1], d[k - 1], 2.2e-16 * u[k]);
}

TEST(Rules, IncrementSumIsCompensated) {
  // 10^6 increments of 0.1: a plain running sum drifts by ~1e-6 relative; the compensated
  // one stays within a few ulps of the exact 10^5.
  const std::vector<double> d(1000000, 0.1);
  const auto u = increments_positions(d);
  EXPECT_NEAR(u.back(), 100000.0, 1e-9);
}

TEST(Rules, IncrementsRejectBadValues) {
  EXPECT_THAT([] { increments_positions(std::vector<double>{1, -0.5, 1}); },
              ThrowsMessage<Error>(HasSubstr("increment 2 is negative")));
  EXPECT_THAT([] { increments_positions(std::vector<double>{1, INFINITY}); },
              ThrowsMessage<Error>(HasSubstr("increment 2 is not finite")));
  EXPECT_THAT([] { increments_positions(std::vector<double>{1e308, 1e308}); },
              ThrowsMessage<Error>(HasSubstr("overflow at increment 2")));
  EXPECT_THROW(increments_positions(std::vector<double>{}), Error);
  EXPECT_THAT([] { increments_positions(std::vector<double>{1, 2, NAN}); },
              test::throws_error_at(ErrorCode::bad_rule_input, 2));
  // All zero: valid increments, but the motion covers no distance.
  EXPECT_THROW(map_to_targets(increments_positions(std::vector<double>{0, 0}), 1.0), Error);
}

TEST(Rules, LinearMapSurvivesSubnormalSpans) {
  const std::vector<double> u{0, 5e-324, 1e-323};
  const auto L = map_to_targets(u, 2.0);
  EXPECT_EQ(L[1], 1.0);
  EXPECT_EQ(L[2], 2.0);
}
