#include "splinepace/frames.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "splinepace/error.hpp"
#include "test_support.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

namespace {

constexpr double kPi = 3.14159265358979323846;

CubicSpline<3> fit3(const std::vector<std::vector<double>>& raw, EndCondition end = EndCondition::natural) {
  FitOptions<3> o;
  o.end = end;
  return fit_cubic_spline<3>(test::to_vecs<3>(raw), o);
}

/// Points on a helix of radius 1 and pitch 2 pi c (c = 0.3), `n` per turn, `turns` turns.
std::vector<std::vector<double>> helix(std::size_t n, double turns) {
  std::vector<std::vector<double>> p;
  const auto total = static_cast<std::size_t>(static_cast<double>(n) * turns);
  for (std::size_t k = 0; k <= total; ++k) {
    const double u = 2 * kPi * static_cast<double>(k) / static_cast<double>(n);
    p.push_back({std::cos(u), std::sin(u), 0.3 * u});
  }
  return p;
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

/// An independent rotation-minimizing frame: RK4 in long double on dU/dt = -(U . T'(t)) T, the
/// definition (U stays normal to T and does not turn about it), with T' from the cubic's
/// derivatives, in adaptive steps.
struct ReferenceRmf {
  using Real = long double;
  using V = std::array<Real, 3>;

  static V derivative(const Segment<3>& seg, Real t, int order) {
    V v{};
    for (std::size_t c = 0; c < 3; ++c) {
      const Real a1 = seg.a[1][c], a2 = seg.a[2][c], a3 = seg.a[3][c];
      v[c] = order == 1 ? (3 * a3 * t + 2 * a2) * t + a1 : 6 * a3 * t + 2 * a2;
    }
    return v;
  }
  static Real dotl(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  /// dU/dt at t: T = P'/|P'|, T' = (P'' - T (T . P'')) / |P'|.
  static V rate(const Segment<3>& seg, Real t, const V& u) {
    const V d1 = derivative(seg, t, 1), d2 = derivative(seg, t, 2);
    const Real speed = std::sqrt(dotl(d1, d1));
    V tan, dt;
    for (std::size_t c = 0; c < 3; ++c) tan[c] = d1[c] / speed;
    const Real along = dotl(tan, d2);
    for (std::size_t c = 0; c < 3; ++c) dt[c] = (d2[c] - tan[c] * along) / speed;
    const Real k = dotl(u, dt);
    V out;
    for (std::size_t c = 0; c < 3; ++c) out[c] = -k * tan[c];
    return out;
  }
  static V rk4(const Segment<3>& seg, const V& u, Real t, Real h) {
    const auto add = [](const V& a, const V& b, Real f) { return V{a[0] + f * b[0], a[1] + f * b[1], a[2] + f * b[2]}; };
    const V k1 = rate(seg, t, u), k2 = rate(seg, t + h / 2, add(u, k1, h / 2)), k3 = rate(seg, t + h / 2, add(u, k2, h / 2)),
            k4 = rate(seg, t + h, add(u, k3, h));
    V out = u;
    for (std::size_t c = 0; c < 3; ++c) out[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
    return out;
  }
  /// U carried from (segment, t0) to t1 by RK4 with step doubling: a step is kept when two half
  /// steps agree with it to 1e-15 of the segment (over 15 after the correction) (with Richardson's correction),
  /// so the steps shrink where the tangent turns fast (a speed near zero).
  static V carry(const Segment<3>& seg, const V& u, Real t0, Real t1, int depth = 0) {
    const Real h = t1 - t0, mid = t0 + h / 2;
    const V whole = rk4(seg, u, t0, h), halves = rk4(seg, rk4(seg, u, t0, h / 2), mid, h / 2);
    Real diff = 0;
    for (std::size_t c = 0; c < 3; ++c) diff = std::max(diff, std::fabs(whole[c] - halves[c]));
    if (depth >= 4 && (diff <= 1e-15L * h / static_cast<Real>(seg.h) || depth >= 24)) {
      V out;
      for (std::size_t c = 0; c < 3; ++c) out[c] = halves[c] + (halves[c] - whole[c]) / 15;
      return out;
    }
    return carry(seg, carry(seg, u, t0, mid, depth + 1), mid, t1, depth + 1);
  }
};

Vec3 to_vec(const ReferenceRmf::V& v) { return Vec3{{double(v[0]), double(v[1]), double(v[2])}}; }

}  // namespace

// Every mode: orthonormal, right-handed, the tangent the spline's unit derivative.
TEST(Frames, AreOrthonormalWithTheSplinesTangent) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto spline = fit3(reference::random_walk(30, 3, seed));
    const ArcLengthTable<3> table(spline);
    for (const FrameMode mode : {FrameMode::rmf, FrameMode::frenet, FrameMode::up}) {
      FrameOptions o;
      o.mode = mode;
      if (mode == FrameMode::up) o.up = Vec3{{0.0, 0.0, 1.0}};
      const FrameField field(table, o);
      for (int k = 0; k <= 400; ++k) {
        const double s = table.path_length() * k / 400.0;
        const SegmentParam at = table.param_at(s);
        const Frame f = field.at(at, s);
        const Vec3 d = spline.segments()[at.segment].first_derivative(at.t);
        EXPECT_LT(angle_between(f.tangent, d), 1e-12);
        EXPECT_NEAR(norm(f.tangent), 1.0, 1e-12);
        EXPECT_NEAR(norm(f.up), 1.0, 1e-12);
        EXPECT_NEAR(dot(f.tangent, f.up), 0.0, 1e-12);
        const Vec3 side = cross(f.tangent, f.up);
        EXPECT_LT(norm(side - f.side), 1e-12);
      }
    }
  }
}

// The rotation-minimizing frame against an independent RK4 solution of its defining equation,
// at 1e-9 rad (the default accuracy), on a helix and on a random walk.
TEST(Frames, RotationMinimizingFrameMatchesAnIndependentSolution) {
  for (const auto& raw : {helix(16, 3.0), reference::random_walk(25, 3, 7)}) {
    const auto spline = fit3(raw);
    const ArcLengthTable<3> table(spline);
    const FrameField field(table, {});
    const Frame first = field.at({0, 0.0}, 0.0);
    ReferenceRmf::V u{first.up[0], first.up[1], first.up[2]};
    double worst = 0.0;
    for (std::size_t i = 0; i < spline.path_segment_count(); ++i) {
      const Segment<3>& seg = spline.segments()[i];
      for (int q = 1; q <= 4; ++q) {  // inside the segment and at its end
        const double t = seg.h * q / 4.0;
        const Vec3 want = to_vec(ReferenceRmf::carry(seg, u, 0, t));
        const Frame f = field.at({i, t}, table.length_at(SegmentParam{i, t}));
        worst = std::max(worst, angle_between(f.up, want));
        if (std::getenv("DBG")) std::printf("seg %zu q %d err %.3g\n", i, q, angle_between(f.up, want));
      }
      u = ReferenceRmf::carry(seg, u, 0, seg.h);
    }
    EXPECT_LT(worst, 1e-9) << "estimated " << field.report().estimated_error << " steps " << field.report().grid_steps;
    EXPECT_LT(field.report().estimated_error, 1e-9);
  }
}

// The grid's error falls with the fourth power of its step (double reflection is fourth order).
TEST(Frames, TheTransportIsFourthOrder) {
  const auto spline = fit3(helix(8, 2.0));
  const ArcLengthTable<3> table(spline);
  const FrameField truth(table, {FrameMode::rmf, std::nullopt, ClosedTwist::keep, 1e-13});
  const auto end_error = [&](double accuracy) {
    const FrameField f(table, {FrameMode::rmf, std::nullopt, ClosedTwist::keep, accuracy});
    const SegmentParam end{spline.path_segment_count() - 1, spline.segments()[spline.path_segment_count() - 1].h};
    const double s = table.path_length();
    return std::pair{angle_between(f.at(end, s).up, truth.at(end, s).up), static_cast<double>(f.report().grid_steps)};
  };
  const auto [e1, n1] = end_error(1e-4);
  const auto [e2, n2] = end_error(1e-7);
  ASSERT_GT(n2, n1);
  const double order = std::log(e1 / e2) / std::log(n2 / n1);
  EXPECT_GT(order, 3.5);
  EXPECT_LT(order, 4.5);
}

// On a planar curve the rotation-minimizing frame's up is the plane's normal: +Z by default in
// the plane z = 1, and the given up in a tilted plane.
TEST(Frames, OnAPlanarCurveTheUpIsThePlanesNormal) {
  std::vector<std::vector<double>> flat, tilted;
  const Vec3 n = Vec3{{1.0, -2.0, 2.0}} * (1.0 / 3.0);
  const Vec3 e1 = Vec3{{2.0, 2.0, 1.0}} * (1.0 / 3.0), e2 = cross(n, e1);
  for (const auto& p : reference::random_walk(20, 2, 3)) {
    flat.push_back({p[0], p[1], 1.0});
    const Vec3 q = e1 * p[0] + e2 * p[1];
    tilted.push_back({q[0], q[1], q[2]});
  }
  const auto check = [](const std::vector<std::vector<double>>& raw, const Vec3& normal) {
    const auto spline = fit3(raw);
    const ArcLengthTable<3> table(spline);
    FrameOptions o;
    o.up = normal;
    const FrameField field(table, o);
    for (int k = 0; k <= 300; ++k) {
      const double s = table.path_length() * k / 300.0;
      EXPECT_LT(angle_between(field.at(table.param_at(s), s).up, normal), 1e-12) << k;
    }
  };
  check(flat, Vec3{{0.0, 0.0, 1.0}});
  check(tilted, n);
}

// A closed loop: the raw seam angle is reported and, distributed in arc length, the frame
// closes on itself; on the anchors' loop the seam converges to its 57.06 degrees.
TEST(Frames, AClosedLoopClosesWithItsSeamAngleDistributed) {
  std::vector<std::vector<double>> loop;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    const double u = 2 * kPi * k / n;
    loop.push_back({std::cos(u) + 0.3 * std::cos(2 * u), std::sin(u), 0.5 * std::sin(2 * u) + 0.2 * std::cos(3 * u)});
  }
  const auto spline = fit3(loop, EndCondition::periodic);
  const ArcLengthTable<3> table(spline);
  const FrameField distributed(table, {});
  ASSERT_TRUE(distributed.report().seam_angle.has_value());
  EXPECT_NEAR(std::fabs(*distributed.report().seam_angle) * 180 / kPi, 57.06249, 1e-3);
  const std::size_t last = spline.path_segment_count() - 1;
  const SegmentParam end{last, spline.segments()[last].h};
  const double L = table.path_length();
  EXPECT_LT(angle_between(distributed.at(end, L).up, distributed.at({0, 0.0}, 0.0).up), 1e-12);
  const FrameField kept(table, {FrameMode::rmf, std::nullopt, ClosedTwist::keep});
  EXPECT_NEAR(angle_between(kept.at(end, L).up, kept.at({0, 0.0}, 0.0).up), std::fabs(*kept.report().seam_angle), 1e-9);
}

// Up mode through a vertical stretch: no NaN, no jump beyond what the curve's own turning
// explains (twice the largest curvature times the spacing), and the stretch is reported. (A
// path that crosses the up vector sideways, over the pole, turns the up by the azimuth it sweeps
// within the stretch: that is the projection's own jump, spread over the stretch.)
TEST(Frames, AnUpVectorSurvivesAVerticalStretch) {
  // Up a wall and over: the middle climbs 0.015 in x per unit of height (0.86 degrees from
  // vertical, within the 1 degree cone); far along the top the path turns sideways, so it is
  // not planar (a natural spline's sideways motion decays by about 0.27 a segment back towards
  // the wall). The second wall leans back past the vertical: the path passes over the up vector
  // and the projection flips there.
  for (const double lean : {0.015, -0.02}) {
    std::vector<std::vector<double>> raw{{0, 0, 0}, {1.2, 0, 0.3}, {1.8, 0, 0.9}};
    for (int k = 0; k <= 6; ++k) raw.push_back({2.0 + lean * k * 0.5, 0, 1.6 + 0.5 * k});
    raw.push_back({2.3, 0, 5.2});
    raw.push_back({3.1, 0, 5.6});
    for (int k = 1; k <= 8; ++k) raw.push_back({3.1 + k, k > 6 ? 0.5 * (k - 6) : 0.0, 5.7});
    const auto spline = fit3(raw);
    const ArcLengthTable<3> table(spline);
    FrameOptions o;
    o.mode = FrameMode::up;
    o.up = Vec3{{0.0, 0.0, 1.0}};
    const FrameField field(table, o);
    EXPECT_GE(field.report().up_transport_stretches, 1u);
    const int m = 20000;
    const double ds = table.path_length() / m;
    double kappa_max = 0.0;
    for (int k = 0; k <= 10 * m; ++k)  // ten times denser than the samples: the peaks between them
      kappa_max = std::max(kappa_max, curvature(spline, table.param_at(std::min(ds * k / 10, table.path_length()))));
    Vec3 previous{};
    for (int k = 0; k <= m; ++k) {
      const double s = std::min(ds * k, table.path_length());
      const Frame f = field.at(table.param_at(s), s);
      ASSERT_TRUE(all_finite(f.up) && all_finite(f.side));
      if (k > 0) {
        ASSERT_LE(angle_between(f.up, previous), 2 * kappa_max * ds + 1e-12) << "lean " << lean << ", sample " << k;
      }
      previous = f.up;
    }
    // Away from the wall the frame is the projection again: at the path's end.
    const double L = table.path_length();
    const Frame end = field.at(table.param_at(L), L);
    EXPECT_LT(angle_between(end.up, Vec3{{0, 0, 1}} - end.tangent * end.tangent[2]), 1e-12) << lean;
  }
}

TEST(Frames, BadOptionsAreRefused) {
  const auto spline = fit3(reference::random_walk(5, 3, 1));
  const ArcLengthTable<3> table(spline);
  EXPECT_THAT([&] { FrameField(table, {FrameMode::up, std::nullopt}); }, ThrowsMessage<Error>(HasSubstr("needs an up vector")));
  EXPECT_THAT([&] { FrameField(table, {FrameMode::rmf, Vec3{}}); }, ThrowsMessage<Error>(HasSubstr("not zero")));
  EXPECT_THAT([&] { FrameField(table, {FrameMode::rmf, Vec3{{NAN, 0, 1}}}); }, ThrowsMessage<Error>(HasSubstr("finite")));
  EXPECT_THROW(FrameField(table, {FrameMode::rmf, std::nullopt, ClosedTwist::keep, 0.5}), Error);
}

// The quaternion takes the local axes to the frame, is a unit one, and with the Unity axes
// (z forward, y up) takes +z to the tangent and +y to the up.
TEST(Frames, QuaternionsRotateTheLocalAxesOntoTheFrame) {
  const auto spline = fit3(reference::random_walk(12, 3, 4));
  const ArcLengthTable<3> table(spline);
  const FrameField field(table, {});
  const auto rotate = [](const Quaternion& q, const Vec3& v) {
    const Vec3 u{{q.x, q.y, q.z}};
    return v + cross(u, cross(u, v) + v * q.w) * 2.0;
  };
  for (const auto& [forward, up] : {std::pair{Vec3{{1, 0, 0}}, Vec3{{0, 0, 1}}}, std::pair{Vec3{{0, 0, 1}}, Vec3{{0, 1, 0}}},
                                    std::pair{Vec3{{0, 0, -1}}, Vec3{{0, 1, 0}}}}) {
    for (int k = 0; k <= 200; ++k) {
      const double s = table.path_length() * k / 200.0;
      const Frame f = field.at(table.param_at(s), s);
      const Quaternion q = frame_quaternion(f, forward, up);
      EXPECT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1.0, 1e-12);
      EXPECT_LT(norm(rotate(q, forward) - f.tangent), 1e-12);
      EXPECT_LT(norm(rotate(q, up) - f.up), 1e-12);
    }
  }
}

// A rotation-minimizing frame has no twist: between consecutive samples the up turns about the
// tangent only by what the discrete steps leave, which falls at least as the square of the
// spacing (here: halving the spacing divides the largest twist by at least 4).
TEST(Frames, TheTwistBetweenSamplesFallsAsTheSpacingSquared) {
  const auto spline = fit3(reference::random_walk(20, 3, 11));
  const ArcLengthTable<3> table(spline);
  const FrameField field(table, {});
  const auto largest_twist = [&](int m) {
    double worst = 0.0;
    Frame previous = field.at({0, 0.0}, 0.0);
    for (int k = 1; k <= m; ++k) {
      const double s = std::min(table.path_length() * k / m, table.path_length());
      const Frame f = field.at(table.param_at(s), s);
      // The previous up carried by the smallest rotation taking the previous tangent to this one.
      const Vec3 axis = cross(previous.tangent, f.tangent);
      const double sin_a = norm(axis), cos_a = dot(previous.tangent, f.tangent);
      Vec3 carried = previous.up;
      if (sin_a > 0.0) {
        const Vec3 n = axis * (1.0 / sin_a);
        carried = previous.up * cos_a + cross(n, previous.up) * sin_a + n * (dot(n, previous.up) * (1.0 - cos_a));
      }
      worst = std::max(worst, std::fabs(std::atan2(dot(cross(carried, f.up), f.tangent), dot(carried, f.up))));
      previous = f;
    }
    return worst;
  };
  const double coarse = largest_twist(500), fine = largest_twist(1000);
  EXPECT_GT(coarse, 0.0);
  EXPECT_LE(fine, coarse / 4.0) << "coarse " << coarse << ", fine " << fine;
  RecordProperty("twist_ratio", test::sci(coarse / fine));
}
