// CLI tests through the real binary: exit codes, messages, outputs.
#include "cli_support.hpp"

#include <functional>

TEST_F(Cli, VersionAndHelp) {
  const Result v = run({"--version"});
  EXPECT_EQ(v.status, 0);
  EXPECT_THAT(v.out, HasSubstr("splinepace 0.1.0"));
  const Result h = run({"sample", "--help"});
  EXPECT_EQ(h.status, 0);
  EXPECT_THAT(h.out, HasSubstr("--count"));
  EXPECT_THAT(h.out, HasSubstr("--end-tangent"));
}

TEST_F(Cli, SampleFigureEightConstantSpeed) {
  const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "uniform", "--count", "41",
                     "--method", "exact", "--out", path("u.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(slurp(path("u.csv")));
  ASSERT_EQ(rows.size(), 42u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"k", "segment", "t", "tau", "x", "y", "s", "L"}));
  EXPECT_EQ(rows[1][4], "0");
  EXPECT_EQ(rows[1][5], "0");
  EXPECT_EQ(rows[41][0], "41");
  EXPECT_EQ(rows[41][1], "18");
  EXPECT_EQ(rows[41][4], "0");  // exactly P19 = (0, 0)
  EXPECT_EQ(rows[41][5], "0");
  const double L = std::stod(rows[41][7]);
  EXPECT_NEAR(L, 609.4715, 5e-5);
  for (std::size_t k = 1; k <= 41; ++k) {
    EXPECT_NEAR(std::stod(rows[k][7]), L * static_cast<double>(k - 1) / 40.0, 1e-12 * L);
    EXPECT_NEAR(std::stod(rows[k][6]), std::stod(rows[k][7]), 1e-12 * L);
  }
}

TEST_F(Cli, SampleJsonHasSummary) {
  const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--count", "5", "--out", path("u.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(path("u.json")));
  ASSERT_EQ(j["samples"].size(), 5u);
  EXPECT_EQ(j["samples"][4]["k"], 5);
  EXPECT_EQ(j["summary"]["method"], "exact");
  EXPECT_NEAR(j["summary"]["length"].get<double>(), 609.4715, 5e-5);
}

TEST_F(Cli, SampleToStdoutFromStdinIn3D) {
  const Result r = run({"sample", "--in", "-", "--count", "3"}, "x,y,z\n0,0,0\n1,1,1\n2,0,2\n");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].size(), 9u);
  EXPECT_EQ(rows[3][4], "2");
  EXPECT_EQ(rows[3][6], "2");
}

TEST_F(Cli, MeasurePrintsLengths) {
  const Result r = run({"measure", "--in", figure8(), "--extra", "last"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["length"].get<double>(), 609.4715, 5e-5);
  EXPECT_NEAR(j["polyline_length"].get<double>(), 609.3852, 5e-5);
  EXPECT_NEAR(j["tau_end"].get<double>(), 602.0001, 5e-5);
  ASSERT_EQ(j["segments"].size(), 19u);
  EXPECT_EQ(j["segments"][18]["runout"], true);
  double sum = 0;
  for (std::size_t i = 0; i < 18; ++i) sum += j["segments"][i]["length"].get<double>();
  EXPECT_NEAR(sum, j["length"].get<double>(), 1e-12 * sum);
  const Result m = run({"measure", "--in", figure8(), "--extra", "last", "--m1", "99"});
  EXPECT_GT(nlohmann::json::parse(m.out)["polyline_length"].get<double>(), j["polyline_length"].get<double>());
}

TEST_F(Cli, ClampedTangentsParseNegativeValuesWithOrWithoutEquals) {
  const std::string in = write("p.csv", "0,0\n1,1\n2,0\n");
  const Result a = run({"measure", "--in", in, "--end", "clamped", "--start-tangent", "-1,0", "--end-tangent", "-1,-0.5"});
  EXPECT_EQ(a.status, 0) << a.err;
  const Result b = run({"measure", "--in", in, "--end", "clamped", "--start-tangent=-1,0", "--end-tangent=-1,-0.5"});
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const Result c = run({"measure", "--in", in, "--end", "clamped", "--start-tangent", "1,0,0", "--end-tangent", "1,0"});
  expect_one_line_error(c, 2, "expected 2 comma-separated numbers");
  expect_one_line_error(run({"measure", "--in", in, "--end", "clamped"}), 2, "needs --start-tangent");
  expect_one_line_error(run({"measure", "--in", in, "--start-tangent", "1,0"}), 2, "need --end clamped");
}

TEST_F(Cli, EveryEndConditionAndParameterizationRuns) {
  const std::string in = write("p.csv", "0,0\n1,2\n3,3\n4,1\n6,0\n");
  for (std::string end : {"natural", "periodic", "not-a-knot"})
    for (std::string param : {"chord", "centripetal", "uniform"}) {
      const Result r = run({"sample", "--in", in, "--end", end, "--param", param, "--count", "11"});
      EXPECT_EQ(r.status, 0) << end << " " << param << ": " << r.err;
      const auto rows = csv_rows(r.out);
      ASSERT_EQ(rows.size(), 12u);
      if (end == "periodic") {
        EXPECT_EQ(rows[11][4], "0");  // back at P_1
      }
    }
}

TEST_F(Cli, BadInputGetsOneLineErrorWithFileAndLine) {
  expect_one_line_error(run({"sample", "--in", write("a.csv", "0,0\n1,1\n1,1\n"), "--count", "5"}), 1,
                        "a.csv:3: points[1] and points[2] coincide");
  expect_one_line_error(run({"sample", "--in", write("b.csv", "0,0\n1,x\n"), "--count", "5"}), 1,
                        "b.csv:2: column 2 is not a number: 'x'");
  expect_one_line_error(run({"sample", "--in", write("c.csv", ""), "--count", "5"}), 1, "c.csv: no data points");
  expect_one_line_error(run({"sample", "--in", write("d.csv", "# x\n1,2\n"), "--count", "5"}), 1,
                        "need at least 2 points, got 1");
  expect_one_line_error(run({"sample", "--in", write("e.csv", "0,0\n1,nan\n"), "--count", "5"}), 1, "e.csv:2: ");
  expect_one_line_error(run({"sample", "--in", write("f.csv", "0,0\n1,1,1\n"), "--count", "5"}), 1,
                        "f.csv:2: row has 3 fields, expected 2");
  expect_one_line_error(run({"sample", "--in", write("g.csv", "1,2,3,4\n5,6,7,8\n"), "--count", "5"}), 1,
                        "expected 2 or 3 columns");
  expect_one_line_error(run({"sample", "--in", path("missing.csv"), "--count", "5"}), 1, "no such file");
  expect_one_line_error(run({"sample", "--in", dir_.string(), "--count", "5"}), 1, "is a directory");
  expect_one_line_error(run({"sample", "--in", write("h.json", "{\"points\": [[0, 0], [1, null]]}"), "--count", "5"}),
                        1, "points[1][1] is null");
}

TEST_F(Cli, HostileInputIsRejectedOnOneLine) {
  std::string garbage;
  for (int i = 0; i < 3000; ++i) garbage += static_cast<char>((i * 7919 + 13) % 256);
  const Result g = run({"sample", "--in", write("g.bin", garbage), "--count", "5"});
  expect_one_line_error(g, 1, "g.bin:");
  for (char c : g.err.substr(0, g.err.size() - 1)) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "unprintable byte in message";
  expect_one_line_error(run({"sample", "--in", write("o.json", R"({"points": [[0, 0], [1e99999, 1]]})"), "--count", "3"}),
                        1, "number overflow");
  std::string deep = "{\"points\": " + std::string(20000, '[') + std::string(20000, ']') + "}";
  expect_one_line_error(run({"sample", "--in", write("d.json", deep), "--count", "3"}), 1, "points[0] must be an array");
  expect_one_line_error(run({"sample", "--in", write("s.json", R"({"points": [[0, 0], ["1", 2]]})"), "--count", "3"}), 1,
                        "points[1][0] is string");
  expect_one_line_error(run({"sample", "--in", write("w.csv", "x,y,w\n0,0,1\n1,1,1\n"), "--count", "3"}), 1,
                        "w.csv:1: unknown column 'w'");
  expect_one_line_error(run({"sample", "--in", write("n.csv", "x,q\n0,0\n1,1\n"), "--count", "3"}), 1,
                        "unknown column 'q'");
}

TEST_F(Cli, HugeAndTinyCoordinatesGiveFiniteOutputOrAClearError) {
  for (std::string scale : {"1e149", "1e-150"}) {
    const std::string in = write("p.csv", "0,0\n" + scale + "," + scale + "\n2" + scale.substr(1) + ",0\n");
    const Result r = run({"sample", "--in", in, "--count", "9"});
    ASSERT_EQ(r.status, 0) << scale << ": " << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos);
    EXPECT_EQ(r.out.find("inf"), std::string::npos);
  }
  // Below 1e-290 the data is subnormal (and a3 ~ 1/h^2 would overflow), at 1e300 the coefficients
  // underflow (the cubic would miss its data): a clear error either way.
  const Result tiny = run({"sample", "--in", write("t.csv", "0,0\n1e-300,1e-300\n2e-300,0\n"), "--count", "3"});
  expect_one_line_error(tiny, 1, "below 1e-150 in magnitude");
  const Result huge = run({"sample", "--in", write("h.csv", "0,0\n1e300,1e300\n2e300,0\n"), "--count", "3"});
  expect_one_line_error(huge, 1, "above 1e150 in magnitude");
}

TEST_F(Cli, BadUsageExitsTwo) {
  const std::string in = write("p.csv", "0,0\n1,1\n");
  for (std::string count : {"0", "1", "-1", "1e30", "abc", "2.5"}) {
    const Result r = run({"sample", "--in", in, "--count", count});
    EXPECT_EQ(r.status, 2) << count << ": " << r.err;
    EXPECT_THAT(r.err, StartsWith("splinepace: error: ")) << count;
  }
  EXPECT_EQ(run({"sample", "--in", in}).status, 2);
  EXPECT_EQ(run({"sample", "--in", in, "--count", "5", "--rule", "bogus"}).status, 2);
  EXPECT_EQ(run({"bogus"}).status, 2);
  EXPECT_EQ(run({}).status, 2);
}

TEST_F(Cli, OutputIsWrittenCompletelyOrNotAtAll) {
  const std::string in = write("p.csv", "0,0\n1,1\n1,1\n");
  const Result r = run({"sample", "--in", in, "--count", "5", "--out", path("o.csv")});
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(std::filesystem::exists(path("o.csv")));
  const std::string good = write("q.csv", "0,0\n1,1\n");
  const Result same = run({"sample", "--in", good, "--count", "5", "--out", good});
  EXPECT_EQ(same.status, 2);
  EXPECT_EQ(slurp(good), "0,0\n1,1\n");
  const Result unwritable = run({"sample", "--in", good, "--count", "5", "--out", path("no/such/dir/o.csv")});
  expect_one_line_error(unwritable, 1, "cannot create the output file");
  for (const auto& e : std::filesystem::directory_iterator(dir_))
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr(".tmp."))) << "temporary file left behind";
}

TEST_F(Cli, ImplicitPrintsCoefficientsThatVanishOnTheCurve) {
  for (bool local : {false, true}) {
    std::vector<std::string> args{"implicit", "--in", figure8(), "--extra", "last", "--out", path("i.json")};
    if (local) args.push_back("--local");
    const Result r = run(args);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(path("i.json")));
    EXPECT_EQ(j["form"], local ? "local" : "global");
    ASSERT_EQ(j["segments"].size(), 19u);
    for (const auto& seg : j["segments"]) {
      // F at the segment's midpoint, from the printed a, b and A..J, is ~0 next to |grad F|.
      const double t = seg["t_length"].get<double>() / 2;
      auto cubic = [t](const nlohmann::json& c) {
        return c[0].get<double>() + t * (c[1].get<double>() + t * (c[2].get<double>() + t * c[3].get<double>()));
      };
      double x = cubic(seg["a"]), y = cubic(seg["b"]);
      if (local) x -= seg["origin"][0].get<double>(), y -= seg["origin"][1].get<double>();
      auto k = [&](const char* n) { return seg[n].get<double>(); };
      const double f = k("A") * x * x * x + k("B") * y * y * y + k("C") * x * x * y + k("D") * x * y * y +
                       k("E") * x * x + k("F") * y * y + k("G") * x * y + k("H") * x + k("I") * y + k("J");
      const double fx = 3 * k("A") * x * x + 2 * k("C") * x * y + k("D") * y * y + 2 * k("E") * x + k("G") * y + k("H");
      const double fy = 3 * k("B") * y * y + k("C") * x * x + 2 * k("D") * x * y + 2 * k("F") * y + k("G") * x + k("I");
      EXPECT_LE(std::fabs(f), 1e-9 * std::hypot(fx, fy) * 100) << seg["segment"];
    }
    EXPECT_EQ(j["segments"][18]["runout"], true);
  }
  expect_one_line_error(run({"implicit", "--in", "-"}, "0,0,0\n1,1,1\n"), 2, "planar curves only");
}

TEST_F(Cli, PaperMethodReportsWhatItCostsInAccuracy) {
  const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--count", "41", "--method", "paper",
                        "--out", path("p.json")});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(path("p.json")));
  ASSERT_EQ(j["samples"].size(), 41u);
  const auto& p = j["summary"]["paper"];
  EXPECT_NEAR(p["max_rel_spacing_error"].get<double>(), 0.785, 0.00785);  // paper-notes §4, 1 %
  EXPECT_NEAR(p["rms_rel_spacing_error"].get<double>(), 0.175, 0.00175);
  EXPECT_NEAR(p["raw_end_overshoot"].get<double>(), 4.58e-2, 4.58e-4);
  EXPECT_EQ(p["stats"]["on_data_point"], 2);
  const auto& mid = j["samples"][20];
  EXPECT_NEAR(std::hypot(mid["x"].get<double>(), mid["y"].get<double>()), 0.527, 0.00527);
  EXPECT_EQ(j["samples"][40]["x"], 0.0);
  for (std::vector<std::string> opt : {std::vector<std::string>{"--carry", "linear"}, {"--correction", "index"},
                                       {"--correction", "none"}, {"--grad", "implicit-local"},
                                       {"--grad", "parametric"}, {"--length", "exact"}, {"--m1", "20"}}) {
    std::vector<std::string> args{"sample", "--in", figure8(), "--extra", "last", "--count", "41", "--method", "paper"};
    args.insert(args.end(), opt.begin(), opt.end());
    const Result o = run(args);
    EXPECT_EQ(o.status, 0) << opt[0] << " " << opt[1] << ": " << o.err;
    EXPECT_EQ(csv_rows(o.out).size(), 42u);
  }
  expect_one_line_error(run({"sample", "--in", "-", "--count", "3", "--method", "paper"}, "0,0,0\n1,1,1\n2,0,1\n"), 2,
                        "planar curves only");
}

TEST_F(Cli, SummaryOnlyPrintsJson) {
  const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--count", "1000", "--summary-only"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["count"], 1000);
  EXPECT_TRUE(j.contains("timings_ms"));
}

namespace {

std::string cos43_increments() {
  std::string text = "# Fig. 6: d_i = |cos(pi i / 21)|, i = 1..42\n";
  for (int i = 1; i <= 42; ++i) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g\n", std::fabs(std::cos(M_PI * i / 21.0)));
    text += buf;
  }
  return text;
}

double distance_to_origin(const nlohmann::json& sample) {
  return std::hypot(sample["x"].get<double>(), sample["y"].get<double>());
}

}  // namespace

TEST_F(Cli, CurvatureRuleReproducesFigureFive) {
  // paper-notes §3, Fig. 5: sample 21 is 7.5 units off the crossing by the paper's method
  // and 7.3 by the exact one (given to 2 digits: allow 1 % of 7.5).
  for (const std::string method : {"paper", "exact"}) {
    const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "curvature", "--count", "41",
                          "--method", method, "--out", path("c.json")});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(path("c.json")));
    ASSERT_EQ(j["samples"].size(), 41u);
    EXPECT_EQ(j["summary"]["rule"]["name"], "curvature");
    EXPECT_NEAR(distance_to_origin(j["samples"][20]), method == "paper" ? 7.5 : 7.3, 0.075) << method;
    EXPECT_EQ(j["samples"][40]["x"], 0.0);
    // Slow in the loops, fast on the diagonals: the largest step is many times the smallest.
    double lo = 1e300, hi = 0;
    for (std::size_t k = 1; k < 41; ++k) {
      const double ds = j["samples"][k]["s"].get<double>() - j["samples"][k - 1]["s"].get<double>();
      lo = std::min(lo, ds);
      hi = std::max(hi, ds);
    }
    EXPECT_GT(hi / lo, 3.0) << method;
  }
  // The parameter-space reading moves the samples.
  const Result a = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "curvature", "--count", "41"});
  const Result b = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "curvature", "--count", "41",
                        "--curv-measure", "dt"});
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_NE(a.out, b.out);
  // In 3D the exact method takes the curvature rule too.
  const Result d = run({"sample", "--in", "-", "--rule", "curvature", "--count", "5"}, "0,0,0\n1,1,0\n2,0,1\n3,1,1\n");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(csv_rows(d.out).size(), 6u);
}

TEST_F(Cli, IncrementsAndPositionsRules) {
  const std::string inc = write("cos.txt", cos43_increments());
  for (const std::string method : {"exact", "paper"}) {
    const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "increments", "--increments", inc,
                          "--method", method, "--out", path("i.json")});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(slurp(path("i.json")));
    ASSERT_EQ(j["samples"].size(), 43u);  // 42 increments + the first sample
    EXPECT_EQ(j["summary"]["count"], 43);
    EXPECT_EQ(j["summary"]["rule"]["file"], inc);
    if (method == "exact") {
      // Each target step is L d_i / sum(d): the rule's spacing, placed to rounding.
      double sum = 0;
      for (int i = 1; i <= 42; ++i) sum += std::fabs(std::cos(M_PI * i / 21.0));
      const double L = j["summary"]["length"].get<double>();
      for (int i = 1; i <= 42; ++i) {
        const double ds = j["samples"][i]["s"].get<double>() - j["samples"][i - 1]["s"].get<double>();
        EXPECT_NEAR(ds, L * std::fabs(std::cos(M_PI * i / 21.0)) / sum, 1e-10 * L) << i;
      }
    }
  }
  // The same motion as positions: u_1 = 0, u_{k+1} = u_k + d_k.
  std::string pos = "u\n0\n";
  double u = 0;
  for (int i = 1; i <= 42; ++i) {
    u += std::fabs(std::cos(M_PI * i / 21.0));
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g\n", u);
    pos += buf;
  }
  const std::string posf = write("pos.csv", pos);
  const Result a = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "increments", "--increments", inc});
  const Result b = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "positions", "--positions", posf,
                        "--count", "43"});
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ra = csv_rows(a.out), rb = csv_rows(b.out);
  ASSERT_EQ(ra.size(), rb.size());
  for (std::size_t k = 1; k < ra.size(); ++k) EXPECT_NEAR(std::stod(ra[k][6]), std::stod(rb[k][6]), 1e-9) << k;
}

TEST_F(Cli, BadRuleFilesNameTheLine) {
  const std::string f8 = figure8();
  auto sample = [&](const std::string& rule, const std::string& file, const std::string& text) {
    return run({"sample", "--in", f8, "--rule", rule, "--" + rule, write(file, text)});
  };
  expect_one_line_error(sample("increments", "neg.txt", "1\n# c\n2\n-0.5\n1\n"), 1, "neg.txt:4: increment 3 is negative");
  expect_one_line_error(sample("increments", "nan.txt", "1\nnan\n"), 1, "nan.txt:2:");
  expect_one_line_error(sample("increments", "zero.txt", "0\n0\n0\n"), 1, "zero.txt:3: all relative positions are equal");
  expect_one_line_error(sample("increments", "big.txt", "1e308\n1e308\n"), 1, "big.txt:2: increments overflow");
  expect_one_line_error(sample("positions", "dec.txt", "0\n1\n\n0.5\n2\n"), 1,
                        "dec.txt:4: relative position 3 decreases");
  expect_one_line_error(sample("positions", "one.txt", "5\n"), 1, "one.txt: need at least 2 relative positions");
  expect_one_line_error(sample("positions", "eq.txt", "2\n2\n"), 1, "eq.txt:2: all relative positions are equal");
  expect_one_line_error(sample("positions", "two.txt", "0,1\n1,2\n"), 1, "two.txt:1: expected one number per line");
  expect_one_line_error(sample("positions", "word.txt", "0\nfast\n"), 1, "word.txt:2:");
  expect_one_line_error(sample("positions", "empty.txt", ""), 1, "empty.txt: no numbers");
  expect_one_line_error(run({"sample", "--in", f8, "--rule", "positions", "--positions", path("missing.txt")}), 1,
                        "missing.txt: cannot open");
  // Usage: a file rule and its file go together; --count must agree with the file.
  const std::string ok = write("ok.txt", "0\n1\n3\n");
  expect_one_line_error(run({"sample", "--in", f8, "--rule", "positions"}), 2, "--rule positions needs --positions FILE");
  expect_one_line_error(run({"sample", "--in", f8, "--count", "3", "--increments", ok}), 2,
                        "--increments needs --rule increments");
  expect_one_line_error(run({"sample", "--in", f8, "--rule", "positions", "--positions", ok, "--count", "4"}), 2,
                        "--count 4 gives 4 samples but");
  expect_one_line_error(run({"sample", "--in", f8, "--count", "4", "--curv-measure", "dt"}), 2,
                        "--curv-measure needs --rule curvature");
  expect_one_line_error(run({"sample", "--in", f8, "--rule", "curvature"}), 2, "how many samples?");
  EXPECT_EQ(run({"sample", "--in", f8, "--rule", "positions", "--positions", ok, "--count", "3"}).status, 0);
}

TEST_F(Cli, CurvatureRuleRefusesAStraightLine) {
  for (const std::string method : {"exact", "paper"})
    expect_one_line_error(run({"sample", "--in", "-", "--rule", "curvature", "--count", "5", "--method", method},
                              "0,0\n1,0.5\n3,1.5\n3.5,1.75\n"),
                          1, "needs a path that bends");
}

namespace {

nlohmann::json run_json(const std::function<Result(const std::vector<std::string>&)>& run, std::vector<std::string> args) {
  args.insert(args.end(), {"--format", "json"});
  const Result r = run(args);
  EXPECT_EQ(r.status, 0) << r.err;
  return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json::object();
}

/// The CSS cubic-bezier by bisection in long double, independent of the library.
double css_bezier(double x1, double y1, double x2, double y2, double theta) {
  using R = long double;
  if (theta <= 0) return 0;
  if (theta >= 1) return 1;
  const auto bez = [](R a, R b, R p) { return 3 * (1 - p) * (1 - p) * p * a + 3 * (1 - p) * p * p * b + p * p * p; };
  R lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) ((bez(x1, x2, (lo + hi) / 2) < theta) ? lo : hi) = (lo + hi) / 2;
  return static_cast<double>(bez(y1, y2, (lo + hi) / 2));
}

}  // namespace

TEST_F(Cli, MotionRulesHoldTheirDefiningProperty) {
  const auto go = [&](std::vector<std::string> a) { return run(a); };
  const std::vector<std::string> base{"sample", "--in", figure8(), "--extra", "last"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = base;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_json(go, a);
  };
  // accel from rest: s_k proportional to (k - 1)^2, to 1e-10 of L.
  {
    const auto j = with({"--rule", "accel", "--count", "21"});
    const double L = j["summary"]["length"].get<double>();
    for (int k = 0; k < 21; ++k)
      EXPECT_NEAR(j["samples"][k]["s"].get<double>() / L, k * k / 400.0, 1e-10) << k;
    EXPECT_EQ(j["summary"]["rule"]["v0"], 0.0);
  }
  // accel from v0 = 1 to v1 = 3: u = theta + theta^2, over u(1) = 2.
  {
    const auto j = with({"--rule", "accel", "--v0", "1", "--v1", "3", "--count", "11"});
    const double L = j["summary"]["length"].get<double>();
    for (int k = 0; k < 11; ++k) {
      const double th = k / 10.0;
      EXPECT_NEAR(j["samples"][k]["s"].get<double>() / L, (th + th * th) / 2, 1e-10) << k;
    }
  }
  // ease: s / L is the CSS curve at every sample.
  {
    const auto j = with({"--rule", "ease", "--ease", "cubic-bezier(0.1, 0.7, 1.0, 0.1)", "--count", "41"});
    const double L = j["summary"]["length"].get<double>();
    for (int k = 0; k < 41; ++k)
      EXPECT_NEAR(j["samples"][k]["s"].get<double>() / L, css_bezier(0.1, 0.7, 1.0, 0.1, k / 40.0), 1e-10) << k;
  }
  // increments: --increments-expr gives the same motion as the file, in the given ratios.
  {
    const auto a = with({"--rule", "increments", "--increments-expr", "abs(cos(pi*i/21))", "--count", "43"});
    const auto b = with({"--rule", "increments", "--increments", write("cos.txt", cos43_increments())});
    double sum = 0;
    for (int i = 1; i <= 42; ++i) sum += std::fabs(std::cos(M_PI * i / 21.0));
    const double L = a["summary"]["length"].get<double>();
    for (int i = 1; i <= 42; ++i) {
      const double ds = a["samples"][i]["s"].get<double>() - a["samples"][i - 1]["s"].get<double>();
      EXPECT_NEAR(ds / L, std::fabs(std::cos(M_PI * i / 21.0)) / sum, 1e-10) << i;
      EXPECT_NEAR(a["samples"][i]["s"].get<double>(), b["samples"][i]["s"].get<double>(), 1e-10 * L);
    }
  }
}

TEST_F(Cli, SpeedRuleWithFeatures) {
  const std::string f = write("size.csv", "s,size\n0,1\n0.5,3\n1,1\n");
  const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--rule", "speed", "--features", f,
                        "--speed-expr", "1/(size*(1+10*kappa))", "--count", "31", "--fps", "30", "--out", path("v.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(slurp(path("v.csv")));
  ASSERT_EQ(rows.size(), 32u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"k", "segment", "t", "tau", "x", "y", "s", "L", "time", "speed", "accel",
                                               "vx", "vy", "a_normal"}));
  EXPECT_EQ(rows[31][8], "1");  // D = (M - 1) / F = 1 s
  // Equal time steps: ds / v must be about constant. With v from the same expression at
  // the sample, the step's ds / v(mid) agrees to the first order of the step: a loose check
  // that the spacing follows the speed (the exact check is Motion.SpeedRuleSharesTimeEqually).
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_GT(std::stod(rows[k][9]), 0.0);
    EXPECT_NEAR(std::hypot(std::stod(rows[k][11]), std::stod(rows[k][12])), std::stod(rows[k][9]),
                1e-9 * std::stod(rows[k][9]));
  }
  // Bad input.
  expect_one_line_error(run({"sample", "--in", figure8(), "--rule", "speed", "--speed-expr", "1/(1+10*kap", "--count", "5"}),
                        2, "--speed-expr '1/(1+10*kap': unexpected token \"kap\" found at position 8");
  expect_one_line_error(run({"sample", "--in", figure8(), "--rule", "speed", "--speed-expr", "x", "--count", "5"}), 1,
                        "the speed is 0 at arc length 0");
  expect_one_line_error(run({"sample", "--in", figure8(), "--rule", "speed", "--speed-expr", "size", "--count", "5",
                             "--features", write("bad.csv", "s,size\n0.5,1\n0.1,2\n")}),
                        1, "bad.csv:3: s must increase strictly");
  expect_one_line_error(run({"sample", "--in", figure8(), "--rule", "speed", "--count", "5"}), 2, "needs --speed-expr");
}

TEST_F(Cli, TimeAxisColumnsAndCounts) {
  // M = round(D F) + 1; uniform speed L / D exactly, no acceleration.
  const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--duration", "2", "--fps", "10"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 22u);
  const double L = std::stod(rows[21][7]);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_NEAR(std::stod(rows[k][8]), 0.1 * static_cast<double>(k - 1), 1e-15);
    EXPECT_NEAR(std::stod(rows[k][9]), L / 2, 1e-12 * L);
    EXPECT_EQ(std::stod(rows[k][10]), 0.0);
  }
  // Position rules: central differences of s.
  const auto j = nlohmann::json::parse(
      run({"sample", "--in", figure8(), "--extra", "last", "--rule", "curvature", "--count", "41", "--fps", "40",
           "--format", "json"})
          .out);
  EXPECT_EQ(j["summary"]["time"]["kinematics"], "central differences of s");
  const auto& s = j["samples"];
  EXPECT_NEAR(s[10]["speed"].get<double>(), (s[11]["s"].get<double>() - s[9]["s"].get<double>()) / (2.0 / 40), 1e-9);
  expect_one_line_error(run({"sample", "--in", figure8(), "--count", "5", "--duration", "1", "--fps", "10"}), 2,
                        "--count 5 gives 5 samples but --duration x --fps");
  expect_one_line_error(run({"sample", "--in", figure8(), "--fps", "10"}), 2, "how many samples?");
  expect_one_line_error(run({"sample", "--in", figure8(), "--count", "5", "--duration", "-1"}), 2,
                        "--duration must be a positive");
}

TEST_F(Cli, ClosedLoopsLapsAndBackEasing) {
  const std::string circle = write("c.csv", "1,0\n0,1\n-1,0\n0,-1\n");
  const Result r = run({"sample", "--in", circle, "--end", "periodic", "--count", "9", "--laps", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0].back(), "lap");
  const double loop = std::stod(rows[5][6]);  // sample 5 starts lap 2 at P_1
  EXPECT_EQ(rows[5][8], "2");
  EXPECT_EQ(rows[5][1], "1");
  EXPECT_EQ(rows[5][2], "0");
  EXPECT_NEAR(std::stod(rows[9][6]), 2 * loop, 1e-12);  // s is the distance travelled
  EXPECT_EQ(rows[9][8], "2");
  EXPECT_EQ(rows[9][4], "1");  // back on P_1, as the end of the last segment
  EXPECT_EQ(rows[9][5], "0");
  // A back easing wraps around a closed path; on an open one it is refused, and the paper's
  // method refuses any backward motion.
  const std::string back = "cubic-bezier(0.5, -0.6, 0.5, 1.6)";
  const Result c = run({"sample", "--in", circle, "--end", "periodic", "--rule", "ease", "--ease", back, "--count", "9"});
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_LT(std::stod(csv_rows(c.out)[2][6]), 0.0);
  expect_one_line_error(run({"sample", "--in", figure8(), "--rule", "ease", "--ease", back, "--count", "9"}), 1,
                        "off the open path");
  expect_one_line_error(
      run({"sample", "--in", figure8(), "--rule", "ease", "--ease", back, "--count", "9", "--method", "paper"}), 1,
      "the paper's method needs positions that never decrease");
  expect_one_line_error(run({"sample", "--in", figure8(), "--count", "9", "--laps", "2"}), 2, "--laps needs a closed path");
  // An easing with a vertical tangent has unbounded speed there: fine for positions, an
  // error (not Inf) when the time axis asks for the speed.
  const std::string vertical = "cubic-bezier(0.1, 0.7, 1.0, 0.1)";
  EXPECT_EQ(run({"sample", "--in", figure8(), "--rule", "ease", "--ease", vertical, "--count", "9"}).status, 0);
  expect_one_line_error(
      run({"sample", "--in", figure8(), "--rule", "ease", "--ease", vertical, "--count", "9", "--fps", "8"}), 1,
      "vertical tangent");
}

TEST_F(Cli, CurvatureVariants) {
  const std::string line = "0,0\n1,0.5\n3,1.5\n3.5,1.75\n";
  expect_one_line_error(run({"sample", "--in", "-", "--rule", "curvature", "--count", "5"}, line), 1, "--floor");
  // With a floor, a straight line is constant speed.
  const Result f = run({"sample", "--in", "-", "--rule", "curvature", "--count", "5", "--floor", "1"}, line);
  ASSERT_EQ(f.status, 0) << f.err;
  const auto rows = csv_rows(f.out);
  const double L = std::stod(rows[5][6]);
  for (std::size_t k = 1; k <= 5; ++k) EXPECT_NEAR(std::stod(rows[k][6]), L * static_cast<double>(k - 1) / 4.0, 1e-10 * L);
  // kappa, a floor and the polyline axis each move the samples.
  const std::vector<std::string> base{"sample", "--in", figure8(), "--extra", "last", "--rule", "curvature", "--count", "41"};
  const std::string plain = run(base).out;
  for (std::vector<std::string> opt : {std::vector<std::string>{"--measure", "kappa"}, {"--floor", "0.5"},
                                       {"--axis", "polyline"}}) {
    std::vector<std::string> a = base;
    a.insert(a.end(), opt.begin(), opt.end());
    const Result o = run(a);
    ASSERT_EQ(o.status, 0) << o.err;
    EXPECT_NE(o.out, plain) << opt[0];
  }
  expect_one_line_error(run({"sample", "--in", figure8(), "--count", "5", "--floor", "1"}), 2, "--floor needs --rule curvature");
}

namespace {

std::string capture(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

}  // namespace

TEST_F(Cli, FiguresMatchTheGoldenSamples) {
  const Result r = run({"figures", "--out", path("figs")});
  ASSERT_EQ(r.status, 0) << r.err;
  // The numbers behind Figs. 4-6, pinned: both methods' sample positions to 1e-9 (the
  // coordinates are ~100; rounding differences between builds are ~1e-13).
  for (const char* name : {"fig4.csv", "fig5.csv", "fig6.csv"}) {
    const auto got = csv_rows(slurp(path("figs/") + name));
    const auto want = csv_rows(slurp(std::string(SPLINEPACE_GOLDEN_DIR "/") + name));
    ASSERT_EQ(got.size(), want.size()) << name;
    ASSERT_EQ(got[0], want[0]) << name;
    for (std::size_t k = 1; k < want.size(); ++k)
      for (std::size_t c = 1; c < want[k].size(); ++c)
        EXPECT_NEAR(std::stod(got[k][c]), std::stod(want[k][c]), 1e-9) << name << " row " << k << " " << want[0][c];
  }
  for (const char* f : {"fig1.svg", "fig1.csv", "fig3.svg", "fig3.csv", "errors.svg", "errors.csv", "anim.svg"})
    EXPECT_TRUE(std::filesystem::exists(path("figs/") + f)) << f;
  // The demo prints the summary table with the paper-notes §4 figures.
  const Result d = run({"demo", "--out", path("demo")});
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_THAT(d.out, HasSubstr("uniform                     paper   41  0.7855"));
  EXPECT_THAT(d.out, HasSubstr("#21: 0.527"));
}

TEST_F(Cli, FigureSvgsParseHoldTheirMarkersAndRender) {
  const std::string xmllint = SPLINEPACE_XMLLINT, rsvg = SPLINEPACE_RSVG;
  if (xmllint.empty() || rsvg.empty()) GTEST_SKIP() << "xmllint or rsvg-convert not installed (scripts/install-deps)";
  ASSERT_EQ(run({"figures", "--out", path("figs")}).status, 0);
  ASSERT_EQ(run({"sample", "--in", figure8(), "--extra", "last", "--count", "81", "--svg", path("run.svg"), "--animate",
                 path("anim.svg"), "--out", path("run.csv")})
                .status,
            0);
  const auto count = [&](const std::string& file, const std::string& cls) {
    return std::stoi(capture(shell_quote(xmllint) + " --xpath \"count(//*[@class='" + cls + "'])\" " +
                             shell_quote(file) + " 2>&1"));
  };
  struct Want {
    const char* file;
    int paper, exact, data;
  };
  for (const Want w : {Want{"fig4.svg", 41, 41, 20}, Want{"fig5.svg", 41, 41, 20}, Want{"fig6.svg", 43, 43, 20},
                       Want{"fig3.svg", 0, 0, 20}}) {
    const std::string f = path("figs/") + w.file;
    EXPECT_EQ(std::system((shell_quote(xmllint) + " --noout " + shell_quote(f)).c_str()), 0) << w.file;
    EXPECT_EQ(count(f, "sample paper"), w.paper) << w.file;
    EXPECT_EQ(count(f, "sample exact"), w.exact) << w.file;
    EXPECT_EQ(count(f, "data"), w.data) << w.file;
  }
  EXPECT_EQ(count(path("run.svg"), "sample"), 81);
  EXPECT_EQ(count(path("anim.svg"), "mover"), 1);
  // Each renders to a PNG far larger than a blank page of the same size compresses to.
  write("blank.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"520\"><rect width=\"600\" "
                     "height=\"520\" fill=\"#fff\"/></svg>");
  ASSERT_EQ(std::system((shell_quote(rsvg) + " " + shell_quote(path("blank.svg")) + " -o " + shell_quote(path("blank.png")))
                            .c_str()),
            0);
  const auto blank = std::filesystem::file_size(path("blank.png"));
  for (const std::string f : {"figs/fig1", "figs/fig3", "figs/fig4", "figs/fig5", "figs/fig6", "figs/errors",
                              "figs/anim", "run", "anim"}) {
    const std::string png = path(f + ".png");
    ASSERT_EQ(std::system((shell_quote(rsvg) + " " + shell_quote(path(f + ".svg")) + " -o " + shell_quote(png)).c_str()), 0)
        << f;
    EXPECT_GT(std::filesystem::file_size(png), 5 * blank) << f;
  }
  expect_one_line_error(run({"sample", "--in", figure8(), "--count", "200000", "--svg", path("x.svg")}), 2,
                        "at most 100000 samples");
  // A 3D run with frames: the orthographic view with the samples and the frames' axes (three
  // lines at each of 24 evenly spaced samples and the last), and the animation's script.
  std::string helix;
  for (int k = 0; k <= 64; ++k)
    helix += std::to_string(std::cos(k * 0.3)) + "," + std::to_string(std::sin(k * 0.3)) + "," + std::to_string(0.1 * k) + "\n";
  const std::string in3 = write("helix.csv", helix);
  ASSERT_EQ(run({"sample", "--in", in3, "--count", "240", "--frame", "rmf", "--svg", path("h.svg"), "--animate",
                 path("h_anim.svg"), "--summary-only"})
                .status,
            0);
  for (const char* f : {"h.svg", "h_anim.svg"})
    EXPECT_EQ(std::system((shell_quote(xmllint) + " --noout " + shell_quote(path(f))).c_str()), 0) << f;
  EXPECT_EQ(count(path("h.svg"), "sample"), 240);
  EXPECT_EQ(count(path("h.svg"), "axis"), 3 * (24 + 1));
  EXPECT_NE(slurp(path("h_anim.svg")).find("<script>"), std::string::npos);
  ASSERT_EQ(std::system((shell_quote(rsvg) + " " + shell_quote(path("h.svg")) + " -o " + shell_quote(path("h.png"))).c_str()), 0);
  EXPECT_GT(std::filesystem::file_size(path("h.png")), 5 * blank);
}

TEST_F(Cli, FastMethodStaysWithinItsBound) {
  for (const std::string tol : {"1e-6", "1e-3"}) {
    const Result r = run({"sample", "--in", figure8(), "--extra", "last", "--count", "2001", "--method", "fast",
                          "--tolerance", tol, "--format", "json"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const double L = j["summary"]["length"].get<double>(), step = L / 2000;
    const double bound = j["summary"]["fast"]["estimated_error_bound"].get<double>();
    EXPECT_LE(bound, std::stod(tol) * step);
    // s is the exact arc length of each placed sample, L its target.
    for (const auto& s : j["samples"]) EXPECT_LE(std::fabs(s["s"].get<double>() - s["L"].get<double>()), bound + 1e-12 * L);
    EXPECT_EQ(j["samples"][2000]["x"], 0.0);
  }
  expect_one_line_error(run({"sample", "--in", figure8(), "--count", "5", "--method", "fast", "--tolerance", "0"}), 2,
                        "--tolerance");
}

TEST_F(Cli, OtherCurvesAndSvgPaths) {
  // An SVG file: the path picked by id, its group's transform applied exactly.
  const std::string svg = write("drawing.svg",
                                "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\">\n"
                                "<g transform=\"translate(10,20) scale(2)\">\n"
                                "<path id=\"other\" d=\"M 0 0 L 1 1\"/>\n"
                                "<path id=\"wave\" d=\"M 0 0 C 10 20, 30 20, 40 0 S 70 -20, 80 0\"/>\n"
                                "</g></svg>\n");
  const Result r = run({"sample", "--in", svg, "--path-id", "wave", "--count", "9", "--format", "json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["summary"]["curve"], "bezier");
  EXPECT_EQ(j["summary"]["segments"], 2);
  EXPECT_EQ(j["samples"][0]["x"], 10.0);   // (0, 0) -> (10, 20)
  EXPECT_EQ(j["samples"][0]["y"], 20.0);
  EXPECT_EQ(j["samples"][8]["x"], 170.0);  // (80, 0) -> (170, 20)
  // The same path as --svg-path data with the transform written out gives the same samples.
  const Result d = run({"sample", "--svg-path", "M 10 20 C 30 60, 70 60, 90 20 S 150 -20, 170 20", "--count", "9",
                        "--format", "json"});
  ASSERT_EQ(d.status, 0) << d.err;
  const auto k = nlohmann::json::parse(d.out);
  for (std::size_t i = 0; i < 9; ++i)
    EXPECT_NEAR(k["samples"][i]["s"].get<double>(), j["samples"][i]["s"].get<double>(), 1e-9);
  expect_one_line_error(run({"sample", "--in", svg, "--count", "9"}), 2, "choose one with --path-id (other, wave)");
  expect_one_line_error(run({"sample", "--in", svg, "--path-id", "nope", "--count", "9"}), 2, "no path with id 'nope'");
  expect_one_line_error(run({"sample", "--svg-path", "M 0 0 A 1 1 0 0 1 2 0", "--count", "3"}), 1, "arcs (A)");
  // Broken SVG files: one line naming the file and the problem.
  const struct {
    const char* name;
    const char* text;
    const char* fragment;
  } bad[] = {{"broken.svg", "<svg><path d=\"M 0 0 L 1 1\"", "broken.svg:1: not valid XML"},
             {"transform.svg", "<svg><g transform=\"foo(1)\"><path d=\"M 0 0 L 1 1\"/></g></svg>", "unsupported transform 'foo'"},
             {"nod.svg", "<svg><path/></svg>", "the path has no d attribute"},
             {"html.svg", "<html/>", "not an SVG file"},
             {"empty.svg", "<svg></svg>", "no <path> element"}};
  for (const auto& b : bad) expect_one_line_error(run({"sample", "--in", write(b.name, b.text), "--count", "3"}), 1, b.fragment);
  // Catmull-Rom and Kochanek-Bartels (TCB columns) under every method.
  const std::string tcb = write("tcb.csv", "x,y,tension,continuity,bias\n0,0,0,0,0\n1,2,0.5,0,0\n3,1,0,-0.5,0.2\n4,3,0,0,0\n");
  for (const std::string curve : {"catmull-rom", "kochanek-bartels"})
    for (const std::string method : {"exact", "fast"}) {
      const Result c = run({"sample", "--in", tcb, "--curve", curve, "--alpha", "0.5", "--count", "11", "--method", method});
      ASSERT_EQ(c.status, 0) << curve << " " << method << ": " << c.err;
      const auto rows = csv_rows(c.out);
      EXPECT_EQ(rows.back()[4], "4");  // ends on the last point exactly
      EXPECT_EQ(rows.back()[5], "3");
    }
  expect_one_line_error(run({"sample", "--in", tcb, "--curve", "catmull-rom", "--end", "clamped", "--count", "5"}), 2,
                        "takes --end natural (open) or periodic (closed) only");
  expect_one_line_error(run({"sample", "--in", figure8(), "--curve", "bezier", "--count", "5"}), 1, "3k + 1 points");
  ASSERT_EQ(run({"figures", "--out", path("figs")}).status, 0);
  EXPECT_TRUE(std::filesystem::exists(path("figs/curves.svg")));
  EXPECT_TRUE(std::filesystem::exists(path("figs/bezier.svg")));
}

TEST_F(Cli, PaperMethodOnOtherCurvesWithARunOut) {
  // The paper's method needs room past P_n; --extra gives every open curve a run-out segment.
  const std::string pts = write("walk.csv", "0,0\n10,20\n30,25\n45,5\n60,-10\n80,0\n");
  const std::vector<std::pair<std::vector<std::string>, std::array<std::string, 2>>> cases = {
      {{"--svg-path", "M 0 0 C 10 20, 30 20, 40 0 S 70 -20, 80 0 L 100 -10", "--extra", "reflect"}, {"100", "-10"}},
      {{"--in", pts, "--curve", "catmull-rom", "--extra", "reflect"}, {"80", "0"}},
      {{"--in", pts, "--curve", "catmull-rom", "--alpha", "0", "--extra", "last"}, {"60", "-10"}},
      {{"--in", pts, "--curve", "kochanek-bartels", "--extra", "reflect"}, {"80", "0"}}};
  for (const auto& [input, end] : cases) {
    std::vector<std::string> args{"sample", "--count", "41", "--method", "paper"};
    args.insert(args.end(), input.begin(), input.end());
    const Result r = run(args);
    ASSERT_EQ(r.status, 0) << input[1] << ": " << r.err;
    const auto rows = csv_rows(r.out);
    ASSERT_EQ(rows.size(), 42u);
    // From the output itself: s is each sample's exact arc length, L the rule's (on the paper's
    // polyline length axis). The paper's
    // method is first order; on the figure-eight at M = 41 its worst step is 0.785 of the ideal
    // one (paper-notes §4). A bound of half a step on these gentler paths still catches a walk
    // that loses its way (a bracket that spans a turning point gave 21 steps).
    const double length = std::stod(rows.back()[7]);
    const double step = length / 40;
    double worst = 0;
    for (std::size_t k = 2; k < rows.size(); ++k) {
      const double ds = std::stod(rows[k][6]) - std::stod(rows[k - 1][6]);
      const double dl = std::stod(rows[k][7]) - std::stod(rows[k - 1][7]);
      worst = std::max(worst, std::fabs(ds - dl) / step);
    }
    EXPECT_LT(worst, 0.5) << input[1];
    EXPECT_EQ(rows.back()[4], end[0]) << input[1];  // ends on P_n exactly, not on the run-out
    EXPECT_EQ(rows.back()[5], end[1]) << input[1];
  }
  expect_one_line_error(run({"sample", "--svg-path", "M 0 0 C 1 1 2 1 3 0", "--extra", "last", "--count", "5"}), 2,
                        "use --extra reflect");
  expect_one_line_error(run({"sample", "--in", pts, "--curve", "catmull-rom", "--end", "periodic", "--extra", "reflect",
                             "--count", "5"}),
                        2, "--extra needs an open path");
}

// The output is byte-identical for any thread count, for every method: blocks of samples start
// their march at fixed indices whatever worker takes them (200001 samples: four chunks).
TEST_F(Cli, ThreadsGiveTheSameBytes) {
  std::string walk;
  double x = 0, y = 0;
  for (int i = 0; i < 500; ++i, x += 1.0 + 0.5 * std::sin(i), y += std::cos(1.7 * i)) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g,%.17g\n", x, y);
    walk += buf;
  }
  const std::string in = write("walk.csv", walk);
  for (const char* method : {"exact", "fast", "paper"}) {
    std::string first;
    for (const char* threads : {"1", "2", "4"}) {
      const std::string out = path(std::string(method) + threads + ".csv");
      const Result r = run({"sample", "--in", in, "--count", "200001", "--fps", "100", "--method", method, "--threads",
                            threads, "--out", out});
      ASSERT_EQ(r.status, 0) << r.err;
      const std::string text = slurp(out);
      ASSERT_GT(text.size(), 200001u * 20);
      if (first.empty()) first = text;
      else EXPECT_TRUE(text == first) << method << " with " << threads << " threads differs from 1 thread";
    }
  }
}

// Rows are made in chunks of 65536 by several workers and written in order: across chunk
// and worker boundaries the JSON output has every k once, in order, with the CSV's values.
TEST_F(Cli, ChunkedOutputKeepsTheOrderAcrossChunksAndWorkers) {
  const std::string in = write("line.csv", "0,0\n1,0.5\n2,-0.5\n3,1\n4,0\n");
  const std::string n = "140001";
  const Result csv = run({"sample", "--in", in, "--count", n, "--threads", "2", "--out", path("c.csv")});
  const Result json = run({"sample", "--in", in, "--count", n, "--threads", "3", "--out", path("c.json")});
  const Result summary = run({"sample", "--in", in, "--count", n, "--threads", "2", "--summary-only"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  ASSERT_EQ(json.status, 0) << json.err;
  ASSERT_EQ(summary.status, 0) << summary.err;
  const auto rows = csv_rows(slurp(path("c.csv")));
  const auto doc = nlohmann::json::parse(slurp(path("c.json")));
  const auto& samples = doc["samples"];
  ASSERT_EQ(samples.size(), 140001u);
  ASSERT_EQ(rows.size(), 140002u);  // and the header
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ASSERT_EQ(samples[k]["k"].get<std::size_t>(), k + 1);
    ASSERT_EQ(std::stod(rows[k + 1][0]), static_cast<double>(k + 1));
    if (k % 4999 == 0 || (k + 1) % 65536 <= 1) {
      ASSERT_EQ(samples[k]["s"].get<double>(), std::stod(rows[k + 1][6])) << k;
    }
  }
  // --summary-only did the same work: the same measured error as the written run.
  const auto s = nlohmann::json::parse(summary.out);
  EXPECT_EQ(s["max_abs_s_error"], doc["summary"]["max_abs_s_error"]);
  EXPECT_EQ(s["count"].get<std::size_t>(), 140001u);
}
