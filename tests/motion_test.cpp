#include "splinepace/motion.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "splinepace/error.hpp"
#include "splinepace/measures.hpp"
#include "reference.hpp"
#include "test_support.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

namespace {

CubicSpline<2> figure8_spline() {
  FitOptions<2> o;
  o.extra = ExtraPoint::last;
  return fit_cubic_spline<2>(test::figure8(), o);
}

using Real = long double;

/// The time from P_1 to global parameter tau for speed v: integral of |P'| / v dtau, segment by segment.
Real time_to(const CubicSpline<2>& spline, const ArcLengthTable<2>& table, const SpeedFunction<2>& v, double tau) {
  Real sum = 0;
  const SegmentParam end = spline.locate(tau);
  for (std::size_t i = 0; i <= end.segment; ++i) {
    const Segment<2>& seg = spline.segments()[i];
    const auto f = [&](Real t) {
      const double td = static_cast<double>(t);
      return static_cast<Real>(norm(seg.first_derivative(td))) /
             static_cast<Real>(v(path_point(table, SegmentParam{i, td})));
    };
    const Real b = i == end.segment ? static_cast<Real>(end.t) : static_cast<Real>(seg.h);
    sum += reference::integrate(f, 0, b, 1e-13L);
  }
  return sum;
}

}  // namespace

TEST(Motion, AccelFromRestIsQuadratic) {
  const Motion m = accel_motion(11);
  for (std::size_t k = 0; k < 11; ++k) {
    const double th = static_cast<double>(k) / 10.0;
    EXPECT_NEAR(m.fraction[k], th * th, 1e-15);
    EXPECT_NEAR(m.rate[k], 2 * th, 1e-15);
    EXPECT_EQ(m.rate2[k], 2.0);
  }
  const Motion n = accel_motion(5, 2.0, 2.0);  // constant speed
  EXPECT_NEAR(n.fraction[2], 0.5, 1e-15);
  EXPECT_THROW(accel_motion(5, 0.0, 0.0), Error);
  EXPECT_THROW(accel_motion(5, -1.0, 1.0), Error);
  EXPECT_THROW(accel_motion(5, NAN, 1.0), Error);
  EXPECT_TRUE(m.forward_over_path());
}

TEST(Motion, EaseIsTheCssCurveAtEachSample) {
  const Easing e = Easing::parse("ease-in-out");
  const Motion m = ease_motion(21, e);
  for (std::size_t k = 0; k < 21; ++k) EXPECT_EQ(m.fraction[k], e(static_cast<double>(k) / 20.0));
  const Motion back = ease_motion(21, Easing::parse("cubic-bezier(0.5, -0.6, 0.5, 1.6)"));
  EXPECT_FALSE(back.forward_over_path());
}

TEST(Motion, PositionsFromAnyCallable) {
  const auto u = positions_from(5, [](double th) { return std::sin(th); });
  EXPECT_EQ(u[4], std::sin(1.0));
  const Motion m = motion_from_positions(u);
  EXPECT_EQ(m.fraction.front(), 0.0);
  EXPECT_EQ(m.fraction.back(), 1.0);
  EXPECT_FALSE(m.has_rates());
}

TEST(Motion, SpeedRuleSharesTimeEqually) {
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  const SpeedFunction<2> v = [](const PathPoint<2>& p) { return 1.0 / (1.0 + 10.0 * p.kappa) + 0.5 * p.s_fraction; };
  const std::size_t m = 25;
  const Motion mo = speed_motion(table, m, v);
  ASSERT_EQ(mo.size(), m);
  EXPECT_EQ(mo.fraction.front(), 0.0);
  EXPECT_EQ(mo.fraction.back(), 1.0);
  std::vector<Real> t(m);
  for (std::size_t k = 0; k < m; ++k) {
    const SegmentParam at = table.param_at(mo.fraction[k] * table.path_length());
    t[k] = time_to(spline, table, v, spline.knots()[at.segment] + at.t);
  }
  // Equal time between samples, measured by the independent quadrature: 1e-10 relative.
  const Real step = t.back() / (m - 1);
  for (std::size_t k = 1; k < m; ++k) EXPECT_NEAR(static_cast<double>((t[k] - t[k - 1]) / step), 1.0, 1e-10) << k;
  // ds/dtheta = v T (T the total time) at every sample.
  for (std::size_t k = 0; k < m; ++k) {
    const SegmentParam at = table.param_at(mo.fraction[k] * table.path_length());
    EXPECT_NEAR(mo.rate[k] * table.path_length(), v(path_point(table, at)) * static_cast<double>(t.back()),
                1e-9 * mo.rate[k] * table.path_length());
  }
}

TEST(Motion, SpeedRuleNamesWhereTheSpeedGoesBad) {
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  EXPECT_THAT([&] { speed_motion<2>(table, 5, [](const PathPoint<2>& p) { return 0.5 - p.s_fraction; }); },
              ThrowsMessage<Error>(HasSubstr(" at arc length 307.6")));
  EXPECT_THAT([&] { speed_motion<2>(table, 5, [](const PathPoint<2>&) { return NAN; }); },
              ThrowsMessage<Error>(HasSubstr("the speed is NaN at arc length 0")));
}
