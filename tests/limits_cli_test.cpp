// The limits rule through the real binary: the closed form of a straight line, the time axis at
// --fps (T the same for every F, the last interval shorter), the summary's limits object, the
// samples' difference quotients within the limits, and the errors of bad limits.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <optional>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace {

std::vector<double> column(const std::vector<std::vector<std::string>>& rows, const std::string& name) {
  std::size_t c = 0;
  while (c < rows[0].size() && rows[0][c] != name) ++c;
  std::vector<double> out;
  for (std::size_t r = 1; r < rows.size(); ++r) out.push_back(std::stod(rows[r].at(c)));
  return out;
}

}  // namespace

TEST_F(Cli, LimitsOnAStraightLineIsTheClosedForm) {
  const std::string in = write("line.csv", "x,y\n0,0\n3,4\n6,8\n");  // L = 10
  const Result r = run({"sample", "--in", in, "--rule", "limits", "--v-max", "2", "--a-max", "0.5", "--fps", "10",
                        "--summary-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double T = j["limits"]["traversal_time"];
  EXPECT_NEAR(T, 10.0 / 2.0 + 2.0 / 0.5, 1e-9 * T);  // L/V + V/A, L >= V^2/A
  EXPECT_LE(j["limits"]["optimality_gap_rel"].get<double>(), 1e-6);
  EXPECT_EQ(j["count"], 91);  // times 0, 0.1, ..., 8.9, then T = 9
}

TEST_F(Cli, LimitsTimeDoesNotDependOnTheFrameRateAndTheSamplesKeepTheLimits) {
  double first = 0.0;
  for (const char* fps : {"20", "50", "137"}) {
    const Result r = run({"sample", "--in", figure8(), "--rule", "limits", "--v-max", "2", "--a-max", "0.05", "--a-normal",
                          "0.01", "--axis-v-max", "1.8,1.5", "--fps", fps, "--columns", "time,x,y,speed,accel"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = csv_rows(r.out);
    const auto t = column(rows, "time"), x = column(rows, "x"), y = column(rows, "y"), v = column(rows, "speed");
    if (first == 0.0) first = t.back();
    EXPECT_NEAR(t.back(), first, 1e-12 * first) << fps;
    const double dt = 1.0 / std::stod(fps);
    for (std::size_t k = 1; k < t.size(); ++k) {
      const double h = t[k] - t[k - 1];
      EXPECT_LE(h, dt + 8 * 2.2e-16 * t[k]);  // k/F and its neighbour, each rounded
      // Chord speeds are averages of the speed over their window: within the limits.
      EXPECT_LE(std::hypot(x[k] - x[k - 1], y[k] - y[k - 1]) / h, 2.0 * (1 + 1e-9));
      EXPECT_LE(std::fabs(x[k] - x[k - 1]) / h, 1.8 * (1 + 1e-9));
      EXPECT_LE(std::fabs(y[k] - y[k - 1]) / h, 1.5 * (1 + 1e-9));
      EXPECT_LE(std::fabs(v[k] - v[k - 1]) / h, 0.05 * (1 + 1e-9));
    }
  }
}

TEST_F(Cli, LimitsSummaryNamesPeaksAndSwitchPoints) {
  const Result r = run({"sample", "--in", figure8(), "--rule", "limits", "--v-max", "2", "--a-max", "0.05", "--a-normal",
                        "0.01", "--count", "200", "--summary-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto l = nlohmann::json::parse(r.out)["limits"];
  EXPECT_LE(l["peaks"]["speed"]["value"].get<double>(), 2.0 * (1 + 1e-12));
  EXPECT_LE(l["peaks"]["accel"]["value"].get<double>(), 0.05 * (1 + 1e-12));
  EXPECT_LE(l["peaks"]["a_normal"]["value"].get<double>(), 0.01 * (1 + 1e-9));
  EXPECT_GT(l["peaks"]["a_normal"]["value"].get<double>(), 0.01 * (1 - 1e-6));  // it binds
  EXPECT_GE(l["switch_points"].size(), 3u);
  EXPECT_EQ(l["switch_points"][0]["limit"], "a-max");
  EXPECT_LE(l["optimum_lower_bound"].get<double>(), l["traversal_time"].get<double>());
}

TEST_F(Cli, BadLimitsAreOneLineErrors) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--v-max", "0", "--a-max", "1", "--fps", "10"}, "--v-max 0 must be > 0"},
      {{"--v-max", "1", "--a-max", "-2", "--fps", "10"}, "--a-max -2 must be > 0"},
      {{"--v-max", "1", "--fps", "10"}, "needs an acceleration limit"},
      {{"--a-max", "1", "--fps", "10"}, "needs --v-max"},
      {{"--v-max", "1", "--a-max", "1", "--axis-v-max", "1", "--fps", "10"}, "one value per axis"},
      {{"--v-max", "1", "--a-max", "1", "--duration", "3", "--fps", "10"}, "--duration is what the limits rule finds"},
      {{"--v-max", "1", "--a-max", "1"}, "one of --fps F"},
      {{"--v-max", "1", "--a-max", "1", "--fps", "10", "--method", "paper"}, "--method exact or fast"},
      {{"--v-max", "1", "--a-max", "1", "--v-start", "3", "--fps", "10"}, "above the limit curve at arc length 0"},
  };
  for (const auto& [extra, message] : cases) {
    std::vector<std::string> args{"sample", "--in", figure8(), "--rule", "limits"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run(args);
    EXPECT_NE(r.status, 0) << message;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  const Result other = run({"sample", "--in", figure8(), "--count", "5", "--a-max", "1"});
  EXPECT_NE(other.err.find("--a-max needs --rule limits"), std::string::npos) << other.err;
}

TEST_F(Cli, LimitsStopAtACornerOfAPath) {
  // Two straight legs of 10 with a right angle between them: each leg from rest to rest,
  // T = 2 (L/V + V/A) = 18.
  const Result r = run({"sample", "--svg-path", "M 0 0 L 10 0 L 10 10", "--rule", "limits", "--v-max", "2", "--a-max",
                        "0.5", "--fps", "10", "--summary-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["limits"]["traversal_time"].get<double>(), 18.0, 1e-9 * 18.0);
  // With a jerk limit each leg is an S-curve (L/V + V/A + A/J) and the motion rests at the corner
  // for the plan's stop (2A/J) less the window (A/J): T = 2 (L/V + V/A + A/J) + A/J = 19.5.
  const Result j = run({"sample", "--svg-path", "M 0 0 L 10 0 L 10 10", "--rule", "limits", "--v-max", "2", "--a-max",
                        "0.5", "--j-max", "1", "--fps", "10", "--columns", "time,s,speed,accel"});
  ASSERT_EQ(j.status, 0) << j.err;
  const auto rows = csv_rows(j.out);
  const auto t = column(rows, "time"), s = column(rows, "s"), v = column(rows, "speed"), a = column(rows, "accel");
  EXPECT_NEAR(t.back(), 19.5, 1e-9 * 19.5);
  std::size_t resting = 0;  // between the ends, samples at rest: all at the corner (the knot's arc length)
  for (std::size_t k = 1; k + 1 < t.size(); ++k)
    if (v[k] == 0.0) {
      EXPECT_NEAR(s[k], 10.0, 1e-14 * 10.0) << t[k];
      EXPECT_EQ(a[k], 0.0) << t[k];
      ++resting;
    }
  EXPECT_GE(resting, 4u) << "at rest at the corner for 0.5 s, sampled at 10 Hz";
}

// The a_normal and v_limit columns: a_normal is v^2 kappa, checked against the curvature of the
// circle through three consecutive samples (an independent estimate, off by O((kappa h)^2) of
// the value: kappa h is below 0.01 here, chords h <= 0.02); every sample's speed is under the
// limit curve and a_normal within its limit (to rounding, 1e-9); the limit curve is v-max
// wherever the curvature allows it.
TEST_F(Cli, LimitsColumnsGiveTheNormalAccelerationAndTheLimitCurve) {
  const double an = 0.02, vmax = 2.0;
  const Result r = run({"sample", "--in", figure8(), "--rule", "limits", "--v-max", "2", "--a-max", "0.05", "--a-normal",
                        "0.02", "--fps", "100", "--columns", "time,segment,x,y,speed,a_normal,v_limit"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  const auto x = column(rows, "x"), y = column(rows, "y"), v = column(rows, "speed"), a = column(rows, "a_normal"),
             lim = column(rows, "v_limit"), seg = column(rows, "segment");
  ASSERT_GT(x.size(), 1000u);
  // The estimate's own rounding: positions off by delta (a few ulps of the coordinates) move
  // kappa by about 8 delta / h^2, so a = v^2 kappa by 8 delta / dt^2 (h = v dt).
  double scale = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) scale = std::max({scale, std::fabs(x[k]), std::fabs(y[k])});
  const double dt = 0.01, rounding = 8.0 * (16 * 2.2e-16 * scale) / (dt * dt);
  std::size_t compared = 0, bound_by_curvature = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_LE(v[k], lim[k] * (1 + 1e-9)) << k;
    EXPECT_LE(a[k], an * (1 + 1e-9)) << k;
    EXPECT_LE(lim[k], vmax * (1 + 1e-15)) << k;
    if (lim[k] < vmax) ++bound_by_curvature;
    // (Not next to the last sample, whose interval is shorter, nor across a data point, where
    // the curvature's slope jumps: there the circle's estimate is only first order.)
    if (k == 0 || k + 2 >= x.size() || v[k] < 0.05 || seg[k - 1] != seg[k + 1]) continue;
    // The circle through samples k-1, k, k+1: kappa = 4 area / (product of the sides).
    const double ax = x[k - 1] - x[k], ay = y[k - 1] - y[k], bx = x[k + 1] - x[k], by = y[k + 1] - y[k];
    const double area2 = std::fabs(ax * by - ay * bx);
    const double sides = std::hypot(ax, ay) * std::hypot(bx, by) * std::hypot(bx - ax, by - ay);
    const double kappa = 2.0 * area2 / sides;
    EXPECT_NEAR(a[k], v[k] * v[k] * kappa, 1e-4 * v[k] * v[k] * kappa + rounding) << k;
    ++compared;
  }
  EXPECT_GT(compared, 1000u);
  EXPECT_GT(bound_by_curvature, 100u);  // the a-normal limit shapes the curve somewhere
  // Without a time axis of its own a run has no v_limit; other runs with one have a_normal.
  const Result other = run({"sample", "--in", figure8(), "--count", "20", "--fps", "10", "--columns", "v_limit"});
  EXPECT_NE(other.status, 0);
  EXPECT_NE(other.err.find("no column 'v_limit' (it is the limits rule's (--rule limits))"), std::string::npos) << other.err;
}

// --svg on a limits run: the speed panel holds the speed and the limit curve (one point per
// sample each), labelled, in units per second; the file parses and renders. Another rule's
// plot keeps its relative speed.
TEST_F(Cli, LimitsPlotDrawsTheSpeedUnderTheLimitCurve) {
  const Result r = run({"sample", "--in", figure8(), "--rule", "limits", "--v-max", "2", "--a-max", "0.05", "--a-normal",
                        "0.02", "--fps", "1", "--svg", path("limits.svg"), "--summary-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t count = nlohmann::json::parse(r.out)["count"];
  const std::string svg = slurp(path("limits.svg"));
  EXPECT_NE(svg.find(">limit curve<"), std::string::npos);
  EXPECT_NE(svg.find(">speed (units / s)<"), std::string::npos);
  // The limit curve's polyline: red, one vertex per sample.
  const std::size_t at = svg.find("stroke=\"#d62728\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t open = svg.find("points=\"", at), close = svg.find('"', open + 8);
  ASSERT_NE(open, std::string::npos);
  const std::string points = svg.substr(open + 8, close - open - 8);
  EXPECT_EQ(static_cast<std::size_t>(std::count(points.begin(), points.end(), ',')), count);
  const std::string xmllint = SPLINEPACE_XMLLINT, rsvg = SPLINEPACE_RSVG;
  if (!xmllint.empty()) {
    EXPECT_EQ(std::system((shell_quote(xmllint) + " --noout " + shell_quote(path("limits.svg"))).c_str()), 0);
  }
  if (!rsvg.empty()) {
    EXPECT_EQ(std::system((shell_quote(rsvg) + " " + shell_quote(path("limits.svg")) + " -o " +
                           shell_quote(path("limits.png"))).c_str()),
              0);
  }
  ASSERT_EQ(run({"sample", "--in", figure8(), "--count", "50", "--fps", "10", "--svg", path("plain.svg"), "--summary-only"})
                .status,
            0);
  const std::string plain = slurp(path("plain.svg"));
  EXPECT_EQ(plain.find(">limit curve<"), std::string::npos);
  EXPECT_NE(plain.find(">speed / mean"), std::string::npos);
}

// Random curves in 2D and 3D through the command, with speed, tangential, normal and per-axis
// speed limits (the per-axis accelerations converge at first order and take seconds: the
// library's test covers them): between samples each chord speed and each axis's chord speed is
// within its limit (an average of the velocity over its window), the change of the speed column
// over a step within a-max, and every sample's own speed, a_normal and |accel| within their
// limits; to rounding, 1e-9 of the limit. The last interval ends at T, the sum of the profile's
// pieces: its clock may differ from the samples' by up to one rounding per piece (pieces x
// 2.2e-16 x T, at most 2^21 pieces), which the shorter last step turns into a speed change.
// Trials 4 and 5 add a jerk limit: the acceleration's change from sample to sample within J
// times the step (the accel column is the motion's own, exactly; a difference of it is an
// average of the jerk).
TEST_F(Cli, LimitsHoldBetweenSamplesOnRandomCurvesIn2DAnd3D) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> step(-3.0, 3.0);
  for (int trial = 0; trial < 6; ++trial) {
    const int dim = trial % 2 ? 3 : 2;
    std::string csv = dim == 3 ? "x,y,z\n" : "x,y\n";
    double p[3] = {0, 0, 0};
    for (int i = 0; i < 10; ++i) {
      for (int c = 0; c < dim; ++c) p[c] += step(rng);
      csv += std::to_string(p[0]) + "," + std::to_string(p[1]) + (dim == 3 ? "," + std::to_string(p[2]) : "") + "\n";
    }
    const std::string in = write("walk" + std::to_string(trial) + ".csv", csv);
    const double vmax = 1.5, amax = 0.8, an = 0.6, axv[3] = {1.2, 1.0, 1.1};
    const bool jerk = trial >= 4;
    const double jmax = 0.5;
    std::vector<std::string> args{"sample", "--in", in, "--rule", "limits", "--v-max", "1.5", "--a-max", "0.8",
                                  "--a-normal", "0.6", "--axis-v-max", dim == 3 ? "1.2,1.0,1.1" : "1.2,1.0", "--fps", "40"};
    if (jerk) args.insert(args.end(), {"--j-max", "0.5"});
    const Result r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = csv_rows(r.out);
    const auto t = column(rows, "time"), v = column(rows, "speed"), acc = column(rows, "accel"),
               a_n = column(rows, "a_normal");
    std::vector<std::vector<double>> x{column(rows, "x"), column(rows, "y")};
    if (dim == 3) x.push_back(column(rows, "z"));
    const double tol = 1 + 1e-9, clock = std::ldexp(2.2e-16, 21) * t.back();
    const std::size_t n = t.size();
    ASSERT_GT(n, 100u) << trial;
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_LE(v[k], vmax * tol);
      EXPECT_LE(std::fabs(acc[k]), amax * tol);
      EXPECT_LE(a_n[k], an * tol);
      if (k == 0) continue;
      const double h = t[k] - t[k - 1], slack = k + 1 == n ? clock / h : 0.0;
      double chord = 0;
      for (int c = 0; c < dim; ++c) {
        const double d = x[c][k] - x[c][k - 1];
        chord += d * d;
        EXPECT_LE(std::fabs(d) / h, axv[c] * (tol + slack)) << trial << " axis " << c << " k " << k;
      }
      EXPECT_LE(std::sqrt(chord) / h, vmax * (tol + slack)) << trial << " k " << k;
      EXPECT_LE(std::fabs(v[k] - v[k - 1]) / h, amax * (tol + slack)) << trial << " k " << k;
      if (jerk) {
        EXPECT_LE(std::fabs(acc[k] - acc[k - 1]) / h, jmax * (tol + slack)) << trial << " k " << k;
      }
    }
  }
}

// A jerk limit: the time does not depend on the frame rate, is no less than the J-free time (the
// summary gives both), and a limit of 0 or one given without the limits rule is refused.
TEST_F(Cli, JerkLimitedTimeIsTheSameAtEveryFrameRateAndNoLessThanWithoutIt) {
  const std::string in = write("fig.csv", "x,y\n0,0\n4,3\n8,0\n12,-3\n16,0\n");
  std::optional<double> first;
  for (const char* fps : {"7", "40", "120"}) {
    const Result r = run({"sample", "--in", in, "--rule", "limits", "--v-max", "2", "--a-max", "1", "--a-normal", "0.5",
                          "--j-max", "1.5", "--fps", fps, "--summary-only"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto l = nlohmann::json::parse(r.out)["limits"];
    const double T = l["traversal_time"], free = l["free_traversal_time"];
    EXPECT_GE(T, free);
    EXPECT_NEAR(l["jerk_excess_rel"].get<double>(), (T - free) / free, 1e-12);
    EXPECT_LE(l["peaks"]["jerk"]["value"].get<double>(), 1.5 * (1 + 1e-9));
    EXPECT_GT(l["jerk_window"].get<double>(), 0.0);
    if (first) {
      EXPECT_EQ(T, *first) << fps;
    }
    first = T;
  }
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--rule", "limits", "--v-max", "2", "--a-max", "1", "--j-max", "0", "--fps", "10"},
        std::vector<std::string>{"--rule", "limits", "--v-max", "2", "--a-max", "1", "--j-max", "-3", "--fps", "10"},
        std::vector<std::string>{"--count", "5", "--j-max", "1"}}) {
    std::vector<std::string> args{"sample", "--in", in};
    args.insert(args.end(), bad.begin(), bad.end());
    const Result r = run(args);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("--j-max"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  }
}
