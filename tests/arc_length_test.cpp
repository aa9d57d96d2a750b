#include "splinepace/arc_length.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "splinepace/error.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

// The table promises 1e-14 L; the reference (adaptive Simpson in long double) is good to
// ~1e-17. 2e-14 leaves a factor 2 for the rounding of the reference's own sums.
constexpr double kLengthRel = 2e-14;

template <int D>
reference::Spline reference_of(const CubicSpline<D>& s) {
  // The reference evaluates the library's own coefficients: this isolates the quadrature.
  reference::Spline r;
  r.dim = D;
  r.coef.resize(D);
  for (const auto& seg : s.segments()) {
    r.h.push_back(seg.h);
    for (std::size_t c = 0; c < D; ++c) r.coef[c].push_back({seg.a[0][c], seg.a[1][c], seg.a[2][c], seg.a[3][c]});
  }
  return r;
}

}  // namespace

TEST(ArcLength, GaussLegendreRuleIsExactForDegree15) {
  const GaussLegendre8 g;
  double wsum = 0, m14 = 0, m15 = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    wsum += g.weight[i];
    m14 += g.weight[i] * std::pow(g.node[i], 14);
    m15 += g.weight[i] * std::pow(g.node[i], 15);
  }
  EXPECT_NEAR(wsum, 2.0, 1e-15);
  EXPECT_NEAR(m14, 2.0 / 15.0, 1e-15);
  EXPECT_NEAR(m15, 0.0, 1e-15);
}

TEST(ArcLength, StraightSegmentIsItsChord) {
  const std::vector<Vec2> pts{{{0, 0}}, {{3, 4}}};
  const auto s = fit_cubic_spline<2>(pts, {});
  const ArcLengthTable<2> t(s);
  EXPECT_DOUBLE_EQ(t.path_length(), 5.0);
}

TEST(ArcLength, SegmentLengthsMatchHighOrderReference) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    for (auto param : {Parameterization::chord, Parameterization::centripetal, Parameterization::uniform}) {
      FitOptions<3> o;
      o.parameterization = param;
      const auto s = fit_cubic_spline<3>(test::to_vecs<3>(reference::random_walk(15, 3, seed)), o);
      const ArcLengthTable<3> table(s);
      const auto ref = reference_of(s);
      long double total = 0;
      for (std::size_t i = 0; i < s.segments().size(); ++i) {
        const auto want = reference::arc_length(ref, i, 0, ref.h[i], 1e-19L * ref.h[i]);
        total += want;
        EXPECT_NEAR(table.segment_length(i), static_cast<double>(want), kLengthRel * static_cast<double>(want))
            << "seed " << seed << " segment " << i;
      }
      EXPECT_NEAR(table.path_length(), static_cast<double>(total), 1e-14 * static_cast<double>(total));
    }
  }
}

TEST(ArcLength, CuspInsideASegmentIsIntegratedAccurately) {
  // x = t^2 - 1, y = t^3 - t on [0, 2] shifted so the cusp-free loop... use a true cusp:
  // P(t) = ((t-1)^2, (t-1)^3): P'(1) = 0. Length = integral |t-1| sqrt(4 + 9 (t-1)^2) dt.
  Segment<2> seg;
  seg.h = 2.0;
  // (t-1)^2 = t^2 - 2t + 1; (t-1)^3 = t^3 - 3t^2 + 3t - 1.
  seg.a = {Vec2{{1, -1}}, Vec2{{-2, 3}}, Vec2{{1, -3}}, Vec2{{0, 1}}};
  // Closed form on each side: (1/27) ((4 + 9u^2)^{3/2} - 8) for u in [0, 1].
  const double half = (std::pow(13.0, 1.5) - 8.0) / 27.0;
  // Build a spline object around that segment through the public fit: fit the 2 end
  // points clamped with the cusp's end tangents reproduces exactly this cubic.
  FitOptions<2> o;
  o.parameterization = Parameterization::uniform;
  o.end = EndCondition::clamped;
  o.start_tangent = seg.first_derivative(0) * 2.0;  // uniform knots: t_uniform = t / 2
  o.end_tangent = seg.first_derivative(2) * 2.0;
  const std::vector<Vec2> pts{seg.position(0), seg.position(2)};
  const auto s = fit_cubic_spline<2>(pts, o);
  const ArcLengthTable<2> table(s);
  EXPECT_NEAR(table.path_length(), 2 * half, 1e-14 * 2 * half);
  EXPECT_GE(table.panel_count(), 2u);  // cut at the cusp
}

TEST(ArcLength, InverseRoundTrips) {
  const auto s = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(30, 2, 11)), {});
  const ArcLengthTable<2> table(s);
  for (int k = 0; k <= 200; ++k) {
    const double tau = s.path_end() * k / 200.0;
    const double len = table.length_at(tau);
    const SegmentParam back = table.param_at(len);
    const double tau_back = s.knots()[back.segment] + back.t;
    // d tau / ds = 1/|P'| ~ 1 for chord length; allow a few ulps of tau.
    EXPECT_NEAR(tau_back, tau, 8e-15 * s.path_end()) << k;
  }
  EXPECT_THROW(table.param_at(-1.0), Error);
  EXPECT_THROW(table.param_at(table.total_length() * 1.01), Error);
  EXPECT_THROW(table.param_at(NAN), Error);
}

TEST(ArcLength, CircleLengthConvergesAtFourthOrder) {
  // Periodic chord-length spline through N points on a circle of radius R: error O(N^-4).
  const double R = 3.0, pi = std::acos(-1.0);
  double prev_err = 0;
  for (int n : {8, 16, 32, 64}) {
    std::vector<Vec2> pts;
    for (int i = 0; i < n; ++i) pts.push_back({{R * std::cos(2 * pi * i / n), R * std::sin(2 * pi * i / n)}});
    FitOptions<2> o;
    o.end = EndCondition::periodic;
    const auto s = fit_cubic_spline<2>(pts, o);
    const ArcLengthTable<2> table(s);
    const double err = std::fabs(table.path_length() - 2 * pi * R);
    if (prev_err > 0) {
      const double order = std::log2(prev_err / err);
      EXPECT_GT(order, 3.7) << "n = " << n;
      EXPECT_LT(order, 4.3) << "n = " << n;
    }
    prev_err = err;
  }
}

TEST(ArcLength, FigureEightLengthMatchesPaperNotes) {
  FitOptions<2> o;
  o.extra = ExtraPoint::last;
  const auto s = fit_cubic_spline<2>(test::figure8(), o);
  const ArcLengthTable<2> table(s);
  // paper-notes.md §3: exact length P1..P19 = 609.4715 (4 decimals).
  EXPECT_NEAR(table.path_length(), 609.4715, 5e-5);
  EXPECT_GT(table.total_length(), table.path_length());  // the run-out segment
}

TEST(ArcLength, TheTableIsTheSameForAnyNumberOfThreads) {
  // Enough segments that 2 and 3 workers are used (a thread takes at least 2048 segments).
  const auto spline = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(7000, 2, 5)), {});
  const ArcLengthTable<2> one(spline, 1);
  for (unsigned threads : {2u, 3u, 0u}) {
    const ArcLengthTable<2> many(spline, threads);
    ASSERT_EQ(many.panel_count(), one.panel_count());
    for (std::size_t p = 0; p < one.panel_count(); ++p) {
      ASSERT_EQ(many.panel_segment(p), one.panel_segment(p));
      ASSERT_EQ(many.panel_start(p), one.panel_start(p));
      ASSERT_EQ(many.panel_length(p), one.panel_length(p));  // the same sums in the same order
    }
    for (std::size_t i = 0; i <= spline.segments().size(); ++i) ASSERT_EQ(many.first_panel(i), one.first_panel(i));
    EXPECT_EQ(many.path_length(), one.path_length());
  }
}

// A long segment (parameter length near 1e148) on a path that turns back: the speed minimum
// (a stop) must be found where it is. Its search once worked in t, where the higher
// coefficients (a3 ~ 1/h^2) underflowed, and the table was off by 1e-6 (found by fuzzing).
TEST(ArcLength, LongSegmentsFindTheirStops) {
  const std::vector<Vec2> points{{{0, 0}}, {{-9.8683e148, 0}}, {{-3.8548e146, 0}}, {{-9.6735e148, 0}}, {{0, 0}}};
  FitOptions<2> options;
  options.end = EndCondition::not_a_knot;
  const auto spline = fit_cubic_spline<2>(points, options);
  const ArcLengthTable<2> table(spline);
  // Independent of the panels and of Gauss–Legendre: adaptive Simpson in long double on the
  // same cubics, at the table's claimed accuracy.
  const auto ref = reference::from_segments(spline.segments(), 2);
  const reference::ArcLengthAlong along(ref, 1e-17L);
  for (std::size_t i = 0; i < spline.segments().size(); ++i) {
    const double r = static_cast<double>(along.segment_length(i));
    EXPECT_NEAR(table.segment_length(i), r, arc_length_relative_accuracy * r) << "segment " << i + 1;
  }
  EXPECT_TRUE(table.unresolved_segments().empty());
}

// A segment whose refinement stops at a cap is listed, never silently taken as accurate: with
// no halving allowed, exactly the segments the default table refines further are listed, and
// the others keep their lengths bitwise.
TEST(ArcLength, SegmentsStoppedAtTheCapAreListed) {
  const auto spline = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(40, 2, 5)), {});
  const ArcLengthTable<2> full(spline);
  EXPECT_TRUE(full.unresolved_segments().empty());
  for (const ArcLengthLimits limits : {ArcLengthLimits{0, 4096}, ArcLengthLimits{60, 1}}) {
    const ArcLengthTable<2> capped(spline, 1, limits);
    const auto listed = capped.unresolved_segments();
    EXPECT_FALSE(listed.empty());
    EXPECT_TRUE(std::is_sorted(listed.begin(), listed.end()));
    const auto panels = [](const ArcLengthTable<2>& t, std::size_t i) { return t.first_panel(i + 1) - t.first_panel(i); };
    for (std::size_t i = 0; i < spline.segments().size(); ++i) {
      const bool is_listed = std::find(listed.begin(), listed.end(), i) != listed.end();
      if (is_listed) EXPECT_GT(panels(full, i), panels(capped, i)) << "segment " << i + 1;
      else EXPECT_EQ(capped.segment_length(i), full.segment_length(i)) << "segment " << i + 1;
    }
  }
}
