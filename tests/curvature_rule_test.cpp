#include "splinepace/curvature_rule.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "reference.hpp"
#include "splinepace/error.hpp"
#include "splinepace/measures.hpp"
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

/// Reference integral of K ds (or K dtau) from P_1 to (segment, t).
template <int D>
Real reference_integral(const CubicSpline<D>& spline, SegmentParam to, CurvatureMeasure measure, Real tol,
                        bool kappa = false) {
  Real sum = 0;
  for (std::size_t i = 0; i <= to.segment; ++i) {
    const Segment<D>& seg = spline.segments()[i];
    const auto f = [&](Real t) {
      Real k2 = 0, v2 = 0, dot = 0;
      for (int c = 0; c < D; ++c) {
        const Real d2 = 6 * static_cast<Real>(seg.a[3][c]) * t + 2 * static_cast<Real>(seg.a[2][c]);
        const Real d1 = (3 * static_cast<Real>(seg.a[3][c]) * t + 2 * static_cast<Real>(seg.a[2][c])) * t +
                        static_cast<Real>(seg.a[1][c]);
        k2 += d2 * d2;
        v2 += d1 * d1;
        dot += d1 * d2;
      }
      if (kappa) {  // |kappa| |P'| = sqrt(|P'|^2 |P''|^2 - (P'.P'')^2) / |P'|^2
        const Real cross = std::sqrt(std::max<Real>(0, v2 * k2 - dot * dot));
        return measure == CurvatureMeasure::length ? cross / v2 : cross / (v2 * std::sqrt(v2));
      }
      return measure == CurvatureMeasure::length ? std::sqrt(k2) * std::sqrt(v2) : std::sqrt(k2);
    };
    sum += reference::integrate(f, 0, i == to.segment ? static_cast<Real>(to.t) : static_cast<Real>(seg.h), tol);
  }
  return sum;
}

}  // namespace

TEST(CurvatureRule, ExactIntegralMatchesAnIndependentQuadrature) {
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  for (const CurvatureMeasure m : {CurvatureMeasure::length, CurvatureMeasure::parameter}) {
    CurvatureOptions o;
    o.measure = m;
    const PathIntegral<2> c = curvature_integral(table, o);
    const SegmentParam end{spline.path_segment_count() - 1, spline.segments()[spline.path_segment_count() - 1].h};
    const Real ref_total = reference_integral(spline, end, m, 1e-17L);
    // The library integrates to 1e-14 of the total; the reference to about 1e-17.
    EXPECT_NEAR(c.total(), static_cast<double>(ref_total), 1e-13 * c.total());
    for (const SegmentParam at : {SegmentParam{0, 5.0}, SegmentParam{7, 1.3}, SegmentParam{17, 30.0}})
      EXPECT_NEAR(c.value_at(at), static_cast<double>(reference_integral(spline, at, m, 1e-17L)), 1e-13 * c.total());
  }
}

TEST(CurvatureRule, ExactPositionsShareTheIntegralEqually) {
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  const PathIntegral<2> c = curvature_integral(table);
  const std::size_t m = 41;
  const std::vector<double> s = curvature_positions_exact(table, m);
  ASSERT_EQ(s.size(), m);
  EXPECT_EQ(s.front(), 0.0);
  EXPECT_EQ(s.back(), table.path_length());
  for (std::size_t k = 1; k < m; ++k) {
    EXPECT_GE(s[k], s[k - 1]);
    // Integral up to sample k, by the reference quadrature at the sample's parameter.
    const Real at = reference_integral(spline, table.param_at(s[k]), CurvatureMeasure::length, 1e-17L);
    // Each position is an inversion to rounding in t; 1e-12 of the total leaves room for the
    // 1e-13 quadrature agreement above and the arc-length round trip s -> tau.
    EXPECT_NEAR(static_cast<double>(at), c.total() * static_cast<double>(k) / static_cast<double>(m - 1),
                1e-12 * c.total())
        << "sample " << k + 1;
  }
}

TEST(CurvatureRule, InverseRoundTrips) {
  const auto pts = test::to_vecs<3>(reference::random_walk(30, 3, 5));
  const CubicSpline<3> spline = fit_cubic_spline<3>(pts);
  const ArcLengthTable<3> table(spline);
  const PathIntegral<3> c = curvature_integral(table);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> q(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double v = c.total() * q(rng);
    EXPECT_NEAR(c.value_at(c.param_at(v)), v, 1e-13 * c.total());
  }
  EXPECT_EQ(c.param_at(0.0).segment, 0u);
  EXPECT_THROW(c.param_at(-1.0), Error);
  EXPECT_THROW(c.param_at(2.0 * c.total()), Error);
  EXPECT_THROW(c.param_at(NAN), Error);
}

TEST(CurvatureRule, PolylinePositionsAreThePapersTrapezoid) {
  const CubicSpline<2> spline = figure8_spline();
  const std::size_t m = 41;
  const std::vector<double> u = curvature_positions_polyline(spline, 9, m);
  ASSERT_EQ(u.size(), m);
  EXPECT_EQ(u.front(), 0.0);
  EXPECT_EQ(u.back(), method1_length(spline, 9));
  for (std::size_t k = 1; k < m; ++k) EXPECT_GE(u[k], u[k - 1]);

  // Recompute the trapezoid integral of K dLambda up to each position, K interpolated
  // linearly within the polyline interval: equal shares of the total.
  const auto poly = method1_polyline(spline, 9);
  std::vector<double> c(poly.size(), 0.0);
  for (std::size_t j = 1; j < poly.size(); ++j)
    c[j] = c[j - 1] + 0.5 * (poly[j].length - poly[j - 1].length) *
                          (practical_curvature(spline, poly[j - 1].at) + practical_curvature(spline, poly[j].at));
  for (std::size_t k = 1; k + 1 < m; ++k) {
    std::size_t j = 0;
    while (poly[j + 1].length < u[k]) ++j;
    const double w = poly[j + 1].length - poly[j].length, f = (u[k] - poly[j].length) / w;
    const double k0 = practical_curvature(spline, poly[j].at), k1 = practical_curvature(spline, poly[j + 1].at);
    const double at = c[j] + w * (k0 * f + 0.5 * (k1 - k0) * f * f);
    EXPECT_NEAR(at, c.back() * static_cast<double>(k) / static_cast<double>(m - 1), 1e-12 * c.back());
  }
}

TEST(CurvatureRule, PolylineConvergesToExactAtSecondOrder) {
  // The trapezoid on m1 + 1 intervals per segment errs by O((h / m1)^2); so does the
  // polyline length. Quadrupling the density must cut the gap to the exact positions by
  // about 16 (allow 10 for the higher-order terms).
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  const std::vector<double> exact = curvature_positions_exact(table, 41);
  double gap[2] = {0, 0};
  const std::size_t m1s[2] = {49, 199};
  for (int r = 0; r < 2; ++r) {
    const std::vector<double> u = curvature_positions_polyline(spline, m1s[r], 41);
    for (std::size_t k = 0; k < u.size(); ++k) gap[r] = std::max(gap[r], std::fabs(u[k] - exact[k]));
  }
  EXPECT_LT(gap[0], 0.5);  // 0.1 % of the 609-unit path at m1 = 49
  EXPECT_GT(gap[0] / gap[1], 10.0);
}

TEST(CurvatureRule, ParameterMeasureIntegratesKdTau) {
  const CubicSpline<2> spline = figure8_spline();
  const std::vector<double> u = curvature_positions_polyline(spline, 9, 41, {CurvatureQuantity::K, CurvatureMeasure::parameter});
  const std::vector<double> v = curvature_positions_polyline(spline, 9, 41, {CurvatureQuantity::K, CurvatureMeasure::length});
  // Chord length makes |P'| close to 1, so the two readings are close but not equal.
  double diff = 0;
  for (std::size_t k = 0; k < u.size(); ++k) diff = std::max(diff, std::fabs(u[k] - v[k]));
  EXPECT_GT(diff, 1e-6);
  EXPECT_LT(diff, 20.0);
}

TEST(CurvatureRule, SamplesCrowdWhereTheCurveBends) {
  // A straight run, then a quarter circle of radius 1: nearly all of the integral of K is
  // in the bend, so all interior samples are there.
  std::vector<Vec2> pts;
  for (int i = 0; i <= 10; ++i) pts.push_back({static_cast<double>(i) - 10.0, -1.0});
  for (int i = 1; i <= 8; ++i) {
    const double a = -M_PI / 2 + M_PI / 2 * i / 8.0;
    pts.push_back({std::cos(a), std::sin(a)});
  }
  const CubicSpline<2> spline = fit_cubic_spline<2>(pts);
  const ArcLengthTable<2> table(spline);
  const std::vector<double> s = curvature_positions_exact(table, 21);
  const double straight = table.knot_lengths()[10];
  std::size_t in_bend = 0;
  for (double x : s) in_bend += x > straight - 1.0;
  EXPECT_GE(in_bend, 17u);
}

TEST(CurvatureRule, StraightLinesAreRefused) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> step(0.01, 3.0);
  for (const double scale : {1e-6, 1.0, 1e3, 1e8}) {
    // Irregularly spaced points along a line of irrational slope: the data carry rounding,
    // so K is noise, not zero.
    std::vector<Vec2> pts;
    double x = 0.3;
    for (int i = 0; i < 25; ++i, x += step(rng)) pts.push_back({scale * x, scale * x / std::sqrt(3.0)});
    const CubicSpline<2> spline = fit_cubic_spline<2>(pts);
    const ArcLengthTable<2> table(spline);
    EXPECT_THAT([&] { curvature_positions_polyline(spline, 9, 10); },
                ThrowsMessage<Error>(HasSubstr("needs a path that bends")))
        << scale;
    EXPECT_THAT([&] { curvature_integral(table); }, ThrowsMessage<Error>(HasSubstr("needs a path that bends")))
        << scale;
    try {
      curvature_integral(table, {CurvatureQuantity::kappa, CurvatureMeasure::parameter});
      ADD_FAILURE() << "accepted a straight line";
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::degenerate_geometry);
    }
  }
}

TEST(CurvatureRule, ABarelyBentPathIsAccepted) {
  // The noise floor must not swallow real, small curvature: a 1e-6 relative bow.
  std::vector<Vec2> pts;
  for (int i = 0; i <= 20; ++i) {
    const double x = i / 20.0;
    pts.push_back({x, 1e-6 * x * (1 - x)});
  }
  const CubicSpline<2> spline = fit_cubic_spline<2>(pts);
  const ArcLengthTable<2> table(spline);
  EXPECT_NO_THROW(curvature_positions_exact(table, 11));
  EXPECT_NO_THROW(curvature_positions_polyline(spline, 9, 11));
}

TEST(CurvatureRule, CountOutOfRange) {
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  EXPECT_THROW(curvature_positions_polyline(spline, 9, 1), Error);
  EXPECT_THROW(curvature_positions_exact(table, 1), Error);
}

TEST(CurvatureRule, KappaVariantSharesTheTurningEqually) {
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  CurvatureOptions o;
  o.quantity = CurvatureQuantity::kappa;
  const std::size_t m = 21;
  const std::vector<double> s = curvature_positions_exact(table, m, o);
  const PathIntegral<2> c = curvature_integral(table, o);
  for (std::size_t k = 1; k < m; ++k) {
    const Real at = reference_integral(spline, table.param_at(s[k]), CurvatureMeasure::length, 1e-17L, true);
    EXPECT_NEAR(static_cast<double>(at) / c.total(), static_cast<double>(k) / static_cast<double>(m - 1), 1e-10) << k;
  }
}

TEST(CurvatureRule, FloorSpreadsSamplesOverStraightRuns) {
  const CubicSpline<2> spline = figure8_spline();
  const ArcLengthTable<2> table(spline);
  CurvatureOptions o;
  o.floor = 1.0;
  // Density K / mean(K) + 1: the integral of it up to each sample, by the reference
  // quadrature, is shared equally.
  const std::vector<double> s = curvature_positions_exact(table, 21, o);
  const SegmentParam end{spline.path_segment_count() - 1, spline.segments()[spline.path_segment_count() - 1].h};
  const Real total_k = reference_integral(spline, end, CurvatureMeasure::length, 1e-17L);
  const Real mean = total_k / table.path_length();
  const Real total = total_k / mean + table.path_length();
  for (std::size_t k = 1; k < 21; ++k) {
    const Real at = reference_integral(spline, table.param_at(s[k]), CurvatureMeasure::length, 1e-17L) / mean + s[k];
    EXPECT_NEAR(static_cast<double>(at / total), static_cast<double>(k) / 20.0, 1e-10) << k;
  }
  EXPECT_THROW(curvature_positions_exact(table, 21, {CurvatureQuantity::K, CurvatureMeasure::length, -1.0}), Error);
}
