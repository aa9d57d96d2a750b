#include "splinepace/rules.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "splinepace/error.hpp"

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
  try {
    map_to_targets(std::vector<double>{0, 2, 1}, 1.0);
  } catch (const Error& e) {
    EXPECT_EQ(e.item(), 2u);
    EXPECT_EQ(e.code(), ErrorCode::bad_rule_input);
  }
}
