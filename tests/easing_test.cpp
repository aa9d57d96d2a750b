#include "splinepace/easing.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "splinepace/error.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

namespace {

/// An independent cubic-bezier evaluation: bisection in long double on x(p) = theta.
double reference_bezier(double x1, double y1, double x2, double y2, double theta) {
  using R = long double;
  if (theta <= 0) return 0;  // the curve's fixed end points (a bisection only nears them)
  if (theta >= 1) return 1;
  const auto bez = [](R a, R b, R p) { return 3 * (1 - p) * (1 - p) * p * a + 3 * (1 - p) * p * p * b + p * p * p; };
  R lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const R mid = (lo + hi) / 2;
    (bez(x1, x2, mid) < theta ? lo : hi) = mid;
  }
  return static_cast<double>(bez(y1, y2, (lo + hi) / 2));
}

}  // namespace

TEST(Easing, KeywordsAreTheirCubicBeziers) {
  struct K {
    const char* name;
    double x1, y1, x2, y2;
  };
  for (const K k : {K{"ease", .25, .1, .25, 1}, K{"ease-in", .42, 0, 1, 1}, K{"ease-out", 0, 0, .58, 1},
                    K{"ease-in-out", .42, 0, .58, 1}, K{"EASE-IN", .42, 0, 1, 1}}) {
    const Easing e = Easing::parse(k.name);
    for (double th = 0; th <= 1.0; th += 1.0 / 64)
      EXPECT_NEAR(e(th), reference_bezier(k.x1, k.y1, k.x2, k.y2, th), 1e-12) << k.name << " " << th;
  }
  const Easing lin = Easing::parse("linear");
  EXPECT_EQ(lin(0.3), 0.3);
}

TEST(Easing, CubicBezierIsAccurateToRounding) {
  // Curves with moderate slopes: y to 1e-12 (the requirement), back easings included.
  for (const auto& c : {std::array<double, 4>{0.1, 0.7, 1.0, 0.1}, {0.5, -0.6, 0.5, 1.6}, {0.68, -0.55, 0.265, 1.55},
                        {0.0, 0.0, 1.0, 1.0}}) {
    const Easing e = Easing::cubic_bezier(c[0], c[1], c[2], c[3]);
    for (int i = 0; i <= 1000; ++i) {
      const double th = i / 1000.0;
      EXPECT_NEAR(e(th), reference_bezier(c[0], c[1], c[2], c[3], th), 1e-12) << th;
    }
    EXPECT_EQ(e(0.0), 0.0);
    EXPECT_EQ(e(1.0), 1.0);
  }
}

TEST(Easing, StepsFollowTheCssAlgorithm) {
  EXPECT_EQ(Easing::parse("steps(4)")(0.3), 0.25);
  EXPECT_EQ(Easing::parse("steps(4, jump-end)")(1.0), 1.0);
  EXPECT_EQ(Easing::parse("steps(4, end)")(0.99), 0.75);
  EXPECT_EQ(Easing::parse("steps(4, jump-start)")(0.3), 0.5);
  EXPECT_EQ(Easing::parse("steps(4, start)")(0.0), 0.25);
  EXPECT_EQ(Easing::parse("steps(5, jump-none)")(0.3), 0.25);  // floor(1.5) / 4
  EXPECT_EQ(Easing::parse("steps(5, jump-none)")(1.0), 1.0);
  EXPECT_EQ(Easing::parse("steps(3, jump-both)")(0.5), 0.5);   // (floor(1.5) + 1) / 4
  EXPECT_EQ(Easing::parse("steps(3, jump-both)")(0.0), 0.25);
  EXPECT_EQ(Easing::parse("step-start")(0.0), 1.0);
  EXPECT_EQ(Easing::parse("step-end")(0.5), 0.0);
  EXPECT_EQ(Easing::parse("steps(4)").slope(0.3), 0.0);
}

TEST(Easing, LinearFunctionCanonicalizesItsStops) {
  const Easing a = Easing::parse("linear(0, 0.25 75%, 1)");
  EXPECT_DOUBLE_EQ(a(0.5), 0.25 * 0.5 / 0.75);
  EXPECT_DOUBLE_EQ(a(0.875), 0.625);
  const Easing b = Easing::parse("linear(0, 0.5 25% 75%, 1)");  // two points, a flat stretch
  EXPECT_DOUBLE_EQ(b(0.5), 0.5);
  EXPECT_DOUBLE_EQ(b(0.125), 0.25);
  EXPECT_EQ(b.slope(0.5), 0.0);
  const Easing c = Easing::parse("linear(0, 1 50%, 0.5 20%, 1)");  // 20% is raised to 50%
  EXPECT_DOUBLE_EQ(c(0.75), 0.75);
  EXPECT_DOUBLE_EQ(c(0.25), 0.5);
  const Easing d = Easing::parse("linear(0, 0.1, 0.7, 1)");  // inputs spread evenly: 0, 1/3, 2/3, 1
  EXPECT_NEAR(d(1.0 / 3.0), 0.1, 1e-15);
  EXPECT_NEAR(d(0.5), 0.4, 1e-15);
  const Easing e = Easing::parse("linear(0, 50% 0.8, 1)");  // the percentage may come first
  EXPECT_DOUBLE_EQ(e(0.5), 0.8);
}

TEST(Easing, VerticalTangentInsideIsExactWhereTheSolveIs) {
  // cubic-bezier(1, 0, 0, 1): x' = 0 at p = 1/2, so y(x) has a vertical tangent at 0.5 and is
  // as accurate as its conditioning allows near it; at 0.5 itself the solve is exact.
  const Easing e = Easing::cubic_bezier(1, 0, 0, 1);
  EXPECT_EQ(e(0.5), 0.5);
  EXPECT_THROW(e.slope(0.5), Error);
  EXPECT_NEAR(e(0.25), reference_bezier(1, 0, 0, 1, 0.25), 1e-12);
}

TEST(Easing, SlopeIsTheDerivativeAndItsOneSidedLimit) {
  const Easing e = Easing::parse("ease-in-out");
  for (double th = 0.05; th < 1.0; th += 0.1) {
    const double h = 1e-6, fd = (e(th + h) - e(th - h)) / (2 * h);
    EXPECT_NEAR(e.slope(th), fd, 1e-8);
    const double fd2 = (e.slope(th + h) - e.slope(th - h)) / (2 * h);
    EXPECT_NEAR(e.slope_rate(th), fd2, 1e-5 * std::max(1.0, std::fabs(fd2)));
  }
  // ease-out starts with x' = y' = 0: the limit is y2/x2 = 1/0.58.
  EXPECT_NEAR(Easing::parse("ease-out").slope(0.0), 1.0 / 0.58, 1e-12);
  EXPECT_NEAR(Easing::parse("ease-in").slope(1.0), 1.0 / 0.58, 1e-12);  // by symmetry, 1/(1 - 0.42)
  // A vertical tangent with y' != 0: unbounded speed, an error rather than Inf.
  EXPECT_THAT([] { Easing::parse("cubic-bezier(0, 0.5, 1, 0.5)").slope(0.0); },
              ThrowsMessage<Error>(HasSubstr("vertical tangent")));
  EXPECT_TRUE(std::isfinite(Easing::parse("cubic-bezier(0, 0.5, 1, 0.5)").slope_rate(0.0)));
}

TEST(Easing, ParseErrorsNameThePosition) {
  EXPECT_THAT([] { Easing::parse("cubic-bezier(1.5, 0, 0, 1)"); }, ThrowsMessage<Error>(HasSubstr("x1 must be in [0, 1]")));
  EXPECT_THAT([] { Easing::parse("cubic-bezier(0.1, 0, 0.2)"); }, ThrowsMessage<Error>(HasSubstr("expected ','")));
  EXPECT_THAT([] { Easing::parse("steps(0)"); }, ThrowsMessage<Error>(HasSubstr("whole number >= 1")));
  EXPECT_THAT([] { Easing::parse("steps(1, jump-none)"); }, ThrowsMessage<Error>(HasSubstr("n >= 2")));
  EXPECT_THAT([] { Easing::parse("steps(2, sideways)"); }, ThrowsMessage<Error>(HasSubstr("or end at position 10")));
  EXPECT_THAT([] { Easing::parse("bounce"); }, ThrowsMessage<Error>(HasSubstr("unknown easing function 'bounce'")));
  EXPECT_THAT([] { Easing::parse("linear(0.5)"); }, ThrowsMessage<Error>(HasSubstr("at least two stops")));
  EXPECT_THAT([] { Easing::parse("ease ease"); }, ThrowsMessage<Error>(HasSubstr("unexpected text")));
  EXPECT_THAT([] { Easing::parse(""); }, ThrowsMessage<Error>(HasSubstr("expected an easing function name")));
  EXPECT_THAT([] { Easing::parse("linear(0, 1e999)"); }, ThrowsMessage<Error>(HasSubstr("easing")));
}
