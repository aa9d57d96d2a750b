// Hostile and degenerate inputs through the real binary: each gets its documented outcome
// (README, "Errors and limits"): a one-line error naming the problem with exit 1 (bad input)
// or 2 (bad usage), or a well-defined finite result; never a crash, a hang, NaN or a partial
// output file.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

struct Case {
  const char* name;
  std::vector<std::string> args;  // "{in}" is replaced by a file holding `content`, "{dir}" by the test directory
  std::string content;
  int status;            // expected exit status
  const char* fragment;  // in the error (status != 0) or in stdout (status 0; "" for any)
};

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

std::string circle(std::size_t n, double radius, double last_offset = 0.0) {
  std::string out;
  for (std::size_t i = 0; i <= n; ++i) {
    const double a = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    char buf[80];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", radius * std::cos(a) + (i == n ? last_offset : 0.0),
                  radius * std::sin(a));
    out += buf;
  }
  return out;
}

const std::vector<std::string> sample{"sample", "--in", "{in}", "--count", "11"};

std::vector<std::string> with(std::vector<std::string> base, std::vector<std::string> extra) {
  base.insert(base.end(), extra.begin(), extra.end());
  return base;
}

/// n points along a wavy line, written briefly (a big but ordinary input).
std::string many_points(std::size_t n) {
  std::string out;
  out.reserve(n * 24);
  for (std::size_t i = 0; i < n; ++i) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%zu,%.6g\n", i, std::sin(0.001 * static_cast<double>(i)) * 100.0);
    out += buf;
  }
  return out;
}

std::vector<Case> cases() {
  const std::string line = "0,0\n1,0.5\n3,1.5\n3.5,1.75\n";
  const std::string tri = "0,0\n1,2\n3,1\n4,3\n";
  return {
      // Files and text.
      {"empty file", sample, "", 1, "no data points"},
      {"only comments", sample, "# nothing\n\n# here\n", 1, "no data points"},
      {"binary garbage", sample, std::string("\x00\xff\xfe\x01\x02garbage\x7f", 12), 1, "{in}:1: neither numbers nor a header"},
      {"100 MB single line", sample, repeat("1234567890", 10'000'000), 1, "{in}:1"},
      {"10^7 columns", sample, repeat("1,", 10'000'000) + "1\n", 1, "more than 8 columns"},
      {"missing file", {"sample", "--in", "{dir}/missing.csv", "--count", "5"}, "", 1, "no such file"},
      {"directory as input", {"sample", "--in", "{dir}", "--count", "5"}, "", 1, "is a directory"},
      {"unwritable output", with(sample, {"--out", "/nonexistent-dir/out.csv"}), tri, 1, "cannot create the output file"},
      {"output is the input", with(sample, {"--out", "{in}"}), tri, 2, "refusing to overwrite"},
      // Numbers.
      {"NaN", sample, "0,0\nnan,1\n2,2\n", 1, "{in}:2"},
      {"Inf", sample, "0,0\n1,inf\n2,2\n", 1, "{in}:2"},
      {"-Inf", sample, "0,0\n1,-inf\n2,2\n", 1, "{in}:2"},
      {"1e99999", sample, "0,0\n1e99999,1\n2,2\n", 1, "{in}:2"},
      {"hex float 0x1p3", sample, "0,0\n0x1p3,1\n2,2\n", 1, "{in}:2"},
      {"a word for a number", sample, "0,0\n1,abc\n2,2\n", 1, "{in}:2: column 2 is not a number"},
      {"ragged rows", sample, "0,0\n1,2,3\n2,2\n", 1, "{in}:2"},
      {"four columns", sample, "0,0,0,0\n1,2,3,4\n", 1, "expected 2 or 3 columns"},
      {"unknown header column", sample, "x,q\n0,0\n1,1\n", 1, "unknown column 'q'"},
      // JSON.
      {"JSON nested 100000 deep", {"sample", "--in", "{in}", "--count", "5"},
       "{\"points\": " + repeat("[", 100000) + repeat("]", 100000) + "}", 1, "{in}"},
      {"JSON string for a number", {"sample", "--in", "{in}", "--count", "5"}, "{\"points\": [[0, 0], [\"1\", 2]]}", 1,
       "points[1]"},
      {"JSON null for a number", {"sample", "--in", "{in}", "--count", "5"}, "{\"points\": [[0, 0], [1, null]]}", 1,
       "points[1]"},
      {"JSON without points", {"sample", "--in", "{in}", "--count", "5"}, "{\"pts\": []}", 1, "\"points\""},
      {"JSON not an object", {"sample", "--in", "{in}", "--count", "5"}, "{[1, 2]", 1, "{in}"},
      // Counts and usage.
      {"--count 0", {"sample", "--in", "{in}", "--count", "0"}, tri, 2, "need at least 2 samples"},
      {"--count -1", {"sample", "--in", "{in}", "--count=-1"}, tri, 2, "need at least 2 samples"},
      {"--count 1e30", {"sample", "--in", "{in}", "--count", "1e30"}, tri, 2, "absurdly large"},
      {"--count abc", {"sample", "--in", "{in}", "--count", "abc"}, tri, 2, "not a whole number"},
      {"--count 2.5", {"sample", "--in", "{in}", "--count", "2.5"}, tri, 2, "not a whole number"},
      {"unknown option", with(sample, {"--bogus"}), tri, 2, "--bogus"},
      {"unknown subcommand", {"resample", "--in", "{in}"}, tri, 2, "unknown subcommand 'resample'"},
      {"clamped without tangents", with(sample, {"--end", "clamped"}), tri, 2, "needs --start-tangent"},
      {"NaN tangent", with(sample, {"--end", "clamped", "--start-tangent", "nan,1", "--end-tangent", "1,0"}), tri, 2,
       "not a finite number"},
      {"3D under the paper's method", with(sample, {"--method", "paper"}), "0,0,0\n1,1,1\n2,0,1\n", 2, "planar curves only"},
      {"bad easing", with(sample, {"--rule", "ease", "--ease", "cubic-bezier(2,0,0,1)"}), tri, 2, "x1 must be in [0, 1]"},
      {"speed expression syntax", with(sample, {"--rule", "speed", "--speed-expr", "1/("}), tri, 2,
       "unexpected end of expression"},
      {"laps on an open path", with(sample, {"--laps", "2"}), tri, 2, "--laps needs a closed path"},
      // Geometry.
      {"one point", sample, "1,2\n", 1, "at least 2"},
      {"duplicate consecutive points", sample, "0,0\n1,1\n1,1\n2,0\n", 1, "{in}:3: points[1] and points[2] coincide"},
      {"all points equal", sample, "5,5\n5,5\n5,5\n", 1, "coincide"},
      {"points 1e-15 apart (relative)", sample, "1,1\n1.000000000000001,1\n2,0\n", 1, "coincide"},
      {"points at 1e300", sample, "1e300,1e300\n2e300,3e300\n4e300,1e300\n", 1, "above 1e150 in magnitude"},
      {"points at 1e300 (uniform parameter)", with(sample, {"--param", "uniform"}), "1e300,1e300\n2e300,3e300\n4e300,1e300\n",
       1, "rescale the data"},
      {"points near 1e150", sample, "1e149,1e149\n2e149,3e149\n4e149,1e149\n", 0, "k,segment"},
      {"points at 1e-150", sample, "1e-150,1e-150\n2e-150,3e-150\n4e-150,1e-150\n", 0, "k,segment"},
      {"points at 1e-300", sample, "1e-300,1e-300\n2e-300,3e-300\n4e-300,1e-300\n", 1, "below 1e-150 in magnitude"},
      {"two points with periodic ends", with(sample, {"--end", "periodic"}), "0,0\n1,1\n", 1, "at least 3 distinct"},
      {"closed curve, last point 1e-13 off the first", with(sample, {"--end", "periodic"}), circle(12, 1.0, 1e-13), 0,
       "\n11,12,"},
      {"straight line under the curvature rule", with(sample, {"--rule", "curvature"}), line, 1, "--floor"},
      {"straight line under the paper's method (F = 0: fallbacks)", with(sample, {"--method", "paper", "--summary-only"}),
       "0,0\n1,2\n2,4\n3,6\n", 0, "\"fallbacks\": 12"},
      {"a cusp inside a segment", sample, "0,0\n1,1\n0,0.0001\n-1,1\n", 0, "k,segment"},
      {"M = 2", {"sample", "--in", "{in}", "--count", "2"}, tri, 0, "2,3,"},
      {"10^6 points", {"sample", "--in", "{in}", "--count", "3", "--summary-only"}, many_points(1000000), 0,
       "\"segments\": 999999"},
      // x = 10t^3 - 15t^2 + 6t, y = 12t(1 - t): a double point at t = 0.113 and 0.887.
      {"a loop in one segment (a double point of the implicit cubic), exact method",
       {"sample", "--in", "{in}", "--count", "25", "--end", "clamped", "--start-tangent", "6,12", "--end-tangent", "6,-12"},
       "0,0\n1,0\n", 0, "25,1,"},
      // Its first-order steps overrun the loop; the walk goes on along the last cubic past P_n,
      // as the paper's does, and the end correction takes the samples back.
      {"the same loop under the paper's method, without an additional point",
       {"sample", "--in", "{in}", "--count", "25", "--end", "clamped", "--start-tangent", "6,12", "--end-tangent", "6,-12",
        "--method", "paper", "--summary-only"},
       "0,0\n1,0\n", 0, "\"extrapolated\": 12"},
      // Two samples on one Bézier segment: the step of eq. (11) in x runs past P_n, where the cubic
      // turns back in x: the walk cannot go on.
      {"the paper's walk past P_n on a cubic that turns back",
       {"sample", "--svg-path", "M 0 0 C 4.2 6.4, -2.3 8.5, -7.3 4.3", "--count", "2", "--method", "paper"}, "", 1,
       "the paper's method cannot go on past P_n at sample 2: the last cubic, extrapolated, turns back in x"},
      {"the paper's walk far past P_n (first order, two samples on a curved segment): a warning",
       {"sample", "--svg-path", "M 0 0 C 0.2 -2, -6.2 -6, -7.8 -6.7", "--count", "2", "--method", "paper"}, "", 0,
       "2,1,1,"},
      {"increments 1e300 next to 1e-300", {"sample", "--in", "{dir}/tri.csv", "--rule", "increments", "--increments", "{in}"},
       "1e300\n1e-300\n1e300\n", 0, "k,segment"},
      {"speed zero somewhere", with(sample, {"--rule", "speed", "--speed-expr", "x"}), tri, 1, "the speed is 0 at arc length 0"},
      {"unsorted features",
       {"sample", "--in", "{dir}/tri.csv", "--count", "5", "--rule", "speed", "--speed-expr", "size", "--features", "{in}"},
       "s,size\n0.5,1\n0.2,1\n", 1, "s must increase strictly"},
  };
}

}  // namespace

TEST_F(Cli, HostileAndDegenerateInputsGetTheirDocumentedOutcome) {
  const std::vector<Case> all = cases();
  ASSERT_GE(all.size(), 40u);
  write("tri.csv", "0,0\n1,2\n3,1\n4,3\n");
  for (const Case& c : all) {
    SCOPED_TRACE(c.name);
    const std::string in = write("input.csv", c.content);
    const auto expand = [&](std::string s) {
      for (const auto& [key, value] : {std::pair<std::string, std::string>{"{in}", in}, {"{dir}", dir_.string()}})
        for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
      return s;
    };
    std::vector<std::string> args;
    for (const auto& a : c.args) args.push_back(expand(a));
    const Result r = run(args);
    if (c.status == 0) {
      EXPECT_EQ(r.status, 0) << r.err;
      EXPECT_THAT(r.out, HasSubstr(expand(c.fragment)));
      std::string lower = r.out;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
      EXPECT_EQ(lower.find("nan"), std::string::npos);
      EXPECT_EQ(lower.find("inf"), std::string::npos);
    } else {
      expect_one_line_error(r, c.status, expand(c.fragment));
    }
    // No stray output or temporary files are left behind.
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}
