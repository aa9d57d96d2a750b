// Frames through the job layer (what the command, Python and the web page run): the columns, their
// independence from the count, the rule and the thread count, sign continuity, the bad values.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "job_support.hpp"
#include "splinepace/error.hpp"

using namespace splinepace;
using ::testing::HasSubstr;
using test::Recorder;

namespace {

Recorder run(const PointData& points, const job::OptionList& options) {
  Recorder r;
  (void)job::run_sample(test::spec_of(options), points, r);
  return r;
}

/// The rotation between unit quaternions a and b, in radians (either sign): 4 asin(|a - b| / 2)
/// for the nearer sign (not an acos of their dot product, which loses half the digits).
double apart(const Recorder& a, std::size_t i, const Recorder& b, std::size_t j) {
  double minus = 0.0, plus = 0.0;
  for (const job::Column c : {job::Column::qw, job::Column::qx, job::Column::qy, job::Column::qz}) {
    const double p = a.values.at(c)[i], q = b.values.at(c)[j];
    minus += (p - q) * (p - q);
    plus += (p + q) * (p + q);
  }
  return 4.0 * std::asin(std::min(1.0, 0.5 * std::sqrt(std::min(minus, plus))));
}

}  // namespace

// The frame at an arc length is the same for 50 and 4901 samples, and for the ease rule and a
// positions rule at the same places, to 1e-10 rad: it depends on the place, not on the samples.
TEST(JobFrames, TheFrameAtAPlaceDoesNotDependOnTheSamples) {
  const PointData points = test::walk(30, 3, 5);
  for (const char* mode : {"rmf", "frenet", "up:0,0,1"}) {
    // Sample k of 50 lies where sample 1 + 100 (k - 1) of 4901 does.
    const Recorder few = run(points, {{"count", "50"}, {"frame", mode}});
    const Recorder many = run(points, {{"count", "4901"}, {"frame", mode}});
    for (std::size_t k = 0; k < 50; ++k) EXPECT_LT(apart(few, k, many, 100 * k), 1e-10) << mode << " sample " << k + 1;
    const Recorder eased = run(points, {{"count", "50"}, {"frame", mode}, {"rule", "ease"}, {"ease", "ease-in-out"}});
    // The eased samples' places, sampled again by a positions rule at exactly those fractions.
    const std::vector<double>& s = eased.values.at(job::Column::s);
    NumberColumn column;
    for (const double v : s) column.values.push_back(v / s.back());
    job::SampleSpec spec = test::spec_of({{"count", "50"}, {"frame", mode}});
    spec.rule = job::PositionsRule{column};
    Recorder again;
    (void)job::run_sample(spec, points, again);
    for (std::size_t k = 0; k < 50; ++k) EXPECT_LT(apart(eased, k, again, k), 1e-10) << mode << " sample " << k + 1;
  }
}

// Quaternions are unit ones and sign-continuous (q_k . q_(k-1) > 0) on a dense run, for every
// thread count bitwise the same.
TEST(JobFrames, QuaternionsAreSignContinuousAndThreadIndependent) {
  const PointData points = test::walk(40, 3, 8);
  const Recorder one = run(points, {{"count", "20000"}, {"frame", "rmf"}, {"threads", "1"}, {"roll-expr", "90*s"}});
  const Recorder two = run(points, {{"count", "20000"}, {"frame", "rmf"}, {"threads", "2"}, {"roll-expr", "90*s"}});
  for (const job::Column c : {job::Column::qw, job::Column::qx, job::Column::qy, job::Column::qz})
    EXPECT_TRUE(test::bitwise_equal(one.values.at(c), two.values.at(c)));
  const auto& w = one.values.at(job::Column::qw);
  const auto& x = one.values.at(job::Column::qx);
  const auto& y = one.values.at(job::Column::qy);
  const auto& z = one.values.at(job::Column::qz);
  for (std::size_t k = 0; k < w.size(); ++k) {
    ASSERT_NEAR(w[k] * w[k] + x[k] * x[k] + y[k] * y[k] + z[k] * z[k], 1.0, 1e-12);
    if (k > 0) {
      ASSERT_GT(w[k] * w[k - 1] + x[k] * x[k - 1] + y[k] * y[k - 1] + z[k] * z[k - 1], 0.0) << k;
    }
  }
}

// A roll of R degrees turns the up about the tangent by R against the unrolled frame.
TEST(JobFrames, RollTurnsTheUpAboutTheTangent) {
  const PointData points = test::walk(12, 3, 2);
  const Recorder plain = run(points, {{"count", "200"}, {"frame", "rmf"}, {"frame-vectors", "true"}});
  const Recorder rolled = run(points, {{"count", "200"}, {"frame", "rmf"}, {"frame-vectors", "true"}, {"roll-expr", "30"}});
  for (std::size_t k = 0; k < 200; ++k) {
    double c = 0.0;
    for (const job::Column a : {job::Column::ux, job::Column::uy, job::Column::uz})
      c += plain.values.at(a)[k] * rolled.values.at(a)[k];
    EXPECT_NEAR(std::acos(std::min(1.0, c)), 30.0 * 3.14159265358979323846 / 180.0, 1e-12) << k;
  }
}

// 2D: the heading is the tangent's angle, continuous along a path that winds round twice.
TEST(JobFrames, TheHeadingIsContinuousIn2D) {
  PointData spiral;
  spiral.source = "spiral";
  spiral.dimension = 2;
  for (int k = 0; k <= 40; ++k) {
    const double u = 4 * 3.14159265358979323846 * k / 40, r = 1 + 0.1 * u;
    spiral.coords.insert(spiral.coords.end(), {r * std::cos(u), r * std::sin(u)});
    spiral.lines.push_back(static_cast<std::size_t>(k) + 1);
  }
  const Recorder r = run(spiral, {{"count", "2000"}, {"frame", "rmf"}});
  const auto& h = r.values.at(job::Column::heading);
  for (std::size_t k = 1; k < h.size(); ++k) ASSERT_LT(std::fabs(h[k] - h[k - 1]), 0.05) << k;
  EXPECT_NEAR(h.back() - h.front(), 4 * 3.14159265358979323846, 0.3);  // two turns (and the ends' tilt)
}

TEST(JobFrames, BadFrameOptionsAreRefusedWithTheReason) {
  const auto refused = [](const job::OptionList& o, const char* why) {
    EXPECT_THAT([&] { (void)test::spec_of(o); }, ThrowsMessage<Error>(HasSubstr(why)));
  };
  refused({{"count", "5"}, {"frame", "twisty"}}, "is not one of rmf, frenet, up:X,Y,Z");
  refused({{"count", "5"}, {"frame", "up:0,0,0"}}, "zero length");
  refused({{"count", "5"}, {"frame", "up:0,1"}}, "give X,Y,Z");
  refused({{"count", "5"}, {"frame", "rmf"}, {"up", "0,0,0"}}, "zero length");
  refused({{"count", "5"}, {"frame", "frenet"}, {"up", "0,0,1"}}, "needs --frame rmf");
  refused({{"count", "5"}, {"axes", "x:forward,z:up"}}, "needs --frame");
  refused({{"count", "5"}, {"frame-vectors", "true"}}, "needs --frame");
  refused({{"count", "5"}, {"frame", "rmf"}, {"axes", "x:forward,x:up"}}, "the same axis");
  refused({{"count", "5"}, {"frame", "rmf"}, {"axes", "x:forward,-x:up"}}, "the same axis");
  refused({{"count", "5"}, {"frame", "rmf"}, {"axes", "x:forward,z:up,y:side"}}, "left-handed");
  refused({{"count", "5"}, {"frame", "rmf"}, {"axes", "x:forward,z:forward"}}, "named twice");
  refused({{"count", "5"}, {"frame", "rmf"}, {"axes", "w:forward,z:up"}}, "AXIS:ROLE");
  refused({{"count", "5"}, {"frame", "rmf"}, {"method", "paper"}}, "needs --method exact or fast");
  refused({{"count", "5"}, {"frame", "frenet"}, {"closed-twist", "keep"}}, "needs --frame rmf");
  // 2D takes the heading only; a roll that is not finite names its place.
  Recorder sink;
  EXPECT_THAT([&] { (void)job::run_sample(test::spec_of({{"count", "5"}, {"frame", "rmf"}, {"frame-vectors", "true"}}), test::walk(5, 2, 1), sink); },
              ThrowsMessage<Error>(HasSubstr("for 3D paths")));
  EXPECT_THAT([&] { (void)job::run_sample(test::spec_of({{"count", "5"}, {"frame", "rmf"}, {"roll-expr", "1/(s-s)"}}), test::walk(5, 3, 1), sink); },
              ThrowsMessage<Error>(HasSubstr("--roll-expr is not finite")));
  EXPECT_TRUE(sink.columns.empty()) << "nothing reached the sink";
}

// The input's roll column: per data point, linear in arc length between them. A constant column
// is the same bank as the constant expression; a column that grows by 30 degrees a point gives
// at each knot its own value; one with the expression, or on a 2D path, is refused.
TEST(JobFrames, ARollColumnBanksTheFramesLinearlyInArcLength) {
  PointData points = test::walk(8, 3, 4);
  const job::OptionList options{{"count", "400"}, {"frame", "rmf"}, {"frame-vectors", "true"}};
  const Recorder plain = run(points, options);
  points.roll.assign(points.size(), 30.0);
  const Recorder column = run(points, options);
  job::OptionList with_expr = options;
  with_expr.emplace_back("roll-expr", "30");
  points.roll.clear();
  const Recorder expr = run(points, with_expr);
  for (const job::Column c : {job::Column::ux, job::Column::uy, job::Column::uz})
    for (std::size_t k = 0; k < 400; ++k) ASSERT_NEAR(column.values.at(c)[k], expr.values.at(c)[k], 1e-15);
  // Growing roll: at sample k the up is the plain one turned by the interpolated angle.
  for (std::size_t i = 0; i < points.size(); ++i) points.roll.push_back(30.0 * static_cast<double>(i));
  const Recorder growing = run(points, options);
  const job::Path path(points, test::spec_of(options).fit, 1);
  path.visit([&](const auto& f) {
    if constexpr (std::decay_t<decltype(f.spline)>::dimension == 3) {
      const auto lengths = f.table.knot_lengths();
      for (std::size_t k = 0; k < 400; ++k) {
        const std::size_t i = static_cast<std::size_t>(growing.values.at(job::Column::segment)[k]) - 1;
        const double s = growing.values.at(job::Column::s)[k];
        const double want = 30.0 * (static_cast<double>(i) + (s - lengths[i]) / (lengths[i + 1] - lengths[i]));
        double c = 0.0;
        for (const job::Column a : {job::Column::ux, job::Column::uy, job::Column::uz})
          c += plain.values.at(a)[k] * growing.values.at(a)[k];
        // The angle between the ups (unsigned, so compared below 180 degrees, the first 6 knots).
        if (want < 170.0) {
          ASSERT_NEAR(std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / 3.14159265358979323846, want, 1e-6) << k;
        }
      }
    }
  });
  EXPECT_THAT([&] { (void)run(points, with_expr); }, ThrowsMessage<Error>(HasSubstr("two rolls")));
  PointData flat = test::walk(5, 2, 1);
  flat.roll.assign(flat.size(), 1.0);
  EXPECT_THAT([&] { (void)run(flat, {{"count", "5"}}); }, ThrowsMessage<Error>(HasSubstr("for 3D paths")));
}
