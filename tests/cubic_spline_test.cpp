#include "splinepace/cubic_spline.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "splinepace/error.hpp"
#include "test_support.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

namespace {

// Coefficients come from an O(n) solve of a well-conditioned system with entries of the
// order of the data; 1e-12 of the coordinate scale leaves ~1e4 ulps for the solve and the
// Horner evaluation over random curves of 10-40 points.
constexpr double kRel = 1e-12;

const Parameterization kParams[] = {Parameterization::chord, Parameterization::centripetal,
                                    Parameterization::uniform};

template <int D>
FitOptions<D> options(Parameterization p, EndCondition e) {
  FitOptions<D> o;
  o.parameterization = p;
  o.end = e;
  if (e == EndCondition::clamped) {
    Vec<D> a, b;
    for (std::size_t c = 0; c < D; ++c) {
      a[c] = 0.5 + static_cast<double>(c);
      b[c] = -1.0 + 0.25 * static_cast<double>(c);
    }
    o.start_tangent = a;
    o.end_tangent = b;
  }
  return o;
}

template <int D>
void expect_near(const Vec<D>& a, const Vec<D>& b, double tol) {
  for (std::size_t c = 0; c < D; ++c) EXPECT_NEAR(a[c], b[c], tol) << "coordinate " << c;
}

template <int D>
void check_interpolation_and_continuity(const CubicSpline<D>& s, const std::vector<Vec<D>>& pts) {
  const auto segs = s.segments();
  const double tol = kRel * s.scale();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    expect_near<D>(segs[i].position(0), pts[i], 0.0);  // a0 = P_i exactly
    const Vec<D>& next = i + 1 < pts.size() ? pts[i + 1] : pts[0];
    expect_near<D>(segs[i].position(segs[i].h), next, tol);
  }
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
    const double h = segs[i].h;
    // First and second derivatives scale like scale/h and scale/h^2.
    expect_near<D>(segs[i].first_derivative(h), segs[i + 1].first_derivative(0), tol / std::min(h, 1.0));
    expect_near<D>(segs[i].second_derivative(h), segs[i + 1].second_derivative(0), tol / std::min(h * h, 1.0));
  }
}

template <int D>
void check_against_reference(int seed) {
  const auto raw = reference::random_walk(12 + static_cast<std::size_t>(seed) % 20, D, static_cast<unsigned>(seed), 3.0);
  const auto pts = test::to_vecs<D>(raw);
  const EndCondition ends[] = {EndCondition::natural, EndCondition::clamped, EndCondition::periodic,
                               EndCondition::not_a_knot};
  const reference::Ends ref_ends[] = {reference::Ends::natural, reference::Ends::clamped, reference::Ends::periodic,
                                      reference::Ends::not_a_knot};
  for (std::size_t p = 0; p < 3; ++p) {
    for (std::size_t e = 0; e < 4; ++e) {
      const FitOptions<D> opt = options<D>(kParams[p], ends[e]);
      const CubicSpline<D> s = fit_cubic_spline<D>(pts, opt);
      std::vector<double> st, et;
      if (opt.start_tangent)
        for (std::size_t c = 0; c < D; ++c) st.push_back((*opt.start_tangent)[c]), et.push_back((*opt.end_tangent)[c]);
      const auto ref = reference::fit(raw, static_cast<reference::Param>(p), ref_ends[e], st, et);
      ASSERT_EQ(ref.segments(), s.segments().size());
      for (std::size_t i = 0; i < ref.segments(); ++i) {
        for (int j = 0; j <= 4; ++j) {
          const double t = s.segments()[i].h * j / 4.0;
          const Vec<D> got = s.position(i, t);
          for (int c = 0; c < D; ++c)
            ASSERT_NEAR(got[static_cast<std::size_t>(c)], static_cast<double>(ref.value(c, i, t)), kRel * s.scale())
                << "seed " << seed << " param " << p << " end " << e << " segment " << i;
        }
      }
      check_interpolation_and_continuity<D>(s, pts);
    }
  }
}

}  // namespace

TEST(CubicSpline, AgreesWithDenseReferenceFit2D) {
  for (int seed = 1; seed <= 6; ++seed) check_against_reference<2>(seed);
}

TEST(CubicSpline, AgreesWithDenseReferenceFit3D) {
  for (int seed = 7; seed <= 12; ++seed) check_against_reference<3>(seed);
}

TEST(CubicSpline, NaturalEndsHaveZeroSecondDerivative) {
  const auto pts = test::to_vecs<2>(reference::random_walk(9, 2, 3));
  const auto s = fit_cubic_spline<2>(pts, {});
  const auto& last = s.segments().back();
  expect_near<2>(s.segments().front().second_derivative(0), Vec2{}, 0.0);
  expect_near<2>(last.second_derivative(last.h), Vec2{}, 1e-13);
}

TEST(CubicSpline, ClampedEndsHaveTheGivenTangents) {
  const auto pts = test::to_vecs<3>(reference::random_walk(7, 3, 4));
  const auto opt = options<3>(Parameterization::chord, EndCondition::clamped);
  const auto s = fit_cubic_spline<3>(pts, opt);
  const auto& last = s.segments().back();
  expect_near<3>(s.derivative(0.0, 1), *opt.start_tangent, 1e-13);
  expect_near<3>(last.first_derivative(last.h), *opt.end_tangent, 1e-13);
}

TEST(CubicSpline, ClampedTwoPointsIsTheHermiteCubic) {
  const std::vector<Vec2> pts{{{0, 0}}, {{3, 4}}};
  FitOptions<2> o;
  o.end = EndCondition::clamped;
  o.start_tangent = Vec2{{1, 0}};
  o.end_tangent = Vec2{{0, -1}};
  const auto s = fit_cubic_spline<2>(pts, o);
  expect_near<2>(s.derivative(0.0, 1), *o.start_tangent, 1e-14);
  expect_near<2>(s.derivative(s.path_end(), 1), *o.end_tangent, 1e-14);
  expect_near<2>(s.position(s.path_end()), pts[1], 1e-14);
}

TEST(CubicSpline, NotAKnotHasContinuousThirdDerivativeAtSecondKnots) {
  const auto pts = test::to_vecs<2>(reference::random_walk(8, 2, 5));
  const auto s = fit_cubic_spline<2>(pts, options<2>(Parameterization::chord, EndCondition::not_a_knot));
  const auto segs = s.segments();
  expect_near<2>(segs[0].third_derivative(), segs[1].third_derivative(), 1e-10);
  expect_near<2>(segs[segs.size() - 2].third_derivative(), segs.back().third_derivative(), 1e-10);
}

TEST(CubicSpline, NotAKnotReproducesACubicPolynomial) {
  // P(tau) = cubic in tau sampled at integers: with uniform knots the spline is P itself.
  auto cubic = [](double u) { return Vec2{{1 - 2 * u + 0.5 * u * u - 0.125 * u * u * u, 3 + u * u * u / 7}}; };
  std::vector<Vec2> pts;
  for (int i = 0; i < 7; ++i) pts.push_back(cubic(i));
  const auto s = fit_cubic_spline<2>(pts, options<2>(Parameterization::uniform, EndCondition::not_a_knot));
  for (double u = 0; u <= 6; u += 0.125) expect_near<2>(s.position(u), cubic(u), 1e-12);
}

TEST(CubicSpline, NotAKnotWithThreePointsIsTheParabola) {
  auto parabola = [](double u) { return Vec2{{u, 2 - u * u}}; };
  const std::vector<Vec2> pts{parabola(0), parabola(1), parabola(2)};
  const auto s = fit_cubic_spline<2>(pts, options<2>(Parameterization::uniform, EndCondition::not_a_knot));
  for (double u = 0; u <= 2; u += 0.25) expect_near<2>(s.position(u), parabola(u), 1e-14);
}

TEST(CubicSpline, NaturalReproducesAStraightLine) {
  // Unequal spacing along a line: every moment is 0, so the spline is the line itself.
  const std::vector<Vec3> pts{{{0, 0, 0}}, {{1, 2, 3}}, {{1.5, 3, 4.5}}, {{4, 8, 12}}, {{4.25, 8.5, 12.75}}};
  const auto s = fit_cubic_spline<3>(pts, {});
  for (const auto& seg : s.segments()) {
    expect_near<3>(seg.a[2], Vec3{}, 1e-14);
    expect_near<3>(seg.a[3], Vec3{}, 1e-14);
  }
  expect_near<3>(s.position(s.path_end() * 0.3), pts[4] * 0.3, 1e-13);
}

TEST(CubicSpline, PeriodicIsC2AtTheSeam) {
  std::vector<Vec2> pts;
  for (int i = 0; i < 7; ++i) pts.push_back({{std::cos(i * 0.9) * (2 + i % 2), std::sin(i * 0.9)}});
  const auto s = fit_cubic_spline<2>(pts, options<2>(Parameterization::chord, EndCondition::periodic));
  EXPECT_TRUE(s.closed());
  ASSERT_EQ(s.segments().size(), 7u);  // closed back to the first point
  const auto& first = s.segments().front();
  const auto& last = s.segments().back();
  expect_near<2>(last.position(last.h), first.position(0), 1e-13);
  expect_near<2>(last.first_derivative(last.h), first.first_derivative(0), 1e-12);
  expect_near<2>(last.second_derivative(last.h), first.second_derivative(0), 1e-12);
  expect_near<2>(s.path_end_point(), pts[0], 0.0);
}

TEST(CubicSpline, PeriodicWithRepeatedFirstPointUsesItAsTheSeam) {
  std::vector<Vec2> pts{{{0, 0}}, {{2, 0}}, {{2, 2}}, {{0, 2}}};
  const auto open = fit_cubic_spline<2>(pts, options<2>(Parameterization::chord, EndCondition::periodic));
  pts.push_back(pts[0]);
  const auto seam = fit_cubic_spline<2>(pts, options<2>(Parameterization::chord, EndCondition::periodic));
  ASSERT_EQ(open.segments().size(), seam.segments().size());
  for (std::size_t i = 0; i < open.segments().size(); ++i)
    expect_near<2>(open.segments()[i].a[3], seam.segments()[i].a[3], 0.0);
}

TEST(CubicSpline, ExtraPointLastIsFittedButNotSampled) {
  const auto pts = test::figure8();
  FitOptions<2> o;
  o.extra = ExtraPoint::last;
  const auto s = fit_cubic_spline<2>(pts, o);
  EXPECT_EQ(s.segments().size(), 19u);
  EXPECT_EQ(s.path_segment_count(), 18u);
  expect_near<2>(s.path_end_point(), Vec2{{0, 0}}, 0.0);
  // paper-notes.md §3: tau(P19) = 602.0001 (4 decimals in the notes).
  EXPECT_NEAR(s.path_end(), 602.0001, 5e-5);
}

TEST(CubicSpline, ExtraPointReflectAppendsTheMirrorOfTheLastButOne) {
  const std::vector<Vec2> pts{{{0, 0}}, {{1, 1}}, {{2, 0}}};
  FitOptions<2> o;
  o.extra = ExtraPoint::reflect;
  const auto s = fit_cubic_spline<2>(pts, o);
  ASSERT_EQ(s.points().size(), 4u);
  expect_near<2>(s.points()[3], Vec2{{3, -1}}, 0.0);
  EXPECT_EQ(s.path_segment_count(), 2u);
}

TEST(CubicSpline, EvaluatesByGlobalParameter) {
  const auto pts = test::to_vecs<2>(reference::random_walk(6, 2, 8));
  const auto s = fit_cubic_spline<2>(pts, {});
  const double tau = s.knots()[3] + 0.4 * s.segments()[3].h;
  const SegmentParam at = s.locate(tau);
  EXPECT_EQ(at.segment, 3u);
  EXPECT_NEAR(at.t, 0.4 * s.segments()[3].h, 1e-14);
  expect_near<2>(s.position(tau), s.position(3, at.t), 0.0);
  expect_near<2>(s.derivative(tau, 3), s.segments()[3].third_derivative(), 0.0);
  EXPECT_EQ(s.locate(s.path_end()).segment, s.segments().size() - 1);
  EXPECT_THROW(s.locate(-1e-3), Error);
  EXPECT_THROW(s.derivative(tau, 4), Error);
}

TEST(CubicSpline, RejectsBadInput) {
  const std::vector<Vec2> one{{{1, 2}}};
  EXPECT_THAT([&] { fit_cubic_spline<2>(one); }, ThrowsMessage<Error>(HasSubstr("need at least 2 points, got 1")));
  const std::vector<Vec2> dup{{{0, 0}}, {{1, 1}}, {{1, 1}}, {{2, 0}}};
  EXPECT_THAT([&] { fit_cubic_spline<2>(dup); },
              ThrowsMessage<Error>(HasSubstr("points[1] and points[2] coincide")));
  EXPECT_THAT([&] { fit_cubic_spline<2>(dup); }, test::throws_error_at(ErrorCode::coincident_points, 2));
  const std::vector<Vec2> nan{{{0, 0}}, {{NAN, 1}}};
  EXPECT_THAT([&] { fit_cubic_spline<2>(nan); }, ThrowsMessage<Error>(HasSubstr("points[1].x is NaN")));
  const std::vector<Vec2> inf{{{0, 0}}, {{1, -INFINITY}}};
  EXPECT_THAT([&] { fit_cubic_spline<2>(inf); }, ThrowsMessage<Error>(HasSubstr("points[1].y is infinite")));
  const std::vector<Vec2> two{{{0, 0}}, {{1, 0}}};
  FitOptions<2> clamped;
  clamped.end = EndCondition::clamped;
  EXPECT_THAT([&] { fit_cubic_spline<2>(two, clamped); }, ThrowsMessage<Error>(HasSubstr("tangent")));
  FitOptions<2> periodic;
  periodic.end = EndCondition::periodic;
  EXPECT_THAT([&] { fit_cubic_spline<2>(two, periodic); }, ThrowsMessage<Error>(HasSubstr("at least 3 distinct")));
  periodic.extra = ExtraPoint::reflect;
  EXPECT_THROW(fit_cubic_spline<2>(two, periodic), Error);
  FitOptions<2> extra;
  extra.extra = ExtraPoint::last;
  EXPECT_THAT([&] { fit_cubic_spline<2>(two, extra); }, ThrowsMessage<Error>(HasSubstr("need at least 3 points")));
  // A closing segment of zero length is the seam; a near-duplicate at rounding level too.
  const std::vector<Vec2> tri{{{0, 0}}, {{1, 0}}, {{0, 1}}, {{1e-17, 0}}};
  FitOptions<2> closed;
  closed.end = EndCondition::periodic;
  EXPECT_EQ(fit_cubic_spline<2>(tri, closed).segments().size(), 3u);
}
