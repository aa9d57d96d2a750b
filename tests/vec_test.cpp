#include "splinepace/vec.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace splinepace;

TEST(Vec, Arithmetic) {
  const Vec3 a{{1, 2, 3}}, b{{-1, 0.5, 2}};
  EXPECT_EQ(a + b, (Vec3{{0, 2.5, 5}}));
  EXPECT_EQ(a - b, (Vec3{{2, 1.5, 1}}));
  EXPECT_EQ(a * 2.0, (Vec3{{2, 4, 6}}));
  EXPECT_EQ(2.0 * a, a * 2.0);
  EXPECT_EQ(a / 2.0, (Vec3{{0.5, 1, 1.5}}));
  EXPECT_EQ(-a, (Vec3{{-1, -2, -3}}));
  EXPECT_EQ(dot(a, b), -1 + 1 + 6.0);
  EXPECT_EQ(max_abs(b), 2.0);
}

TEST(Vec, NormsDoNotOverflowOrUnderflow) {
  EXPECT_EQ(norm(Vec2{{3, 4}}), 5.0);
  EXPECT_EQ(fast_norm(Vec2{{3, 4}}), 5.0);
  // Squares of 1e200 overflow and of 1e-200 underflow; both norms must not.
  EXPECT_DOUBLE_EQ(fast_norm(Vec2{{3e200, 4e200}}), 5e200);
  EXPECT_DOUBLE_EQ(fast_norm(Vec2{{3e-200, 4e-200}}), 5e-200);
  EXPECT_DOUBLE_EQ(norm(Vec3{{2e300, 3e300, 6e300}}), 7e300);
  EXPECT_EQ(fast_norm(Vec3{}), 0.0);
  EXPECT_TRUE(all_finite(Vec2{{1, 2}}));
  EXPECT_FALSE(all_finite(Vec2{{1, NAN}}));
}
