// The README's accuracy claims, each at the tolerance it states, against an independent
// reference: adaptive Simpson with Richardson's correction in long double (tests/reference.hpp)
// on the library's own spline, so that only the quadrature and the placement are under test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "splinepace/arc_length.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/rules.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

// The reference's accuracy: 1e-17 of each segment (long double has 64-bit significands, about
// 1e-19; 1e-17 keeps Simpson's recursion clear of its rounding), far below every claim here.
constexpr long double kReferenceRel = 1e-17L;

template <int D>
reference::Spline reference_of(const CubicSpline<D>& spline) {
  return reference::from_segments(spline.segments(), D);
}

template <int D>
CubicSpline<D> walk(std::size_t n, unsigned seed) {
  return fit_cubic_spline<D>(test::to_vecs<D>(reference::random_walk(n, D, seed)), {});
}

/// The benchmarks' case, a 10^4-point walk, with the reference's segment lengths (the costly
/// part, about a second): built once for the tests that use it.
struct BenchmarkWalk {
  CubicSpline<2> spline = walk<2>(10000, 42);
  ArcLengthTable<2> table{spline};
  reference::Spline ref = reference_of(spline);
  reference::ArcLengthAlong along{ref, kReferenceRel};

  static BenchmarkWalk& get() {
    static BenchmarkWalk w;
    return w;
  }
};

}  // namespace

// README: "segment lengths are accurate to about 1e-14 relative" (arc_length_relative_accuracy),
// each a sum of its own panels: on a 10^4-point walk (the benchmarks' size), every one.
TEST(Accuracy, SegmentLengthsAreWithin1e14RelativeOnA10000PointWalk) {
  const BenchmarkWalk& w = BenchmarkWalk::get();
  const CubicSpline<2>& spline = w.spline;
  const ArcLengthTable<2>& table = w.table;
  const reference::ArcLengthAlong& along = w.along;
  double worst = 0.0;
  std::size_t worst_at = 0;
  for (std::size_t i = 0; i < spline.segments().size(); ++i) {
    const double r = static_cast<double>(along.segment_length(i));
    const double rel = std::fabs(table.segment_length(i) - r) / r;
    if (rel > worst) worst = rel, worst_at = i;
  }
  EXPECT_LE(worst, arc_length_relative_accuracy) << "segment " << worst_at + 1;
  RecordProperty("worst_relative_error", test::sci(worst));
  EXPECT_TRUE(table.unresolved_segments().empty());
  // The path's length, a compensated sum of the panels: to a few ulps of L (4: the sum's own
  // rounding, one per panel length's last bit at most, is far below).
  const double L = table.path_length();
  EXPECT_NEAR(L, static_cast<double>(along.total()), 4 * test::ulp(L));
}

// README: the exact method lands every sample "at its target arc length to rounding (a few ulps
// of L)". On the benchmarks' walk at their M = 10^6 (a step of 1e-4 L), every 10th sample of the
// batch the command uses is checked: within 4 ulps of L, which is also 1e-9 of a step.
TEST(Accuracy, ExactBatchIsWithinFourUlpsOfLAtTheBenchmarksScale) {
  const BenchmarkWalk& w = BenchmarkWalk::get();
  const ArcLengthTable<2>& table = w.table;
  const double L = table.path_length();
  const std::size_t m = 1000000;
  const auto targets = map_to_targets(uniform_positions(m), L);
  std::vector<Sample<2>> out(m);
  place_exact_sorted<2>(table, targets, out);
  reference::ArcLengthAlong along = w.along;  // a copy: its march starts at the path's start
  const double tolerance = 4 * test::ulp(L);
  ASSERT_LT(tolerance, 1e-9 * L / static_cast<double>(m - 1));
  double worst = 0.0;
  for (std::size_t k = 0; k < m; k += 10) {
    const double s = static_cast<double>(along.at(out[k].segment, out[k].t));
    worst = std::max(worst, std::fabs(s - targets[k]));
    ASSERT_NEAR(s, targets[k], tolerance) << "sample " << k + 1;
  }
  RecordProperty("worst_ulps_of_L", test::sci(worst / test::ulp(L)));
}

// README: the fast method puts every sample within its estimated error bound (error_bound()) of the target. Dense
// placements (2 * 10^5 samples each) on random curves at random tolerances, every sample
// checked against the reference; the curves' seeds come from a generator, not a list.
TEST(Accuracy, FastBoundHoldsAtEverySampleOfDensePlacements) {
  std::mt19937 pick(20261216);
  double margin = 0.0;  // the largest error over its bound, over every sample of every trial
  for (int trial = 0; trial < 4; ++trial) {
    const auto seed = static_cast<unsigned>(pick());
    const std::size_t n = 20 + pick() % 200;
    const double tolerance = std::pow(10.0, -3.0 - static_cast<double>(pick() % 7));  // 1e-3 .. 1e-9 of a step
    const bool three = trial % 2 == 1;
    const std::size_t m = 200000;
    const auto check = [&](const auto& spline) {
      constexpr int D = std::decay_t<decltype(spline)>::dimension;
      const ArcLengthTable<D> table(spline);
      const double L = table.path_length();
      const FastInverse<D> inverse(table, tolerance * L / static_cast<double>(m - 1));
      const auto targets = map_to_targets(uniform_positions(m), L);
      std::vector<Sample<D>> out(m);
      inverse.place_sorted(targets, out);
      const auto ref = reference_of(spline);
      reference::ArcLengthAlong along(ref, kReferenceRel);
      const double bound = inverse.error_bound();
      for (std::size_t k = 0; k < m; ++k) {
        const double s = static_cast<double>(along.at(out[k].segment, out[k].t));
        ASSERT_LE(std::fabs(s - targets[k]), bound)
            << "seed " << seed << ", " << n << " points, tolerance " << tolerance << ", sample " << k + 1;
        margin = std::max(margin, std::fabs(s - targets[k]) / bound);
      }
    };
    if (three) check(walk<3>(n, seed));
    else check(walk<2>(n, seed));
  }
  RecordProperty("largest_error_over_bound", test::sci(margin));
}
