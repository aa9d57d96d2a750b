#include "splinepace/measures.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "splinepace/arc_length.hpp"
#include "test_support.hpp"

using namespace splinepace;

TEST(Measures, FigureEightPolylineLength) {
  FitOptions<2> o;
  o.extra = ExtraPoint::last;
  const auto s = fit_cubic_spline<2>(test::figure8(), o);
  // paper-notes.md §3: polyline with m1 = 9 is 609.3852.
  EXPECT_NEAR(method1_length(s, 9), 609.3852, 5e-5);
  const auto poly = method1_polyline(s, 9);
  EXPECT_EQ(poly.size(), 18u * 10u + 1u);
  // The polyline is inscribed: shorter than the curve, converging to it as m1 grows.
  const double exact = ArcLengthTable<2>(s).path_length();
  EXPECT_LT(method1_length(s, 9), exact);
  EXPECT_LT(exact - method1_length(s, 99), (exact - method1_length(s, 9)) / 50);
}

TEST(Measures, CurvatureOfACircleIsOneOverR) {
  // The spline's second derivative is second-order accurate: on a circle the curvature
  // error at mid-segment is about kappa^3 h^2 / 24 (h the chord). Allow twice that, and
  // check the order by doubling the points.
  const double R = 2.0, pi = std::acos(-1.0), kappa = 1 / R;
  double prev = 0;
  for (int n : {64, 128}) {
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) pts.push_back({{R * std::cos(2 * pi * i / n), R * std::sin(2 * pi * i / n)}});
    FitOptions<2> o;
    o.end = EndCondition::periodic;
    const auto s = fit_cubic_spline<2>(pts, o);
    const double h = s.segments()[0].h, tol = kappa * kappa * kappa * h * h / 12;
    double worst = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); i += 7) {
      const SegmentParam mid{i, s.segments()[i].h / 2};
      EXPECT_NEAR(curvature(s, mid), kappa, tol);
      EXPECT_NEAR(signed_curvature(s, mid), kappa, tol);
      // Chord length makes |P'| ~ 1 (to O(h^2)), so eq. (5)'s K approximates |kappa| there.
      EXPECT_NEAR(practical_curvature(s, mid), kappa, 4 * tol);
      worst = std::max(worst, std::fabs(curvature(s, mid) - kappa));
    }
    if (prev > 0) {
      EXPECT_NEAR(prev / worst, 4.0, 0.5);  // second order
    }
    prev = worst;
  }
}
