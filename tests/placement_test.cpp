#include "splinepace/placement.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <iterator>
#include <random>

#include "splinepace/error.hpp"
#include "splinepace/fast_placement.hpp"
#include "splinepace/rules.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

// Done-when criterion of the core issue: positions within 1e-9 of the coordinate scale of
// an independent spline, s within 1e-9 L of independent quadrature. We aim (and test) for
// 1e-12: positions carry the fit's rounding (~1e-13 of the scale, see cubic_spline_test)
// and s the quadrature's (1e-14 L).
constexpr double kPosRel = 1e-12;
constexpr double kLenRel = 1e-12;

template <int D>
void check_random_curve(unsigned seed, Parameterization p, EndCondition e, std::size_t count) {
  const auto raw = reference::random_walk(10 + seed % 7, D, seed, 2.0);
  FitOptions<D> o;
  o.parameterization = p;
  o.end = e;
  std::vector<double> st, et;
  if (e == EndCondition::clamped) {
    Vec<D> a, b;
    for (std::size_t c = 0; c < D; ++c) a[c] = 1.0 - static_cast<double>(c), b[c] = 0.5 * static_cast<double>(c) + 0.2;
    o.start_tangent = a;
    o.end_tangent = b;
    for (std::size_t c = 0; c < D; ++c) st.push_back(a[c]), et.push_back(b[c]);
  }
  const auto s = fit_cubic_spline<D>(test::to_vecs<D>(raw), o);
  const ArcLengthTable<D> table(s);
  const double L = table.path_length();
  const auto targets = map_to_targets(uniform_positions(count), L);
  const auto samples = place_exact(table, targets);
  const auto ref = reference::fit(raw, static_cast<reference::Param>(p), static_cast<reference::Ends>(e), st, et);
  const double ref_L = static_cast<double>(reference::arc_length_to(ref, static_cast<long double>(s.path_end())));
  ASSERT_NEAR(L, ref_L, kLenRel * ref_L);
  double prev_s = -1;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample<D>& x = samples[k];
    for (std::size_t c = 0; c < D; ++c) ASSERT_TRUE(std::isfinite(x.point[c]));
    // Position against the independent spline at the same tau.
    const auto [seg, t] = ref.locate(static_cast<long double>(x.tau));
    for (int c = 0; c < D; ++c)
      ASSERT_NEAR(x.point[static_cast<std::size_t>(c)], static_cast<double>(ref.value(c, seg, t)), kPosRel * s.scale())
          << "sample " << k + 1;
    // Arc length to the sample by independent quadrature against the target.
    const double ref_s = static_cast<double>(reference::arc_length_to(ref, static_cast<long double>(x.tau)));
    ASSERT_NEAR(ref_s, targets[k], kLenRel * L) << "seed " << seed << " sample " << k + 1;
    ASSERT_NEAR(x.s, ref_s, kLenRel * L);
    ASSERT_GT(x.s, prev_s);  // monotone arc length
    prev_s = x.s;
  }
  // First sample is P_1, last is P_n exactly (P_1 for a closed curve).
  EXPECT_EQ(samples.front().point, s.points()[0]);
  EXPECT_EQ(samples.back().point, s.path_end_point());
  EXPECT_EQ(samples.back().s, L);
}

}  // namespace

TEST(PlaceExact, RandomCurves2DMatchIndependentReference) {
  unsigned seed = 100;
  for (auto p : {Parameterization::chord, Parameterization::centripetal, Parameterization::uniform})
    for (auto e : {EndCondition::natural, EndCondition::clamped, EndCondition::periodic, EndCondition::not_a_knot})
      check_random_curve<2>(seed++, p, e, 57);
}

TEST(PlaceExact, RandomCurves3DMatchIndependentReference) {
  unsigned seed = 200;
  for (auto p : {Parameterization::chord, Parameterization::centripetal, Parameterization::uniform})
    for (auto e : {EndCondition::natural, EndCondition::clamped, EndCondition::periodic, EndCondition::not_a_knot})
      check_random_curve<3>(seed++, p, e, 23);
}

TEST(PlaceExact, TwoSamplesAreTheEnds) {
  check_random_curve<2>(7, Parameterization::chord, EndCondition::natural, 2);
}

TEST(PlaceExact, DenseSamplingHasEqualSpacing) {
  const auto s = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(50, 2, 9)), {});
  const ArcLengthTable<2> table(s);
  const std::size_t M = 20001;
  ExactPlacer<2> placer(table);
  const double L = table.path_length(), step = L / (M - 1);
  double max_err = 0;
  for (std::size_t k = 1; k <= M; ++k) {
    const Sample<2> x = placer.place(uniform_target(k, M, L));
    // Recompute s at the sample independently of the march: the table's own s(tau).
    max_err = std::max(max_err, std::fabs(table.length_at(SegmentParam{x.segment, x.t}) - x.target));
  }
  EXPECT_LT(max_err / step, 1e-9);
}

TEST(PlaceExact, TargetsInAnyOrder) {
  const auto s = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(20, 2, 10)), {});
  const ArcLengthTable<2> table(s);
  ExactPlacer<2> placer(table);
  const double L = table.path_length();
  for (double f : {0.9, 0.1, 0.5, 0.49, 0.95, 0.0, 1.0, 0.3}) {
    const Sample<2> x = placer.place(f * L);
    EXPECT_NEAR(table.length_at(SegmentParam{x.segment, x.t}), f * L, 1e-13 * L) << f;
  }
  EXPECT_THROW(placer.place(-1.0), Error);
  EXPECT_THROW(placer.place(L * 1.5), Error);
  EXPECT_THROW(placer.place(NAN), Error);
}

TEST(PlaceExact, FigureEightMiddleSampleIsNearTheCrossing) {
  FitOptions<2> o;
  o.extra = ExtraPoint::last;
  const auto s = fit_cubic_spline<2>(test::figure8(), o);
  const ArcLengthTable<2> table(s);
  const auto samples = place_exact(table, map_to_targets(uniform_positions(41), table.path_length()));
  // paper-notes.md §4: the exact L/2 is 4.5e-4 from the crossing P10 = (0, 0).
  EXPECT_NEAR(norm(samples[20].point), 4.5e-4, 0.5e-4);
  EXPECT_EQ(samples.back().point, (Vec2{{0, 0}}));
}


TEST(PlaceExact, HugeCoordinatesConvergeToo) {
  // Found by fuzzing: at coordinates ~1e231 a convergence test in absolute units overflowed
  // to inf <= inf and stopped Newton early. Every sample must sit on its target whatever the
  // scale: s measured again from the table, to 1e-12 of L.
  // Curves from 1e-150 to 1e150 in every parameterization (beyond, fit_cubic_spline refuses).
  for (const double scale : {1e-150, 1.0, 3e149}) {
    std::vector<Vec2> pts{{{0, 0}}, {{3.1 * scale, 1e-77 * scale}}, {{0, 0.5 * scale}}, {{-2 * scale, 2 * scale}}};
    FitOptions<2> o;
    o.extra = ExtraPoint::reflect;
    const auto spline = fit_cubic_spline<2>(pts, o);
    const ArcLengthTable<2> table(spline);
    const double L = table.path_length();
    const auto samples = place_exact(table, map_to_targets(uniform_positions(65), L));
    for (const auto& s : samples)
      EXPECT_NEAR(table.length_at(SegmentParam{s.segment, s.t}), s.target, 1e-12 * L) << scale;
    o.parameterization = Parameterization::uniform;
    const auto uniform = fit_cubic_spline<2>(pts, o);
    const ArcLengthTable<2> uniform_table(uniform);
    for (const auto& s : place_exact(uniform_table, map_to_targets(uniform_positions(65), uniform_table.path_length())))
      EXPECT_NEAR(uniform_table.length_at(SegmentParam{s.segment, s.t}), s.target, 1e-12 * uniform_table.path_length());
  }
  // Beyond 1e150 (or below 1e-150) the data is refused.
  for (const double scale : {3.1e231, 3.1e-161}) {
    std::vector<Vec2> out_of_range{{{0, 0}}, {{scale, 0}}, {{0, 0.5 * scale}}};
    EXPECT_THROW(fit_cubic_spline<2>(out_of_range), Error);
  }
}

TEST(PlaceExact, ParallelAgreesWithSequential) {
  const auto spline = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(300, 2, 4)), {});
  const ArcLengthTable<2> table(spline);
  const std::size_t m = 50000;
  const auto targets = map_to_targets(uniform_positions(m), table.path_length());
  const auto seq = place_exact(table, targets);
  for (unsigned threads : {1u, 2u, 3u}) {
    std::vector<Sample<2>> par(m);
    place_exact_parallel<2>(table, targets, par, threads);
    for (std::size_t k = 0; k < m; ++k) {
      // Each range starts its march afresh, so only rounding may differ.
      ASSERT_NEAR(par[k].s, seq[k].s, 1e-12 * table.path_length()) << k;
      ASSERT_LT(norm(par[k].point - seq[k].point), 1e-9) << k;
    }
    EXPECT_EQ(par.back().point, spline.path_end_point());
  }
  std::vector<Sample<2>> wrong(3);
  EXPECT_THROW(place_exact_parallel<2>(table, targets, wrong), Error);
  std::vector<double> bad(10000, 2 * table.path_length());
  std::vector<Sample<2>> out(bad.size());
  EXPECT_THROW(place_exact_parallel<2>(table, bad, out, 2), Error);
}

namespace {

/// Dense targets (hundreds per panel, so the batch path of place_exact_sorted runs) against
/// the one-at-a-time march and the independent long-double reference.
template <int D>
void check_batch_against_march_and_reference(unsigned seed, std::size_t points, std::size_t count) {
  const auto raw = reference::random_walk(points, D, seed, 2.0);
  const auto spline = fit_cubic_spline<D>(test::to_vecs<D>(raw), {});
  const ArcLengthTable<D> table(spline);
  const double L = table.path_length(), step = L / static_cast<double>(count - 1);
  const auto targets = map_to_targets(uniform_positions(count), L);
  std::vector<Sample<D>> batch(count);
  place_exact_sorted<D>(table, targets, batch);
  ExactPlacer<D> march(table);
  const auto ref = reference::fit(raw, reference::Param::chord, reference::Ends::natural, {}, {});
  for (std::size_t k = 0; k < count; ++k) {
    const Sample<D> m = march.place(targets[k]);
    // Both are exact to rounding: the parameters agree to rounding of the knot values, and
    // s at the batch's parameter (the table's 8-point rule from the panel start, another path
    // than the batch's) is the target to a few ulps of L.
    ASSERT_EQ(batch[k].segment, m.segment) << k;
    ASSERT_NEAR(batch[k].t, m.t, 64 * DBL_EPSILON * std::max(1.0, spline.knots().back())) << k;
    const double s_at = table.length_at(SegmentParam{batch[k].segment, batch[k].t});
    ASSERT_LE(std::fabs(s_at - targets[k]), 8 * DBL_EPSILON * L) << k;
    ASSERT_LE(std::fabs(batch[k].s - s_at), 8 * DBL_EPSILON * L) << k;
    EXPECT_EQ(batch[k].target, targets[k]);
    if (k % 1999 == 0) {
      // The independent reference (adaptive Simpson in long double, ~1e-13 of L): the
      // issue's criterion is 1e-9 of the ideal step.
      const double ref_s = static_cast<double>(reference::arc_length_to(ref, static_cast<long double>(batch[k].tau)));
      ASSERT_LE(std::fabs(ref_s - targets[k]), std::max(1e-9 * step, 1e-12 * L)) << k;
    }
  }
  EXPECT_EQ(batch.front().point, spline.points()[0]);
  EXPECT_EQ(batch.back().point, spline.path_end_point());
}

}  // namespace

TEST(PlaceExactSorted, DenseTargetsAgreeWithTheMarchAndTheReference) {
  check_batch_against_march_and_reference<2>(7, 40, 20000);
  check_batch_against_march_and_reference<2>(8, 200, 30000);
  check_batch_against_march_and_reference<3>(9, 40, 20000);
}

TEST(PlaceExactSorted, EveryRuleAndTheFallbacks) {
  // Uneven targets (ease, accel from rest: dense at one end, sparse at the other), a cusp
  // (zero speed inside the path) and huge coordinates (squares out of range) take the
  // march for part of the targets; all must sit on their targets.
  std::vector<Vec2> cusp{{{0, 0}}, {{1, 1}}, {{2, 0}}, {{1, 1}}, {{0, 2}}};
  const auto huge = test::to_vecs<2>(reference::random_walk(30, 2, 3, 2.0));
  std::vector<Vec2> scaled;
  for (const auto& p : huge) scaled.push_back(p * 1e149);
  for (const auto& pts : {cusp, scaled, test::to_vecs<2>(reference::random_walk(50, 2, 5, 2.0))}) {
    const auto spline = fit_cubic_spline<2>(pts, {});
    const ArcLengthTable<2> table(spline);
    const double L = table.path_length();
    for (int rule = 0; rule < 2; ++rule) {
      std::vector<double> targets(5000);
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const double x = static_cast<double>(k) / static_cast<double>(targets.size() - 1);
        targets[k] = L * (rule == 0 ? x * x : 0.5 - 0.5 * std::cos(3.14159265358979323846 * x));
      }
      targets.back() = L;
      std::vector<Sample<2>> out(targets.size());
      place_exact_sorted<2>(table, targets, out);
      double prev = -1;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        ASSERT_NEAR(table.length_at(SegmentParam{out[k].segment, out[k].t}), targets[k], 1e-12 * L) << k;
        ASSERT_GE(out[k].s, prev);
        prev = out[k].s;
      }
    }
  }
}

TEST(PlaceExactSorted, RefusesDecreasingTargetsAndAWrongSize) {
  const auto spline = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(10, 2, 1, 2.0)), {});
  const ArcLengthTable<2> table(spline);
  std::vector<double> down{0.0, 2.0, 1.0};
  std::vector<Sample<2>> out(3);
  EXPECT_THROW(place_exact_sorted<2>(table, down, out), Error);
  std::vector<double> beyond{0.0, 2 * table.path_length()};
  std::vector<Sample<2>> two(2);
  EXPECT_THROW(place_exact_sorted<2>(table, beyond, two), Error);
  EXPECT_THROW(place_exact_sorted<2>(table, down, two), Error);
  // place_exact takes any order and gives the same samples either way.
  const std::vector<double> shuffled{1.0, 0.5, 2.0};
  const auto any = place_exact(table, shuffled);
  EXPECT_NEAR(any[1].s, 0.5, 1e-15);
}

// The batches' check of their targets (one pass on bit patterns, then the exact checks for the
// message) against the plain definition, on targets made to break it every way: below 0, -0,
// past the end, one ulp past it, NaN, infinity, a step back, equal neighbours.
TEST(PlaceSorted, ChecksTargetsAsTheDefinitionDoes) {
  const auto spline = fit_cubic_spline<2>(test::to_vecs<2>(reference::random_walk(12, 2, 3, 2.0)), {});
  const ArcLengthTable<2> table(spline);
  const double L = table.path_length();
  const FastInverse<2> inverse(table, 1e-9 * L);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double odd[] = {-1.0, -0.0, 0.0, L, std::nextafter(L, 2 * L), 2 * L, std::nan(""), -std::nan(""),
                        HUGE_VAL, -HUGE_VAL, -DBL_MIN, DBL_MIN};
  int refused = 0, accepted = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> targets(1 + rng() % 40);
    for (double& t : targets) t = unit(rng) * L;
    std::sort(targets.begin(), targets.end());
    for (int change = static_cast<int>(rng() % 3); change-- > 0;) {
      const std::size_t k = rng() % targets.size();
      targets[k] = rng() % 2 ? odd[rng() % std::size(odd)] : (k > 0 ? targets[k - 1] : 0.0);
    }
    bool ok = true;
    for (std::size_t k = 0; k < targets.size(); ++k)
      ok = ok && targets[k] >= 0.0 && targets[k] <= L && (k == 0 || targets[k] >= targets[k - 1]);
    std::vector<Sample<2>> out(targets.size());
    for (int method = 0; method < 2; ++method) {
      const auto run = [&] {
        if (method == 0) place_exact_sorted<2>(table, targets, out);
        else inverse.place_sorted(targets, out);
      };
      if (ok) {
        ASSERT_NO_THROW(run()) << trial;
        for (std::size_t k = 0; k < targets.size(); ++k) ASSERT_TRUE(std::isfinite(out[k].t)) << trial;
      } else {
        ASSERT_THROW(run(), Error) << trial;
      }
    }
    (ok ? accepted : refused) += 1;
  }
  EXPECT_GT(accepted, 200);  // both kinds well represented
  EXPECT_GT(refused, 200);
  // The messages name what is wrong.
  std::vector<Sample<2>> two(2);
  const std::vector<double> back{1.0, 0.5}, negative{-1.0, 0.5}, nan{0.5, std::nan("")};
  EXPECT_THAT([&] { place_exact_sorted<2>(table, back, two); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("targets must not decrease (target 2)")));
  EXPECT_THAT([&] { place_exact_sorted<2>(table, negative, two); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("target arc length -1.000000 outside [0, ")));
  EXPECT_THAT([&] { place_exact_sorted<2>(table, nan, two); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("target arc length nan outside [0, ")));
  EXPECT_THAT([&] { inverse.place_sorted(back, two); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("targets must be non-decreasing")));
  EXPECT_THAT([&] { inverse.place_sorted(negative, two); },
              ::testing::ThrowsMessage<Error>(::testing::HasSubstr("targets must lie in [0, path length]")));
}
