// Tests of the time-optimal profile (time_optimal.hpp): closed forms, and every limit between
// samples by difference quotients on random curves (a difference quotient is an average of the
// derivative over its window, so it cannot exceed a bound that holds at every instant).
#include "splinepace/time_optimal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <tuple>

#include "splinepace/error.hpp"
#include "splinepace/placement.hpp"
#include "splinepace/rules.hpp"
#include "test_support.hpp"

using namespace splinepace;

namespace {

CubicSpline<2> line(double length) {
  return fit_cubic_spline<2>(test::to_vecs<2>({{0, 0}, {0.5 * length, 0}, {length, 0}}), {});
}

/// The periodic spline through 48 points of a circle of radius r about the origin.
CubicSpline<2> circle(double r) {
  std::vector<std::vector<double>> pts;
  for (int i = 0; i < 48; ++i) pts.push_back({r * std::cos(2 * M_PI * i / 48), r * std::sin(2 * M_PI * i / 48)});
  FitOptions<2> o;
  o.end = EndCondition::periodic;
  return fit_cubic_spline<2>(test::to_vecs<2>(pts), o);
}

TEST(TimeOptimal, StraightLineFromRestToRestIsTheClosedForm) {
  const CubicSpline<2> sp = line(10.0);
  const ArcLengthTable<2> table(sp);
  for (const double v : {1.0, 4.0, 5.0, 20.0}) {
    MachineLimits m;
    m.v_max = v;
    m.a_max = 2.0;
    const TimeOptimalProfile<2> p(table, m);
    const double L = 10.0, A = 2.0;
    const double want = L >= v * v / A ? L / v + v / A : 2.0 * std::sqrt(L / A);
    EXPECT_NEAR(p.duration(), want, 1e-9 * want) << v;
    EXPECT_LE(p.lower_bound(), p.duration());
  }
}

TEST(TimeOptimal, StartAndEndSpeeds) {
  const CubicSpline<2> sp = line(10.0);
  const ArcLengthTable<2> table(sp);
  MachineLimits m;
  m.v_max = 3.0;
  m.a_max = 1.0;
  m.v_start = 1.0;
  m.v_end = 2.0;
  const TimeOptimalProfile<2> p(table, m);
  // Accelerate 1 -> 3 over (9 - 1)/2 = 4, cruise, decelerate 3 -> 2 over (9 - 4)/2 = 2.5.
  const double want = (3.0 - 1.0) / 1.0 + (3.0 - 2.0) / 1.0 + (10.0 - 4.0 - 2.5) / 3.0;
  EXPECT_NEAR(p.duration(), want, 1e-9 * want);
  EXPECT_NEAR(p.at(0.0).speed, 1.0, 1e-12);
  EXPECT_NEAR(p.at(p.duration()).speed, 2.0, 1e-12);
}

TEST(TimeOptimal, ConstantCurvatureCruisesAtTheNormalLimit) {
  // A periodic spline through 48 points of a circle: curvature within 1e-4 of 1/R.
  const double R = 10.0;
  const CubicSpline<2> sp = circle(R);
  const ArcLengthTable<2> table(sp);
  MachineLimits m;
  m.v_max = 100.0;
  m.a_max = 5.0;
  m.a_normal = 2.0;
  m.v_start = m.v_end = 4.4;  // under sqrt(AN R) = 4.47 (at the knots kappa is a little above 1/R)
  const TimeOptimalProfile<2> p(table, m, 2);
  // Cruising at sqrt(AN / kappa) nearly everywhere: T = the integral of sqrt(kappa / AN) ds, which
  // for kappa within 1e-4 of 1/R is within 1e-4 / 2 of 2 L / sqrt(AN R); the accelerations from
  // and to 4.4 (over 0.06 of arc length at a-max 5) add about 1e-5 s of some 28 s.
  const double want = 2.0 * table.path_length() / std::sqrt(2.0 * R);
  EXPECT_NEAR(p.duration(), want, 1e-4 * want);
  EXPECT_LE((p.duration() - p.lower_bound()) / p.duration(), 1e-6);
}

// The same circle started and ended on the limit curve: the optimum rides it all the way (its
// slope, ~0.01, is far within 2 a-max = 10), so T is the integral of sqrt(kappa / AN) ds, which
// the test takes itself (5-point Gauss-Legendre on 16 parts of each segment, exact curvature of
// the spline): to 1e-9, with the gap refined to 1e-10.
TEST(TimeOptimal, CruiseAtTheNormalLimitIsTheIntegralOfTheLimitCurve) {
  const CubicSpline<2> sp = circle(10.0);
  const ArcLengthTable<2> table(sp);
  MachineLimits m;
  m.v_max = 100.0;
  m.a_max = 5.0;
  m.a_normal = 2.0;
  m.gap_tolerance = 1e-10;
  const std::size_t last = sp.path_segment_count() - 1;
  m.v_start = m.v_end = std::min(speed_limit(sp, {0, 0.0}, m), speed_limit(sp, {last, sp.segments()[last].h}, m));
  const TimeOptimalProfile<2> p(table, m);
  const double x[] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  const double w[] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
  double want = 0.0;
  for (std::size_t seg = 0; seg <= last; ++seg) {
    const double h = sp.segments()[seg].h;
    for (int part = 0; part < 16; ++part)
      for (int q = 0; q < 5; ++q) {
        const double t = h * (part + 0.5 + 0.5 * x[q]) / 16;
        const Vec<2> d1 = sp.derivative(seg, t, 1), d2 = sp.derivative(seg, t, 2);
        const double speed = norm(d1), kappa = std::fabs(d1[0] * d2[1] - d1[1] * d2[0]) / (speed * speed * speed);
        want += 0.5 * w[q] * (h / 16) * std::sqrt(kappa / *m.a_normal) * speed;
      }
  }
  EXPECT_NEAR(p.duration(), want, 1e-9 * want);
}

// A straight diagonal at 30 degrees, L = 10, and each per-axis limit binding on it in turn:
//   - velocity: |v T_i| <= X_i binds before v-max 100: the cruise is X_i / |T_i|, reached at
//     a-max 1 and left again (v^2 / A <= L), T = L / v + v;
//   - acceleration: |a_t T_i| <= A_i (a line has no normal part) lets the tangential
//     acceleration reach A_i / |T_i| only, under a-max 10: T = L / V + V / a with V = 2.
TEST(TimeOptimal, EachAxisLimitBinds) {
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), L = 10.0;
  const CubicSpline<2> sp = fit_cubic_spline<2>(test::to_vecs<2>({{0, 0}, {5 * c, 5 * s}, {10 * c, 10 * s}}), {});
  const ArcLengthTable<2> table(sp);
  for (const bool velocity : {true, false})
    for (std::size_t axis = 0; axis < 2; ++axis) {
      MachineLimits m;
      m.v_max = velocity ? 100.0 : 2.0;
      m.a_max = velocity ? 1.0 : 10.0;
      std::vector<double>& limits = velocity ? m.axis_v_max : m.axis_a_max;
      limits = {100.0, 100.0};
      limits[axis] = velocity ? 1.0 : 0.5;
      const TimeOptimalProfile<2> p(table, m);
      const double share = axis == 0 ? c : s;  // |T_i|
      const double want = velocity ? L / (1.0 / share) + 1.0 / share : L / m.v_max + m.v_max / (0.5 / share);
      EXPECT_NEAR(p.duration(), want, 1e-9 * want) << (velocity ? "velocity" : "acceleration") << " axis " << axis;
    }
}

// The limit curve: v-max on a line; sqrt(AN / kappa) on a circle, and sqrt(A_y / |c_y|) for the
// y axis's acceleration at its top (c = -N kappa there), with kappa and c from the segment's
// derivatives; an axis limit X / |T_x| on a diagonal; off the spline, an error.
TEST(TimeOptimal, SpeedLimitIsTheLimitCurve) {
  const CubicSpline<2> straight = line(10.0);
  MachineLimits m;
  m.v_max = 3.0;
  m.a_max = 1.0;
  EXPECT_EQ(speed_limit(straight, {0, 2.5}, m), 3.0);
  const double R = 10.0;
  const CubicSpline<2> round = circle(R);
  m.v_max = 100.0;
  m.a_normal = 2.0;
  // At the knot at 90 degrees, (0, R): the curvature and c from the segment's derivatives
  // (the spline's own, a little above 1/R at a knot: within 2e-3 of it).
  const Segment<2>& seg = round.segments()[12];
  const Vec2 d1 = seg.first_derivative(0.0), d2 = seg.second_derivative(0.0);
  const double speed = std::hypot(d1[0], d1[1]);
  const double kappa = std::fabs(d1[0] * d2[1] - d1[1] * d2[0]) / (speed * speed * speed);
  const double cy = (d2[1] - d1[1] * (d1[0] * d2[0] + d1[1] * d2[1]) / (speed * speed)) / (speed * speed);
  ASSERT_NEAR(kappa, 1.0 / R, 2e-3 / R);
  const SegmentParam top{12, 0.0};
  EXPECT_NEAR(speed_limit(round, top, m), std::sqrt(2.0 / kappa), 1e-12 * std::sqrt(2.0 * R));
  m.a_normal = 1e9;
  m.axis_a_max = {1e9, 0.5};
  EXPECT_NEAR(speed_limit(round, top, m), std::sqrt(0.5 / std::fabs(cy)), 1e-12 * std::sqrt(0.5 * R));
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const CubicSpline<2> diagonal = fit_cubic_spline<2>(test::to_vecs<2>({{0, 0}, {5 * c, 5 * s}, {10 * c, 10 * s}}), {});
  MachineLimits d;
  d.v_max = 100.0;
  d.a_max = 1.0;
  d.axis_v_max = {1.0, 100.0};
  EXPECT_NEAR(speed_limit(diagonal, {1, 1.0}, d), 1.0 / c, 1e-12);
  EXPECT_THROW(speed_limit(diagonal, {7, 0.0}, d), Error);
}

TEST(TimeOptimal, LimitsHoldBetweenSamplesOnRandomCurves) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<std::vector<double>> pts{{0, 0}};
    for (int i = 1; i < 30; ++i) pts.push_back({pts.back()[0] + 2 + u(rng), pts.back()[1] + 2 * u(rng)});
    const CubicSpline<2> sp = fit_cubic_spline<2>(test::to_vecs<2>(pts), {});
    const ArcLengthTable<2> table(sp);
    MachineLimits m;
    m.v_max = 3.0;
    m.a_max = 2.0;
    m.a_normal = 1.5;
    m.axis_v_max = {2.8, 1.5};
    const TimeOptimalProfile<2> p(table, m);
    // Samples at 1 kHz: speeds from chords over time, per axis, and second differences.
    const double dt = 1e-3;
    std::vector<Vec<2>> at;
    for (double t = 0; t < p.duration(); t += dt) {
      const SegmentParam sp_at = table.param_at(std::min(p.at(t).s, table.path_length()));
      at.push_back(sp.position(sp_at.segment, sp_at.t));
    }
    for (std::size_t k = 1; k < at.size(); ++k) {
      const Vec<2> d = at[k] - at[k - 1];
      EXPECT_LE(norm(d) / dt, m.v_max * (1 + 1e-9));
      EXPECT_LE(std::fabs(d[0]) / dt, m.axis_v_max[0] * (1 + 1e-9));
      EXPECT_LE(std::fabs(d[1]) / dt, m.axis_v_max[1] * (1 + 1e-9));
    }
    // The tangential acceleration from the profile's own speed, by differences.
    for (double t = dt; t + dt < p.duration(); t += dt)
      EXPECT_LE(std::fabs(p.at(t + dt).speed - p.at(t).speed) / dt, *m.a_max * (1 + 1e-9));
  }
}

// With a jerk limit, a straight line from rest to rest that cruises (V/A >= A/J, and the cruise
// lasts at least A/J) is the classical S-curve: T = L/V + V/A + A/J, the jerk reaching J.
TEST(TimeOptimal, StraightLineWithAJerkLimitIsTheSCurve) {
  const CubicSpline<2> sp = line(10.0);
  const ArcLengthTable<2> table(sp);
  for (const auto& [v, a, j] : {std::tuple{2.0, 2.0, 4.0}, std::tuple{1.0, 0.5, 1.0}, std::tuple{3.0, 1.5, 10.0}}) {
    MachineLimits m;
    m.v_max = v;
    m.a_max = a;
    m.j_max = j;
    const TimeOptimalProfile<2> p(table, m);
    const double L = 10.0, want = L / v + v / a + a / j;
    EXPECT_NEAR(p.duration(), want, 1e-9 * want) << v << " " << a << " " << j;
    EXPECT_NEAR(p.free_duration(), L / v + v / a, 1e-9 * want);
    EXPECT_NEAR(p.jerk_window(), a / j, 1e-12);
    const auto peaks = p.peaks();
    EXPECT_NEAR(peaks.jerk.value, j, 1e-9 * j);
    EXPECT_NEAR(peaks.accel.value, a, 1e-9 * a);
    EXPECT_NEAR(peaks.speed.value, v, 1e-9 * v);
    EXPECT_EQ(p.at(0.0).accel, 0.0);
    EXPECT_EQ(p.at(p.duration()).s, L);
  }
}

/// The jerk-limited motion starts and ends at its speeds with no acceleration, and takes no less
/// than the J-free optimum.
void expect_ends(const TimeOptimalProfile<2>& p, double v_start, double v_end) {
  EXPECT_NEAR(p.at(0.0).speed, v_start, 1e-12);
  EXPECT_NEAR(p.at(0.0).accel, 0.0, 1e-12);
  EXPECT_NEAR(p.at(0.0).s, 0.0, 1e-12);
  EXPECT_NEAR(p.at(p.duration() * (1 - 1e-15)).speed, v_end, 1e-9);
  EXPECT_GE(p.duration(), p.free_duration());
}

// Start and end speeds with a jerk limit: the ends as above, the jerk within J throughout
// (second differences of the speed at 1 kHz).
TEST(TimeOptimal, JerkLimitedStartAndEndSpeeds) {
  const CubicSpline<2> sp = line(10.0);
  const ArcLengthTable<2> table(sp);
  MachineLimits m;
  m.v_max = 3.0;
  m.a_max = 1.0;
  m.j_max = 2.0;
  m.v_start = 1.0;
  m.v_end = 0.5;
  const TimeOptimalProfile<2> p(table, m);
  expect_ends(p, 1.0, 0.5);
  const double dt = 1e-3, speed_rounding = 2 * 2.2e-16 * (10.0 / p.jerk_window() + m.v_max);  // as below
  for (double t = dt; t + dt < p.duration(); t += dt) {
    const double second = std::fabs(p.at(t + dt).speed - 2 * p.at(t).speed + p.at(t - dt).speed) / (dt * dt);
    EXPECT_LE(second, *m.j_max * (1 + 1e-9) + 4 * speed_rounding / (dt * dt)) << t;
  }
  // Two laps of a closed circle, through the seam at speed: the ends as above, the peaks of the
  // normal acceleration and the jerk within their limits.
  const CubicSpline<2> ring = circle(10.0);
  const ArcLengthTable<2> ring_table(ring);
  MachineLimits r;
  r.v_max = 5.0;
  r.a_max = 1.0;
  r.a_normal = 0.8;
  r.j_max = 0.7;
  r.v_start = 0.5;
  r.v_end = 0.25;
  const TimeOptimalProfile<2> q(ring_table, r, 2);
  expect_ends(q, 0.5, 0.25);
  EXPECT_LE(q.peaks().jerk.value, 0.7 * (1 + 1e-12));
  EXPECT_LE(q.peaks().a_normal.value, 0.8 * (1 + 1e-9));
  EXPECT_GT(q.peaks().speed.value, 2.0) << "at speed through the seam";
}

// The profile as a rule's Motion, placed like any other: at --fps, times k / F and the last at
// T; with a count, evenly over T; each sample where the profile says, at its speed.
TEST(TimeOptimal, LimitsMotionIsARuleLikeTheOthers) {
  const CubicSpline<2> sp = line(10.0);
  const ArcLengthTable<2> table(sp);
  MachineLimits m;
  m.v_max = 2.0;
  m.a_max = 0.5;
  const TimeOptimalProfile<2> p(table, m);  // T = 10/2 + 2/0.5 = 9
  const Motion at_fps = limits_motion(table, m, TimeGrid{3.0, std::nullopt});
  ASSERT_EQ(at_fps.size(), 28u);  // 0, 1/3, ..., 26/3, then 9
  EXPECT_EQ(at_fps.time[27], p.duration());
  EXPECT_DOUBLE_EQ(at_fps.time[26], 26.0 / 3.0);
  EXPECT_EQ(at_fps.fraction[27], 1.0);
  const auto samples = place_exact(table, map_to_targets(at_fps.fraction, table.path_length()));
  for (std::size_t k = 0; k < at_fps.size(); ++k) {
    const auto state = p.at(at_fps.time[k]);
    EXPECT_NEAR(samples[k].s, state.s, 1e-12 * 10.0) << k;
    EXPECT_NEAR(at_fps.rate[k], state.speed * p.duration() / 10.0, 1e-12) << k;
  }
  const Motion even = limits_motion(p, TimeGrid{std::nullopt, 10});
  ASSERT_EQ(even.size(), 10u);
  EXPECT_DOUBLE_EQ(even.time[3], 3.0);
  EXPECT_EQ(even.time[9], p.duration());
  for (const TimeGrid bad : {TimeGrid{}, TimeGrid{3.0, 10}, TimeGrid{std::nullopt, 1}, TimeGrid{0.0, std::nullopt},
                             TimeGrid{-2.0, std::nullopt}})
    EXPECT_THROW((void)limits_motion(p, bad), Error);
}

TEST(TimeOptimal, BadLimitsAreRefused) {
  const CubicSpline<2> sp = line(10.0);
  const ArcLengthTable<2> table(sp);
  MachineLimits m;
  m.v_max = 0.0;
  m.a_max = 1.0;
  EXPECT_THROW(TimeOptimalProfile<2>(table, m), Error);
  m.v_max = 1.0;
  m.a_max.reset();
  EXPECT_THROW(TimeOptimalProfile<2>(table, m), Error);
  m.a_max = -1.0;
  EXPECT_THROW(TimeOptimalProfile<2>(table, m), Error);
  m.a_max = 1.0;
  m.v_start = 2.0;  // above v-max at the start
  EXPECT_THROW(TimeOptimalProfile<2>(table, m), Error);
  m.v_start = 0.0;
  m.axis_v_max = {1.0};  // one value for two axes
  EXPECT_THROW(TimeOptimalProfile<2>(table, m), Error);
  m.axis_v_max.clear();
  for (const double j : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    m.j_max = j;
    EXPECT_THROW(TimeOptimalProfile<2>(table, m), Error) << j;
  }
  // A start speed the S-curve cannot hold: its cruise at V0 would need more path than there is
  // before the motion must brake to the end's rest.
  m.j_max = 0.1;
  m.v_start = 1.0;
  try {
    (void)TimeOptimalProfile<2>(table, m);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::computation_failed);
    EXPECT_NE(std::string(e.what()).find("--v-start"), std::string::npos) << e.what();
  }
}

}  // namespace

// Every limit, the per-axis accelerations included, between samples on random curves in 2D and
// 3D: at 1 kHz, chord speeds (total and per axis) within the speed limits, changes of the speed
// within a-max, and per axis the second difference of the position over equal steps within
// its acceleration limit (an average of the acceleration over two steps). Feasibility does not
// depend on how close T is to the optimum, so the gap is 1e-3 here (the axis accelerations
// converge at first order: 1e-6 takes seconds). Besides the 1e-9 of rounding, positions rounded
// to 16 ulps of their size move a second difference by 4 x that / dt^2.
template <int D>
void check_every_limit_between_samples(std::uint64_t seed, std::optional<double> jerk = std::nullopt) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2; ++trial) {
    std::vector<std::vector<double>> pts{std::vector<double>(D, 0.0)};
    for (int i = 1; i < 12; ++i) {
      std::vector<double> p = pts.back();
      p[0] += 2 + u(rng);
      for (int c = 1; c < D; ++c) p[c] += 2 * u(rng);
      pts.push_back(p);
    }
    const CubicSpline<D> sp = fit_cubic_spline<D>(test::to_vecs<D>(pts), {});
    const ArcLengthTable<D> table(sp);
    MachineLimits m;
    m.v_max = 3.0;
    m.a_max = 2.0;
    m.a_normal = 1.5;
    m.axis_v_max.assign(D, 2.0);
    m.axis_v_max[1] = 1.5;
    m.axis_a_max.assign(D, 1.2);
    m.axis_a_max[0] = 0.9;
    m.gap_tolerance = 1e-3;
    m.j_max = jerk;
    const TimeOptimalProfile<D> p(table, m);
    if (jerk) {
      MachineLimits free = m;
      free.j_max.reset();
      const double T_free = TimeOptimalProfile<D>(table, free).duration();
      EXPECT_GE(p.duration(), T_free);
      EXPECT_EQ(p.free_duration(), T_free);
    }
    const double dt = 1e-3;
    double scale = 0.0;
    std::vector<Vec<D>> at;
    for (double t = 0; t < p.duration(); t += dt) {
      const SegmentParam q = table.param_at(std::min(p.at(t).s, table.path_length()));
      at.push_back(sp.position(q.segment, q.t));
      for (int c = 0; c < D; ++c) scale = std::max(scale, std::fabs(at.back()[c]));
    }
    ASSERT_GT(at.size(), 1000u);
    const double rounding = 4 * 16 * 2.2e-16 * scale / (dt * dt);
    std::size_t binding = 0;  // steps where some axis acceleration is within 1% of its limit
    for (std::size_t k = 1; k < at.size(); ++k) {
      const Vec<D> d = at[k] - at[k - 1];
      EXPECT_LE(norm(d) / dt, m.v_max * (1 + 1e-9));
      for (int c = 0; c < D; ++c) EXPECT_LE(std::fabs(d[c]) / dt, m.axis_v_max[c] * (1 + 1e-9)) << c;
      if (k + 1 == at.size()) continue;
      bool near = false;
      for (int c = 0; c < D; ++c) {
        const double second = std::fabs(at[k + 1][c] - 2 * at[k][c] + at[k - 1][c]) / (dt * dt);
        EXPECT_LE(second, m.axis_a_max[c] * (1 + 1e-9) + rounding) << "axis " << c << " step " << k;
        near = near || second > 0.99 * m.axis_a_max[c];
      }
      binding += near;
    }
    // The jerk-limited motion keeps the axis accelerations a little under their limits (the
    // range it keeps must stay open at the caps): there the jerk is what binds.
    if (!jerk) {
      EXPECT_GT(binding, 10u) << "an axis acceleration limit binds somewhere";
    }
    std::size_t jerk_binding = 0;
    for (double t = dt; t + dt < p.duration(); t += dt) {
      EXPECT_LE(std::fabs(p.at(t + dt).speed - p.at(t).speed) / dt, *m.a_max * (1 + 1e-9));
      if (!jerk) continue;
      // The second difference of the speed: an average of the jerk over two steps. The speed
      // is a difference of arc lengths over the window: each off by 2 ulps of the length over
      // the window, so the second difference by 4 x that / dt^2.
      const double second = std::fabs(p.at(t + dt).speed - 2 * p.at(t).speed + p.at(t - dt).speed) / (dt * dt);
      const double speed_rounding = 2 * 2.2e-16 * (table.path_length() / p.jerk_window() + m.v_max);
      EXPECT_LE(second, *jerk * (1 + 1e-9) + 4 * speed_rounding / (dt * dt)) << t;
      jerk_binding += second > 0.99 * *jerk;
    }
    if (jerk) {
      EXPECT_GT(jerk_binding, 10u) << "the jerk limit binds somewhere";
    }
  }
}

TEST(TimeOptimal, EveryLimitHoldsBetweenSamplesOnRandomCurves2D) { check_every_limit_between_samples<2>(5); }
TEST(TimeOptimal, EveryLimitHoldsBetweenSamplesOnRandomCurves3D) { check_every_limit_between_samples<3>(6); }
TEST(TimeOptimal, EveryLimitAndTheJerkHoldBetweenSamplesOnRandomCurves2D) { check_every_limit_between_samples<2>(7, 1.5); }
TEST(TimeOptimal, EveryLimitAndTheJerkHoldBetweenSamplesOnRandomCurves3D) { check_every_limit_between_samples<3>(8, 1.5); }
