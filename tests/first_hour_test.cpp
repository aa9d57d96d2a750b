// What a new user meets in the first hour, through the real binary: --spacing, --columns,
// --coords, the figures' CSV files, the plot of a constant-speed run, a speed that reaches zero
// between scan points, options that do not apply, and the messages and exit codes of bad input.
#include <cmath>
#include <set>

#include "cli_support.hpp"
#include "splinepace/io/csv.hpp"

namespace {

std::vector<double> column(const std::vector<std::vector<std::string>>& rows, std::size_t c) {
  std::vector<double> out;
  for (std::size_t r = 1; r < rows.size(); ++r) out.push_back(std::stod(rows[r][c]));
  return out;
}

}  // namespace

// A sample every D of arc length from P_1, the last on P_n; with --spacing-fit equal parts; for
// every method, and with --fps as the constant-speed rule's time axis.
TEST_F(Cli, SpacingPlacesASampleEveryDUnits) {
  const std::string in = write("path.csv", "x,y\n0,0\n3,4\n6,0\n10,3\n");
  const Result m = run({"measure", "--in", in});
  ASSERT_EQ(m.status, 0) << m.err;
  const double L = nlohmann::json::parse(m.out)["length"].get<double>();
  for (const char* method : {"exact", "fast"}) {
    const Result r = run({"sample", "--in", in, "--spacing", "0.7", "--method", method, "--columns", "k,s,x,y"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto rows = csv_rows(r.out);
    ASSERT_EQ(rows[0], (std::vector<std::string>{"k", "s", "x", "y"}));
    const auto s = column(rows, 1);
    const std::size_t whole = static_cast<std::size_t>(std::floor(L / 0.7));
    ASSERT_EQ(s.size(), whole + 2) << method;  // L / 0.7 is not whole: the last interval is shorter
    // The exact method to rounding (a few ulps of L); the fast method within its bound, 1e-6 of
    // a step by default (measured in the summary, checked with --verify elsewhere).
    const double tol = std::string(method) == "exact" ? 8 * L * 2.2e-16 : 0.0;
    for (std::size_t k = 0; k + 1 < s.size(); ++k) EXPECT_NEAR(s[k], 0.7 * static_cast<double>(k), tol) << method << k;
    EXPECT_EQ(s.back(), L);
    EXPECT_EQ(rows.back()[2], "10");  // P_n exactly
    EXPECT_EQ(rows.back()[3], "3");
  }
  // --spacing-fit: equal parts, as near D as a whole number of them allows.
  const Result fit = run({"sample", "--in", in, "--spacing", "0.7", "--spacing-fit", "--columns", "s"});
  ASSERT_EQ(fit.status, 0) << fit.err;
  const auto s = column(csv_rows(fit.out), 0);
  const double parts = std::round(L / 0.7);
  ASSERT_EQ(s.size(), static_cast<std::size_t>(parts) + 1);
  for (std::size_t k = 1; k < s.size(); ++k) EXPECT_NEAR(s[k] - s[k - 1], L / parts, 1e-12 * L);
  // The time axis: the speed is D times the frame rate; the last frame comes early.
  const Result timed = run({"sample", "--in", in, "--spacing", "0.7", "--fps", "10", "--columns", "time,speed,s"});
  ASSERT_EQ(timed.status, 0) << timed.err;
  const auto rows = csv_rows(timed.out);
  const auto t = column(rows, 0), v = column(rows, 1);
  EXPECT_DOUBLE_EQ(t[1], 0.1);
  EXPECT_DOUBLE_EQ(v[0], 7.0);
  EXPECT_NEAR(t.back(), L / 7.0, 1e-12);
  // The paper's method takes the same positions (its own accuracy).
  const Result paper = run({"sample", "--in", in, "--spacing", "0.7", "--method", "paper", "--summary-only"});
  ASSERT_EQ(paper.status, 0) << paper.err;
  EXPECT_EQ(nlohmann::json::parse(paper.out)["count"].get<std::size_t>(), static_cast<std::size_t>(L / 0.7) + 2);
  // Bad values.
  expect_one_line_error(run({"sample", "--in", in, "--spacing", "0"}), 2, "--spacing 0 must be a positive length");
  expect_one_line_error(run({"sample", "--in", in, "--spacing", "-1"}), 2, "must be a positive length");
  expect_one_line_error(run({"sample", "--in", in, "--spacing", "1", "--count", "5"}), 2, "give --count or --spacing");
  expect_one_line_error(run({"sample", "--in", in, "--spacing", "1", "--rule", "accel"}), 2, "takes no --rule accel");
  expect_one_line_error(run({"sample", "--in", in, "--spacing-fit", "--count", "5"}), 2, "give --spacing D");
  expect_one_line_error(run({"sample", "--in", in, "--spacing", "1e-9"}), 2, "more than 10^9 samples");
  expect_one_line_error(run({"sample", "--in", in}), 2, "--count M, --spacing D");
}

// --coords names the coordinate columns; the others, text or numbers, are ignored on purpose.
TEST_F(Cli, CoordsNameTheColumnsAndTheRestIsIgnored) {
  const std::string in = write("track.csv", "id,time,lon,lat,note\na7,0,0,0,\"start, north\"\na7,1,10,0,x\na7,2,10,7,y\n");
  const Result r = run({"sample", "--in", in, "--coords", "lon,lat", "--count", "3", "--columns", "x,y"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  EXPECT_EQ(rows.back(), (std::vector<std::string>{"10", "7"}));
  // Without --coords the unknown columns are refused, with the way out in the message.
  expect_one_line_error(run({"sample", "--in", in, "--count", "3"}), 1, "track.csv:1: unknown column 'id'");
  expect_one_line_error(run({"sample", "--in", in, "--count", "3"}), 1, "--coords");
  expect_one_line_error(run({"sample", "--in", in, "--coords", "lon,alt", "--count", "3"}), 1,
                        "track.csv:1: no column 'alt' in the header");
  expect_one_line_error(run({"sample", "--in", in, "--coords", "lon", "--count", "3"}), 2, "name 2 or 3 columns");
  expect_one_line_error(run({"sample", "--in", in, "--coords", "lon,lon", "--count", "3"}), 2, "names 'lon' twice");
  const std::string json = write("p.json", "{\"points\": [[0, 0], [1, 1]]}");
  expect_one_line_error(run({"sample", "--in", json, "--coords", "x,y", "--count", "3"}), 2, "is JSON");
  expect_one_line_error(run({"sample", "--svg-path", "M 0 0 L 1 1", "--coords", "x,y", "--count", "3"}), 2,
                        "not of SVG input");
  // 3D from named columns.
  const std::string d3 = write("d3.csv", "t,a,b,c\n0,0,0,0\n1,1,0,1\n2,2,1,1\n");
  const Result r3 = run({"sample", "--in", d3, "--coords", "a,b,c", "--count", "4", "--columns", "x,y,z"});
  ASSERT_EQ(r3.status, 0) << r3.err;
  EXPECT_EQ(csv_rows(r3.out)[0], (std::vector<std::string>{"x", "y", "z"}));
}

// The figures' CSV files quote what needs quoting (RFC 4180), so the project's own reader reads
// them back with every row of three fields.
TEST_F(Cli, FigureCsvFilesQuoteTheirSeriesNames) {
  const Result r = run({"figures", "--out", path("figs")});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"fig1.csv", "curves.csv", "fig3.csv", "errors.csv", "bezier.csv"}) {
    const std::string text = slurp(path("figs/" + std::string(name)));
    splinepace::io::CsvOptions options;
    options.text = {"series"};
    const auto table = splinepace::io::parse_csv(text, name, options);
    EXPECT_EQ(table.columns, 3u) << name;
    EXPECT_EQ(table.text.size(), table.rows()) << name;
    EXPECT_GT(table.rows(), 10u) << name;
  }
  const auto fig1 = splinepace::io::parse_csv(slurp(path("figs/fig1.csv")), "fig1.csv",
                                              splinepace::io::CsvOptions{64, {}, {"series"}});
  EXPECT_EQ(fig1.text.front(), "K (eq. 5), exact length");
  const Result demo = run({"demo", "--out", path("demo")});
  ASSERT_EQ(demo.status, 0) << demo.err;
  EXPECT_THAT(demo.out, HasSubstr("curves bezier"));
}

// A constant-speed run's plot: one colour and a flat, labelled speed panel, not rounding noise.
TEST_F(Cli, PlotOfAConstantSpeedRunSaysConstant) {
  const std::string in = write("path.csv", "0,0\n3,4\n6,0\n10,3\n");
  const Result r = run({"sample", "--in", in, "--count", "40", "--svg", path("run.svg"), "--summary-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string svg = slurp(path("run.svg"));
  EXPECT_THAT(svg, HasSubstr("speed / mean (constant)"));
  EXPECT_THAT(svg, HasSubstr("samples (constant speed)"));
  // One fill colour for every sample.
  std::set<std::string> fills;
  for (std::size_t at = svg.find("class=\"sample\""); at != std::string::npos; at = svg.find("class=\"sample\"", at + 1)) {
    const std::size_t f = svg.find("fill=\"", at);
    if (f != std::string::npos) fills.insert(svg.substr(f, 14));
  }
  EXPECT_EQ(fills.size(), 1u);
}

// A speed that reaches zero between the scan's points is refused with its arc length.
TEST_F(Cli, ASpeedThatReachesZeroIsRefused) {
  const std::string fig = figure8();
  expect_one_line_error(run({"sample", "--in", fig, "--extra", "last", "--rule", "speed", "--speed-expr", "abs(s-0.5)",
                             "--count", "11", "--fps", "10"}),
                        1, "falls to 0 near arc length 304.73");
  expect_one_line_error(run({"sample", "--in", fig, "--extra", "last", "--rule", "speed", "--speed-expr", "abs(y-10)",
                             "--count", "11"}),
                        1, "near arc length 162.38");
  const Result fine = run({"sample", "--in", fig, "--extra", "last", "--rule", "speed", "--speed-expr", "abs(x)+0.001",
                           "--count", "11", "--summary-only"});
  EXPECT_EQ(fine.status, 0) << fine.err;
}

// One rule: an option that does not apply to the run is refused, with the reason.
TEST_F(Cli, OptionsThatDoNotApplyAreRefused) {
  const std::string in = write("path.csv", "0,0\n3,4\n6,0\n10,3\n");
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--carry", "linear"}), 2, "needs --method paper");
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--m1", "12"}), 2, "--m1 sets the paper's polyline");
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--tolerance", "1e-7"}), 2, "needs --method fast");
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--alpha", "0.3"}), 2, "needs --curve catmull-rom");
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--verify"}), 2, "--verify needs --method fast");
  expect_one_line_error(run({"sample", "--svg-path", "M 0 0 L 1 1", "--path-id", "p", "--count", "5"}), 2,
                        "--path-id chooses a path of an SVG file");
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--summary-only", "--out", path("o.csv")}), 2,
                        "takes no --out");
  // What does apply is taken: --m1 on the curvature rule's polyline axis.
  EXPECT_EQ(run({"sample", "--in", in, "--count", "5", "--rule", "curvature", "--axis", "polyline", "--m1", "12"}).status,
            0);
}

// The messages and exit codes of the first hour's bad input.
TEST_F(Cli, BadInputOfTheFirstHourGetsItsMessageAndCode) {
  const std::string in = write("path.csv", "0,0\n3,4\n6,0\n10,3\n");
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--method", "fast", "--tolerance", "1e-16"}), 2,
                        "--tolerance 1e-16 is outside [1e-15, 1]");
  // A Bézier control polygon of the wrong size is bad input (1), not bad usage (2).
  const std::string five = write("five.csv", "0,0\n1,1\n2,0\n3,1\n4,0\n");
  expect_one_line_error(run({"sample", "--in", five, "--curve", "bezier", "--count", "5"}), 1, "3k + 1 points");
  // Points that are all the origin coincide.
  const std::string zeros = write("zeros.csv", "0,0\n0,0\n0,0\n");
  expect_one_line_error(run({"sample", "--in", zeros, "--count", "5"}), 1, "coincide");
}
