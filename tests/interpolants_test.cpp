#include "splinepace/interpolants.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "reference.hpp"
#include "splinepace/arc_length.hpp"
#include "splinepace/error.hpp"
#include "splinepace/io/svg_path.hpp"
#include "test_support.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

namespace {

std::vector<Vec2> walk() { return test::to_vecs<2>(reference::random_walk(12, 2, 7)); }

/// The derivative at the start of segment i and at the end of segment i - 1 (dP/dt).
Vec2 start_tangent(const CubicSpline<2>& s, std::size_t i) { return s.segments()[i].first_derivative(0.0); }
Vec2 end_tangent(const CubicSpline<2>& s, std::size_t i) {
  return s.segments()[i].first_derivative(s.segments()[i].h);
}

}  // namespace

TEST(CatmullRom, InterpolatesWithTheBarryGoldmanTangents) {
  const auto p = walk();
  for (const double alpha : {0.0, 0.5, 1.0}) {
    const auto s = fit_catmull_rom<2>(p, alpha);
    ASSERT_EQ(s.path_segment_count(), p.size() - 1);
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const double h = std::pow(norm(p[i + 1] - p[i]), alpha);
      EXPECT_NEAR(s.segments()[i].h, h, 1e-15 * h);
      EXPECT_LT(norm(s.segments()[i].position(0.0) - p[i]), 1e-14);
      EXPECT_LT(norm(s.segments()[i].position(s.segments()[i].h) - p[i + 1]), 1e-12);
    }
    // Interior tangents: (P_i - P_{i-1})/h0 - (P_{i+1} - P_{i-1})/(h0 + h1) + (P_{i+1} - P_i)/h1, and C1.
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const double h0 = std::pow(norm(p[i] - p[i - 1]), alpha), h1 = std::pow(norm(p[i + 1] - p[i]), alpha);
      const Vec2 m = (p[i] - p[i - 1]) / h0 - (p[i + 1] - p[i - 1]) / (h0 + h1) + (p[i + 1] - p[i]) / h1;
      EXPECT_LT(norm(start_tangent(s, i) - m), 1e-12 * norm(m));
      EXPECT_LT(norm(end_tangent(s, i - 1) - m), 1e-11 * norm(m));
    }
    // Open ends use the phantom points 2 P_1 - P_2 and 2 P_n - P_{n-1}.
    const Vec2 phantom = p[0] * 2.0 - p[1];
    const double h0 = std::pow(norm(p[0] - phantom), alpha), h1 = std::pow(norm(p[1] - p[0]), alpha);
    const Vec2 m0 = (p[0] - phantom) / h0 - (p[1] - phantom) / (h0 + h1) + (p[1] - p[0]) / h1;
    EXPECT_LT(norm(start_tangent(s, 0) - m0), 1e-12 * norm(m0));
  }
  // Uniform: the classic (P_{i+1} - P_{i-1}) / 2.
  const auto u = fit_catmull_rom<2>(p, 0.0);
  EXPECT_LT(norm(start_tangent(u, 3) - (p[4] - p[2]) / 2.0), 1e-14);
}

TEST(CatmullRom, ClosedCurvesWrapAround) {
  const auto p = walk();
  const auto s = fit_catmull_rom<2>(p, 0.5, true);
  EXPECT_TRUE(s.closed());
  EXPECT_EQ(s.path_segment_count(), p.size());
  EXPECT_EQ(s.path_end_point(), p[0]);
  EXPECT_LT(norm(start_tangent(s, 0) - end_tangent(s, p.size() - 1)), 1e-11);
}

TEST(KochanekBartels, ZeroTcbIsCatmullRomAndTheFormulasHold) {
  const auto p = walk();
  for (const double alpha : {0.0, 0.5, 1.0}) {
    const auto cr = fit_catmull_rom<2>(p, alpha);
    const auto kb = fit_kochanek_bartels<2>(p, std::vector<Tcb>(p.size()), alpha);
    for (std::size_t i = 0; i < cr.segments().size(); ++i)
      for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(norm(cr.segments()[i].a[k] - kb.segments()[i].a[k]), 1e-12);
  }
  // alpha = 0: Kochanek & Bartels' own formulas, out = (1-T)(1+B)(1+C)/2 (P_i - P_{i-1}) + (1-T)(1-B)(1-C)/2 (P_{i+1} - P_i).
  std::vector<Tcb> tcb(p.size(), Tcb{0.3, -0.4, 0.2});
  const auto kb = fit_kochanek_bartels<2>(p, tcb, 0.0);
  const double T = 0.3, C = -0.4, B = 0.2;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec2 out = (p[i] - p[i - 1]) * ((1 - T) * (1 + B) * (1 + C) / 2) + (p[i + 1] - p[i]) * ((1 - T) * (1 - B) * (1 - C) / 2);
    const Vec2 in = (p[i] - p[i - 1]) * ((1 - T) * (1 + B) * (1 - C) / 2) + (p[i + 1] - p[i]) * ((1 - T) * (1 - B) * (1 + C) / 2);
    EXPECT_LT(norm(start_tangent(kb, i) - out), 1e-12);
    EXPECT_LT(norm(end_tangent(kb, i - 1) - in), 1e-11);
    EXPECT_LT(norm(kb.segments()[i].position(0.0) - p[i]), 1e-14);
  }
  EXPECT_THROW(fit_kochanek_bartels<2>(p, std::vector<Tcb>(3), 0.5), Error);
}

TEST(Bezier, EndPointsAndEndTangents) {
  const BezierSegment<2> b{{Vec2{{0, 0}}, Vec2{{1, 2}}, Vec2{{3, 2}}, Vec2{{4, 0}}}};
  const auto s = bezier_path<2>(std::vector{b});
  const auto& seg = s.segments()[0];
  EXPECT_EQ(seg.h, 1.0);
  EXPECT_EQ(seg.position(0.0), b.p[0]);
  EXPECT_LT(norm(seg.position(1.0) - b.p[3]), 1e-15);
  EXPECT_LT(norm(seg.first_derivative(0.0) - (b.p[1] - b.p[0]) * 3.0), 1e-15);
  EXPECT_LT(norm(seg.first_derivative(1.0) - (b.p[3] - b.p[2]) * 3.0), 1e-14);
  // The midpoint by de Casteljau: (P0 + 3 P1 + 3 P2 + P3) / 8.
  EXPECT_LT(norm(seg.position(0.5) - (b.p[0] + b.p[1] * 3.0 + b.p[2] * 3.0 + b.p[3]) / 8.0), 1e-15);
  EXPECT_THROW(bezier_segments<2>(std::vector<Vec2>(5)), Error);
}

TEST(SvgPath, CommandsBecomeExactCubics) {
  // Absolute and relative forms of the same drawing give the same segments.
  const auto a = io::parse_svg_path("M 10 10 L 20 10 H 30 V 20 C 30 30 20 30 20 20 S 10 10 10 20 Q 5 25 0 20 T -10 20 Z");
  const auto r = io::parse_svg_path("m10,10 l10,0 h10 v10 c0,10 -10,10 -10,0 s-10,-10 -10,0 q-5,5 -10,0 t-10,0 z");
  ASSERT_EQ(a.size(), r.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < 4; ++k) EXPECT_LT(norm(a[i].p[k] - r[i].p[k]), 1e-12) << i;
  EXPECT_EQ(a.size(), 8u);  // L, H, V, C, S, Q, T and the closing Z
  // S reflects the previous control point; T the previous quadratic one.
  EXPECT_LT(norm(a[4].p[1] - Vec2{{20, 10}}), 1e-12);
  // A quadratic's cubic: the same curve, so its midpoint is (P0 + 2 Q + P2) / 4.
  const auto q = io::parse_svg_path("M 0 0 Q 10 20 20 0");
  const auto qs = bezier_path<2>(q);
  EXPECT_LT(norm(qs.segments()[0].position(0.5) - Vec2{{10, 10}}), 1e-12);
  // A closing Z of zero length adds nothing.
  EXPECT_EQ(io::parse_svg_path("M 0 0 L 1 0 L 1 1 L 0 0 Z").size(), 3u);
}

TEST(SvgPath, LengthAgreesWithAnIndependentComputation) {
  // Q (10, 0) from (0, 0) to (20, 20) is x = 20 t, y = 20 t^2: the parabola y = a x^2, a = 1/20,
  // whose length from 0 to X is X/2 sqrt(1 + 4 a^2 X^2) + asinh(2 a X)/(4 a); then lines of 10 and 5.
  const auto s = bezier_path<2>(io::parse_svg_path("M 0 0 Q 10 0 20 20 L 20 30 h -5"));
  const ArcLengthTable<2> t(s);
  const double a = 0.05, x = 20;
  const double want = x / 2 * std::sqrt(1 + 4 * a * a * x * x) + std::asinh(2 * a * x) / (4 * a) + 10 + 5;
  EXPECT_NEAR(t.path_length(), want, 1e-13 * want);
}

TEST(SvgPath, ErrorsAreClear) {
  EXPECT_THAT([] { io::parse_svg_path("M 0 0 A 5 5 0 0 1 10 0"); }, ThrowsMessage<Error>(HasSubstr("arcs (A) are not supported")));
  EXPECT_THAT([] { io::parse_svg_path("L 1 1"); }, ThrowsMessage<Error>(HasSubstr("must start with M")));
  EXPECT_THAT([] { io::parse_svg_path("M 0 0 L 1"); }, ThrowsMessage<Error>(HasSubstr("expected a finite number")));
  EXPECT_THAT([] { io::parse_svg_path("M 0 0 L 1 1 M 2 2 L 3 3"); }, ThrowsMessage<Error>(HasSubstr("2 subpaths")));
  EXPECT_EQ(io::parse_svg_path("M 0 0 L 1 1 M 2 2 L 3 3", 2).front().p[0], (Vec2{{2, 2}}));
  EXPECT_THAT([] { io::parse_svg_path("M 0 0"); }, ThrowsMessage<Error>(HasSubstr("draws nothing")));
  EXPECT_THAT([] { io::parse_svg_path("M 0 0 X 1"); }, ThrowsMessage<Error>(HasSubstr("unknown path command 'X'")));
}

TEST(RunOut, LastMakesTheFinalSegmentTheRunOut) {
  const auto pts = walk();
  const CubicSpline<2> path = fit_catmull_rom<2>(pts);
  const CubicSpline<2> extra = with_run_out(path, ExtraPoint::last);
  ASSERT_EQ(extra.segments().size(), path.segments().size());
  EXPECT_EQ(extra.path_segment_count(), path.segments().size() - 1);
  EXPECT_EQ(extra.path_end_point(), pts[pts.size() - 2]);
  EXPECT_EQ(extra.path_end(), path.knots()[path.segments().size() - 1]);
  EXPECT_EQ(extra.options().extra, ExtraPoint::last);
}

TEST(RunOut, ReflectContinuesStraightAlongTheEndTangent) {
  const auto pts = walk();
  for (const CubicSpline<2>& path : {fit_catmull_rom<2>(pts, 0.5), fit_kochanek_bartels<2>(pts, {}, 1.0),
                                     bezier_path<2>(bezier_segments<2>(std::span<const Vec2>(pts.data(), 10)))}) {
    const CubicSpline<2> extra = with_run_out(path, ExtraPoint::reflect);
    const std::size_t n = path.segments().size();
    ASSERT_EQ(extra.segments().size(), n + 1);
    EXPECT_EQ(extra.path_segment_count(), n);
    EXPECT_EQ(extra.path_end_point(), path.path_end_point());
    EXPECT_EQ(extra.path_end(), path.path_end());
    const Segment<2>& run = extra.segments()[n];
    EXPECT_EQ(run.position(0.0), path.path_end_point());                      // C0 at P_n
    EXPECT_EQ(run.first_derivative(0.0), end_tangent(path, n - 1));           // C1 at P_n
    EXPECT_EQ(run.second_derivative(0.3), (Vec2{{0, 0}}));                    // straight
    EXPECT_EQ(run.h, path.segments()[n - 1].h);                               // one more knot interval
    EXPECT_EQ(extra.points().back(), run.position(run.h));
    EXPECT_EQ(extra.knots().back(), path.knots().back() + run.h);
  }
}

TEST(RunOut, RefusesWhatHasNoEnd) {
  const auto pts = walk();
  EXPECT_THAT([&] { with_run_out(fit_catmull_rom<2>(pts, 0.5, true), ExtraPoint::reflect); },
              ThrowsMessage<Error>(HasSubstr("closed path")));
  EXPECT_THAT([&] { with_run_out(with_run_out(fit_catmull_rom<2>(pts), ExtraPoint::last), ExtraPoint::reflect); },
              ThrowsMessage<Error>(HasSubstr("already has an additional point")));
  const std::vector<Vec2> two{{{0, 0}}, {{1, 1}}};
  EXPECT_THAT([&] { with_run_out(fit_catmull_rom<2>(two), ExtraPoint::last); }, ThrowsMessage<Error>(HasSubstr("at least 3")));
  EXPECT_EQ(with_run_out(fit_catmull_rom<2>(two), ExtraPoint::none).segments().size(), 1u);
}
