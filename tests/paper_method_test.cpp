#include "splinepace/paper_method.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "splinepace/curvature_rule.hpp"
#include "splinepace/error.hpp"
#include "splinepace/rules.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

struct Figure8 {
  CubicSpline<2> spline;
  ArcLengthTable<2> table;
  Figure8() : spline(fit()), table(spline) {}
  static CubicSpline<2> fit() {
    FitOptions<2> o;
    o.extra = ExtraPoint::last;
    return fit_cubic_spline<2>(test::figure8(), o);
  }
};

// paper-notes.md §4 gives 3 significant digits; the issue asks for 1 % relative.
void expect_within_1pct(double got, double want, const char* what) {
  EXPECT_NEAR(got, want, 0.01 * std::fabs(want)) << what;
}

}  // namespace

TEST(PaperMethod, FigureEightReproducesTheReferenceTable) {
  const Figure8 f;
  struct Row {
    std::size_t m;
    double overshoot, max_rel, rms, max_dist, mid;
  };
  // paper-notes.md §4 (an independent implementation of the same reading).
  const Row rows[] = {{41, 4.58e-2, 0.785, 0.175, 6.46, 0.527},   {100, 2.65e-3, 0.175, 0.031, 1.52, -1},
                      {1000, -7.8e-5, 0.0136, 0.0033, 0.108, -1}, {10000, -1.41e-4, 0.00138, 0.00032, 0.0103, -1},
                      {101, -8.5e-4, 0.079, 0.025, 1.01, 0.055},  {1001, -1.1e-4, 0.0134, 0.0033, 0.102, 0.0022},
                      {10001, -1.41e-4, 0.00138, 0.00032, 0.0102, 3.1e-4}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.m);
    const auto u = uniform_positions(r.m);
    const PaperResult res = place_paper(f.table, u);
    const PaperAccuracy acc = paper_accuracy(f.table, u, res);
    // The table's overshoots carry 2-3 digits; 1e-5 absolute covers the rounding of -1.1e-4.
    EXPECT_NEAR(res.raw_end_overshoot, r.overshoot, std::max(0.01 * std::fabs(r.overshoot), 1e-5));
    // RMS values are printed with 2 digits (0.031, 0.0033, 0.00032): half a unit of the last digit.
    expect_within_1pct(acc.max_rel_spacing_error, r.max_rel, "max spacing error");
    EXPECT_NEAR(acc.rms_rel_spacing_error, r.rms, 0.5 * std::pow(10.0, std::floor(std::log10(r.rms)) - 1)) << "rms";
    expect_within_1pct(acc.max_distance_to_exact, r.max_dist, "max distance");
    if (r.mid > 0) {
      const double mid = norm(res.samples[r.m / 2].point);  // the crossing is (0, 0)
      EXPECT_NEAR(mid, r.mid, std::max(0.01 * r.mid, 0.5e-4)) << "mid sample";
    }
    EXPECT_EQ(res.samples.back().point, (Vec2{{0, 0}}));  // sent to P19 exactly
    EXPECT_EQ(res.stats.extrapolated, 0u);
  }
}

TEST(PaperMethod, FigureEight41WalkStatistics) {
  const Figure8 f;
  const PaperResult res = place_paper(f.table, uniform_positions(41));
  // paper-notes.md: the raw last sample lands at tau = 630 inside the extra segment (P19 is
  // at 602, the extra segment ends at 649), and 2 samples collapse onto data points.
  EXPECT_NEAR(res.raw_end_tau, 630.0, 0.5);
  EXPECT_EQ(res.stats.on_data_point, 2u);
  EXPECT_EQ(res.stats.steps + res.stats.on_data_point, 40u);
  EXPECT_EQ(res.stats.x_steps + res.stats.y_steps, res.stats.steps);
  EXPECT_EQ(res.stats.fallbacks, 0u);
  EXPECT_NEAR(res.total_length, 609.3852, 5e-5);  // the polyline axis
}

TEST(PaperMethod, OptionsBehaveAsTheNotesSay) {
  const Figure8 f;
  const auto u = uniform_positions(41);
  auto mid_offset = [&](const PaperOptions& o) { return norm(place_paper(f.table, u, o).samples[20].point); };
  PaperOptions linear;
  linear.carry = Carry::linear;
  EXPECT_NEAR(mid_offset(linear), 0.83, 0.01);  // paper-notes §4: carry=linear, #21 off by 0.83
  PaperOptions index;
  index.correction = Correction::index;
  EXPECT_NEAR(paper_accuracy(f.table, u, place_paper(f.table, u, index)).max_rel_spacing_error, 0.82, 0.01);
  PaperOptions none;
  none.correction = Correction::none;
  const PaperResult raw = place_paper(f.table, u, none);
  EXPECT_NEAR(norm(raw.samples[20].point), 14.3, 0.1);  // without correction: 14.3 off
  EXPECT_NEAR(raw.samples.back().tau - f.spline.path_end(), 28.0, 0.5);
  // The gradient variants agree with each other to 1e-13 (paper-notes §4).
  PaperOptions local, param;
  local.gradient = Gradient::implicit_local;
  param.gradient = Gradient::parametric;
  const PaperResult a = place_paper(f.table, u), b = place_paper(f.table, u, local), c = place_paper(f.table, u, param);
  for (std::size_t k = 0; k < 41; ++k) {
    EXPECT_NEAR(a.samples[k].tau, b.samples[k].tau, 1e-10);
    EXPECT_NEAR(a.samples[k].tau, c.samples[k].tau, 1e-10);
  }
  // The exact length axis removes the polyline's -1.41e-4 end error (paper-notes §4).
  PaperOptions exact;
  exact.length = LengthAxis::exact;
  EXPECT_LT(std::fabs(place_paper(f.table, uniform_positions(1000), exact).raw_end_overshoot), 5e-5);
}

TEST(PaperMethod, FallsBackWhereTheImplicitFormVanishes) {
  // Collinear equally spaced points: every segment has a3 = b3 = 0, so F is identically 0.
  std::vector<Vec2> pts;
  for (int i = 0; i < 5; ++i) pts.push_back({{1.0 * i, 2.0 * i}});
  FitOptions<2> o;
  o.extra = ExtraPoint::reflect;
  const auto s = fit_cubic_spline<2>(pts, o);
  const ArcLengthTable<2> t(s);
  const PaperResult res = place_paper(t, uniform_positions(9));
  EXPECT_GT(res.stats.fallbacks, 0u);
  for (std::size_t k = 0; k < 9; ++k) EXPECT_NEAR(res.samples[k].s, t.path_length() * static_cast<double>(k) / 8.0, 1e-9 * t.path_length());
}

TEST(PaperMethod, ExtrapolatesPastTheLastSegmentWithoutAnExtraPoint) {
  // A quarter circle from 45 degrees without an additional point, on the exact length
  // axis: the first-order steps overshoot P_n (the tangent turns toward the 45-degree
  // switch), so the walk runs on the last cubic past its end, and counts it.
  const double pi = std::acos(-1.0);
  std::vector<Vec2> pts;
  for (int i = 0; i <= 4; ++i) pts.push_back({{std::cos(pi / 4 + pi / 2 * i / 4), std::sin(pi / 4 + pi / 2 * i / 4)}});
  const auto s = fit_cubic_spline<2>(pts, {});
  const ArcLengthTable<2> t(s);
  PaperOptions o;
  o.length = LengthAxis::exact;
  const PaperResult res = place_paper(t, uniform_positions(5), o);
  ASSERT_GT(res.raw_end_tau, s.path_end());
  EXPECT_GT(res.stats.extrapolated, 0u);
  for (const auto& x : res.samples) EXPECT_TRUE(std::isfinite(x.point[0]) && std::isfinite(x.point[1]));
  EXPECT_EQ(res.samples.back().point, s.path_end_point());
}

TEST(PaperMethod, CurvatureRuleFigureFive) {
  // paper-notes §3: by the curvature rule sample 21 is 7.5 off the crossing (paper) and
  // 7.3 (exact); both to the 2 digits given, within 1 % of 7.5.
  const Figure8 f;
  const std::vector<double> u = curvature_positions_polyline(f.spline, 9, 41);
  const PaperResult res = place_paper(f.table, u);
  EXPECT_NEAR(norm(res.samples[20].point), 7.5, 0.075);
  const std::vector<double> s = curvature_positions_exact(f.table, 41);
  const SegmentParam mid = f.table.param_at(s[20]);
  EXPECT_NEAR(norm(f.spline.position(mid.segment, mid.t)), 7.3, 0.075);
  EXPECT_EQ(res.samples.back().point, f.spline.path_end_point());
}

TEST(PaperMethod, IncrementsRuleFigureSix) {
  // Fig. 6: 43 samples with increments |cos(pi i / 21)|; the motion nearly stops where the
  // increments are smallest (i = 10, 11, 31, 32: |cos| ~ 0.075).
  const Figure8 f;
  std::vector<double> d;
  for (int i = 1; i <= 42; ++i) d.push_back(std::fabs(std::cos(std::acos(-1.0) * i / 21.0)));
  const std::vector<double> u = increments_positions(d);
  const PaperResult res = place_paper(f.table, u);
  ASSERT_EQ(res.samples.size(), 43u);
  const double mean = f.table.path_length() / 42.0;
  for (int i : {10, 11, 31, 32}) EXPECT_LT(res.samples[i].s - res.samples[i - 1].s, 0.2 * mean) << i;
  for (int i : {1, 21, 42}) EXPECT_GT(res.samples[i].s - res.samples[i - 1].s, 0.8 * mean) << i;
}

TEST(PaperMethod, RejectsUnusablePositions) {
  const Figure8 f;
  EXPECT_THROW(place_paper(f.table, std::vector<double>{0, 2, 1}), Error);
  EXPECT_THROW(place_paper(f.table, std::vector<double>{1, 1}), Error);
}
