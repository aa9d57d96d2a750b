// Many paths through the real binary: --group-by and NDJSON input give each path the rows its own
// run would, after the id column; bad paths stop the run naming them, or are skipped and listed;
// .npy output has NumPy's header (tests/test_many.py reads it back with numpy.load).
#include <cstring>
#include <random>
#include <sstream>

#include "cli_support.hpp"

namespace {

struct Paths {
  std::string csv, ndjson;
  std::vector<std::string> single;  // each path as its own CSV
};

/// `n` random walks of 3 to 12 points, ids "w0", "w1", ...
Paths walks(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  Paths p;
  p.csv = "id,x,y\n";
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t m = 3 + rng() % 10;
    double x = 0, y = 0;
    std::ostringstream one, nd;
    one.precision(17);
    nd.precision(17);
    nd << "{\"id\": \"w" << i << "\", \"points\": [";
    for (std::size_t k = 0; k < m; ++k) {
      x += 1.3 + step(rng), y += step(rng);
      one << x << "," << y << "\n";
      nd << (k ? ", [" : "[") << x << ", " << y << "]";
      std::ostringstream row;  // the coordinates as the single file has them
      row.precision(17);
      row << x << "," << y << "\n";
      p.csv += "w" + std::to_string(i) + "," + row.str();
    }
    nd << "]}\n";
    p.single.push_back(one.str());
    p.ndjson += nd.str();
  }
  return p;
}

}  // namespace

TEST_F(Cli, ManyPathsGiveEachPathItsOwnRowsAfterTheId) {
  const Paths p = walks(40, 11);
  const std::string csv = write("many.csv", p.csv), nd = write("many.ndjson", p.ndjson);
  for (const char* method : {"exact", "fast", "paper"}) {
    const std::vector<std::string> options{"--count", "17", "--method", method, "--extra", "reflect"};
    std::vector<std::string> a{"sample", "--in", csv, "--group-by", "id"}, b{"sample", "--in", nd};
    a.insert(a.end(), options.begin(), options.end());
    b.insert(b.end(), options.begin(), options.end());
    const Result by_csv = run(a), by_ndjson = run(b);
    ASSERT_EQ(by_csv.status, 0) << by_csv.err;
    ASSERT_EQ(by_ndjson.status, 0) << by_ndjson.err;
    EXPECT_EQ(by_csv.out, by_ndjson.out) << method;
    EXPECT_TRUE(by_csv.err.empty()) << "no progress line when stderr is not a terminal: " << by_csv.err;
    // Each path's rows are those of its own run, the id in front.
    std::string expected = "id,k,segment,t,tau,x,y,s,L\n";
    for (std::size_t i = 0; i < p.single.size(); ++i) {
      std::vector<std::string> one{"sample", "--in", write("one.csv", p.single[i])};
      one.insert(one.end(), options.begin(), options.end());
      const Result r = run(one);
      ASSERT_EQ(r.status, 0) << r.err;
      std::istringstream rows(r.out);
      std::string line;
      std::getline(rows, line);  // the header
      while (std::getline(rows, line)) expected += "w" + std::to_string(i) + "," + line + "\n";
    }
    EXPECT_EQ(by_csv.out, expected) << method;
  }
  // The summary adds up; JSON rows carry the id.
  const Result s = run({"sample", "--in", csv, "--group-by", "id", "--count", "5", "--summary-only"});
  ASSERT_EQ(s.status, 0) << s.err;
  const auto j = nlohmann::json::parse(s.out);
  EXPECT_EQ(j["paths"], 40);
  EXPECT_EQ(j["samples"], 200);
  EXPECT_EQ(j["id"], "id");
  const Result js = run({"sample", "--in", nd, "--count", "3", "--columns", "x", "--format", "json"});
  ASSERT_EQ(js.status, 0) << js.err;
  EXPECT_EQ(nlohmann::json::parse(js.out)["samples"][4]["id"], "w1");
}

TEST_F(Cli, ABadPathAmongManyIsNamedOrSkipped) {
  Paths p = walks(6, 12);
  // Path w3: a point repeated (its rows are lines 2 + ... of the CSV; find its second row).
  std::istringstream rows(p.csv);
  std::string line, csv;
  std::size_t line_no = 0, bad_line = 0;
  std::string previous;
  while (std::getline(rows, line)) {
    ++line_no;
    if (line.rfind("w3,", 0) == 0 && previous.rfind("w3,", 0) != 0) {
      csv += line + "\n" + line + "\n";  // the first row twice
      bad_line = line_no + 1;
      ++line_no;
    } else {
      csv += line + "\n";
    }
    previous = line;
  }
  const std::string in = write("bad.csv", csv);
  expect_one_line_error(run({"sample", "--in", in, "--group-by", "id", "--count", "5"}), 1,
                        "bad.csv:" + std::to_string(bad_line) + ": path 'w3': points[0] and points[1] coincide");
  EXPECT_FALSE(std::filesystem::exists(path("out.csv")));
  const Result r = run({"sample", "--in", in, "--group-by", "id", "--count", "5", "--on-error", "skip", "--out",
                        path("out.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: 1 of 6 paths failed and were left out"));
  const auto out = csv_rows(slurp(path("out.csv")));
  EXPECT_EQ(out.size(), 1u + 5u * 5u);
  for (const auto& row : out) EXPECT_NE(row[0], "w3");
  const Result s = run({"sample", "--in", in, "--group-by", "id", "--count", "5", "--on-error", "skip", "--summary-only"});
  const auto j = nlohmann::json::parse(s.out);
  EXPECT_EQ(j["failures"], 1);
  EXPECT_EQ(j["failed"][0]["path"], "w3");
  // Usage.
  expect_one_line_error(run({"sample", "--in", in, "--count", "5", "--on-error", "skip"}), 2, "--on-error is for many paths");
  expect_one_line_error(run({"sample", "--in", in, "--group-by", "id", "--count", "5", "--on-error", "later"}), 2,
                        "--on-error 'later' is not one of stop, skip");
  expect_one_line_error(run({"sample", "--in", in, "--group-by", "id", "--count", "5", "--svg", path("p.svg")}), 2,
                        "plot one path");
  expect_one_line_error(run({"sample", "--in", in, "--group-by", "track", "--count", "5"}), 1, "no column 'track'");
  expect_one_line_error(run({"sample", "--svg-path", "M 0 0 L 1 1", "--group-by", "id", "--count", "5"}), 2,
                        "--group-by groups the rows of a CSV file");
}

TEST_F(Cli, NpyOutputHasNumpysHeaderAndOneRecordPerSample) {
  const Paths p = walks(3, 13);
  const std::string csv = write("many.csv", p.csv);
  ASSERT_EQ(run({"sample", "--in", csv, "--group-by", "id", "--count", "4", "--out", path("m.npy")}).status, 0);
  const std::string npy = slurp(path("m.npy"));
  ASSERT_GT(npy.size(), 10u);
  EXPECT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header = static_cast<unsigned char>(npy[8]) + 256u * static_cast<unsigned char>(npy[9]);
  EXPECT_EQ((10 + header) % 64, 0u);
  const std::string dict = npy.substr(10, header);
  EXPECT_THAT(dict, HasSubstr("'descr': [('id', '<U2'), ('k', '<i8'), ('segment', '<i8'), ('t', '<f8')"));
  EXPECT_THAT(dict, HasSubstr("'shape': (12,)"));
  // 12 records of an id of 2 UTF-32 characters (8 bytes), 2 integers and 6 doubles.
  EXPECT_EQ(npy.size(), 10 + header + 12 * (8 + 2 * 8 + 6 * 8));
  // A single path on stdout (its count known at the start) works too; many paths need a file.
  EXPECT_EQ(run({"sample", "--in", write("one.csv", p.single[0]), "--count", "4", "--format", "npy"}).status, 0);
  expect_one_line_error(run({"sample", "--in", csv, "--group-by", "id", "--count", "4", "--format", "npy"}), 1,
                        "cannot go to stdout");
}
