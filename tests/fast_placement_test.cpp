#include "splinepace/fast_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "reference.hpp"
#include "splinepace/error.hpp"
#include "splinepace/rules.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

/// Places M uniform targets with the fast method at `relative` of the ideal step and checks,
/// with the exact arc length of each result, that every sample is within the reported bound,
/// and the bound within the tolerance.
template <int D>
void check(const CubicSpline<D>& spline, std::size_t m, double relative) {
  const ArcLengthTable<D> table(spline);
  const double L = table.path_length(), step = L / static_cast<double>(m - 1);
  const FastInverse<D> inverse(table, relative * step);
  EXPECT_LE(inverse.error_bound(), relative * step);
  FastPlacer<D> placer(inverse);
  double worst = 0.0;
  for (std::size_t k = 1; k <= m; ++k) {
    const Sample<D> s = placer.place(uniform_target(k, m, L));
    const double exact = table.length_at(SegmentParam{s.segment, s.t});
    worst = std::max(worst, std::fabs(exact - s.target));
  }
  // The bound is estimated from measurements at build time, with a factor of 2 and the tail:
  // the true error stays below it (and rounding of s itself, a few ulps of L).
  EXPECT_LE(worst, inverse.error_bound() + 8 * DBL_EPSILON * L);
  EXPECT_EQ(placer.place(L).point, spline.path_end_point());
  EXPECT_EQ(placer.place(0.0).point, spline.points()[0]);
}

}  // namespace

TEST(FastPlacement, RandomCurvesStayWithinTheBound) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto s2 = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(200, 2, seed)), {});
    check(s2, 20000, 1e-6);
    check(s2, 2000, 1e-9);
    const auto s3 = fit_cubic_spline<3>(test::to_vecs<3>(reference::random_walk(100, 3, seed)), {});
    check(s3, 10000, 1e-6);
  }
}

TEST(FastPlacement, FigureEightAndOptions) {
  FitOptions<2> o;
  o.extra = ExtraPoint::last;
  check(fit_cubic_spline<2>(test::figure8(), o), 41, 1e-6);
  o.extra = ExtraPoint::none;
  o.end = EndCondition::periodic;
  check(fit_cubic_spline<2>(test::figure8(), o), 1000, 1e-3);
  o.parameterization = Parameterization::uniform;
  check(fit_cubic_spline<2>(test::figure8(), o), 1000, 1e-6);
}

// A tolerance below rounding (1e-12 of the step is a fraction of an ulp of L here), on curves
// whose speed vanishes (a cusp, a straight path turning back): the build stops at what
// rounding allows instead of splitting without end, and its bound still holds.
TEST(FastPlacement, UnreachableTolerancesStopAtRounding) {
  const std::vector<Vec2> cusp{{{0, 0}}, {{1, 1}}, {{0, 0.0001}}, {{-1, 1}}};
  const std::vector<Vec2> back{{{0, 0}}, {{1, 0}}, {{0.5, 0}}, {{2, 0}}};
  for (const auto& points : {cusp, back}) {
    const auto spline = fit_cubic_spline<2>(points, {});
    const ArcLengthTable<2> table(spline);
    const double L = table.path_length(), step = L / 10000;
    const FastInverse<2> inverse(table, 1e-12 * step);
    EXPECT_LT(inverse.piece_count(), 64 * table.panel_count() + 4096);
    EXPECT_TRUE(std::isfinite(inverse.error_bound()));
    EXPECT_LT(inverse.error_bound(), 1e-6 * step);  // far beyond the request, yet close to rounding
    FastPlacer<2> placer(inverse);
    double worst = 0.0;
    for (std::size_t k = 1; k <= 10001; ++k) {
      const Sample<2> s = placer.place(uniform_target(k, 10001, L));
      worst = std::max(worst, std::fabs(table.length_at(SegmentParam{s.segment, s.t}) - s.target));
    }
    EXPECT_LE(worst, inverse.error_bound() + 8 * DBL_EPSILON * L);
  }
}

TEST(FastPlacement, RejectsBadTolerancesAndTargets) {
  const auto spline = fit_cubic_spline<2>(test::figure8(), {});
  const ArcLengthTable<2> table(spline);
  EXPECT_THROW(FastInverse<2>(table, 0.0), Error);
  EXPECT_THROW(FastInverse<2>(table, NAN), Error);
  const FastInverse<2> inverse(table, 1e-3);
  FastPlacer<2> placer(inverse);
  EXPECT_THROW(placer.place(-1.0), Error);
  EXPECT_THROW(placer.place(2 * table.path_length()), Error);
}

TEST(FastPlacement, BatchEqualsOneByOne) {
  const auto spline = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(60, 2, 9)), {});
  const ArcLengthTable<2> table(spline);
  const std::size_t m = 5000;
  const FastInverse<2> inverse(table, 1e-6 * table.path_length() / (m - 1));
  std::vector<double> targets(m);
  for (std::size_t k = 1; k <= m; ++k) targets[k - 1] = uniform_target(k, m, table.path_length());
  std::vector<Sample<2>> batch(m);
  inverse.place_sorted(targets, batch);
  FastPlacer<2> placer(inverse);
  for (std::size_t k = 0; k < m; ++k) {
    const Sample<2> one = placer.place(targets[k]);
    EXPECT_EQ(batch[k].segment, one.segment);
    EXPECT_EQ(batch[k].t, one.t);
    EXPECT_EQ(batch[k].point, one.point);
  }
  EXPECT_EQ(batch.back().point, spline.path_end_point());
  std::vector<double> down{2.0, 1.0};
  std::vector<Sample<2>> two(2);
  EXPECT_THROW(inverse.place_sorted(down, two), Error);
  std::vector<double> outside{-1.0, 1.0};
  EXPECT_THROW(inverse.place_sorted(outside, two), Error);
}
