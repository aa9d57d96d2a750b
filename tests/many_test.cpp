// Many paths in one run (job::run_many): each path's samples are run_sample's on that path
// alone, bitwise, for every method, in 2D and 3D, whatever the thread count and however the
// paths fall into batches and windows; a bad path stops the run naming it, or is skipped and
// listed. The readers of many paths (long-format CSV, NDJSON) agree with each other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "job_support.hpp"
#include "splinepace/error.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/job/many.hpp"

using namespace splinepace;
using namespace splinepace::test;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace {

/// Paths of several lengths (2 to `longest` points), each a random walk of its own.
PathSet walks(std::size_t count, int dimension, std::size_t longest, unsigned seed) {
  PathSet set;
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < count; ++i) {
    PointData d = walk(2 + rng() % (longest - 1), dimension, seed * 1000 + static_cast<unsigned>(i));
    d.source = "many.csv";
    set.paths.push_back(std::move(d));
    set.ids.push_back("p" + std::to_string(i));
  }
  return set;
}

/// Path i's rows of a many-path recording.
std::map<job::Column, std::vector<double>> rows_of(const Recorder& r, std::size_t path) {
  std::map<job::Column, std::vector<double>> out;
  const std::vector<double>& index = r.values.at(job::Column::path);
  for (const auto& [column, values] : r.values) {
    if (column == job::Column::path) continue;
    for (std::size_t row = 0; row < index.size(); ++row)
      if (index[row] == static_cast<double>(path)) out[column].push_back(values[row]);
  }
  return out;
}

/// Checks every path of `set` against run_sample on it alone: the same columns, bitwise.
void expect_each_path_as_alone(const job::OptionList& options, const PathSet& set, unsigned threads) {
  job::OptionList with = options;
  with.emplace_back("threads", std::to_string(threads));
  const job::SampleSpec spec = spec_of(with);
  Recorder many;
  const nlohmann::json summary = job::run_many(spec, set, many);
  ASSERT_EQ(many.columns.front(), job::Column::path);
  EXPECT_EQ(summary["paths"], set.paths.size());
  EXPECT_EQ(summary["paths_sampled"], set.paths.size());
  std::size_t rows = 0;
  for (std::size_t i = 0; i < set.paths.size(); ++i) {
    Recorder alone;
    (void)job::run_sample(spec, set.paths[i], alone);
    const auto mine = rows_of(many, i);
    rows += alone.values.at(job::Column::k).size();
    for (const auto& [column, values] : alone.values)
      ASSERT_TRUE(bitwise_equal(mine.at(column), values))
          << "path " << i << " column " << job::column_name(column) << " threads " << threads;
  }
  EXPECT_EQ(many.values.at(job::Column::path).size(), rows);
  EXPECT_EQ(summary["samples"], rows);
}

}  // namespace

TEST(JobMany, EachPathIsAsIfRunAloneForEveryMethodBitwise) {
  const PathSet plane = walks(60, 2, 40, 1), space = walks(40, 3, 30, 2);
  for (const unsigned threads : {1u, 2u, 3u}) {
    expect_each_path_as_alone({{"count", "37"}}, plane, threads);
    expect_each_path_as_alone({{"count", "300"}, {"method", "fast"}}, plane, threads);
    expect_each_path_as_alone({{"count", "25"}, {"method", "paper"}, {"extra", "reflect"}}, plane, threads);
    expect_each_path_as_alone({{"spacing", "1.5"}, {"fps", "30"}}, plane, threads);
    expect_each_path_as_alone({{"count", "50"}, {"rule", "speed"}, {"speed-expr", "1/(1+kappa)"}}, plane, threads);
    expect_each_path_as_alone({{"count", "41"}, {"rule", "ease"}, {"ease", "ease-in-out"}, {"duration", "2"}}, space,
                              threads);
    expect_each_path_as_alone({{"count", "64"}, {"method", "fast"}, {"verify", "true"}}, space, threads);
  }
}

TEST(JobMany, PathsAcrossBatchesAndChunksKeepTheirNumbers) {
  // More paths than a batch holds, and a path of more samples than a chunk among small ones:
  // it comes in chunks of its own between windows of whole paths.
  PathSet set = walks(1300, 2, 6, 3);
  expect_each_path_as_alone({{"count", "40"}}, set, 2);
  PathSet mixed = walks(5, 2, 20, 4);
  job::OptionList big{{"spacing", "0.0002"}};  // ~ 10^5 samples on a path of length ~ 20
  expect_each_path_as_alone(big, mixed, 2);
}

TEST(JobMany, ABadPathStopsTheRunNamingItOrIsSkipped) {
  PathSet set = walks(30, 2, 10, 5);
  // Path 17's second point repeats its first; path 23 has a single point.
  PointData& bad = set.paths[17];
  bad.coords[2] = bad.coords[0];
  bad.coords[3] = bad.coords[1];
  set.paths[23].coords.resize(2);
  set.paths[23].lines.resize(1);
  for (const unsigned threads : {1u, 2u}) {
    Recorder stop;
    const job::SampleSpec spec = spec_of({{"count", "9"}, {"threads", std::to_string(threads)}});
    try {
      (void)job::run_many(spec, set, stop);
      ADD_FAILURE() << "a bad path must stop the run";
    } catch (const Error& e) {
      // The lowest bad path, named with the file and line of its offending point.
      EXPECT_THAT(e.what(), StartsWith("many.csv:" + std::to_string(set.paths[17].lines[1]) + ": path 'p17': "));
      EXPECT_THAT(e.what(), HasSubstr("coincide"));
    }
    EXPECT_TRUE(stop.columns.empty()) << "nothing reached the sink before the error";

    Recorder skip;
    const job::SampleSpec skipping =
        spec_of({{"count", "9"}, {"on-error", "skip"}, {"threads", std::to_string(threads)}}, true);
    const nlohmann::json summary = job::run_many(skipping, set, skip);
    EXPECT_EQ(summary["paths"], 30);
    EXPECT_EQ(summary["paths_sampled"], 28);
    EXPECT_EQ(summary["failures"], 2);
    ASSERT_EQ(summary["failed"].size(), 2u);
    EXPECT_EQ(summary["failed"][0]["path"], "p17");
    EXPECT_EQ(summary["failed"][1]["path"], "p23");
    EXPECT_THAT(summary["failed"][1]["error"].get<std::string>(), HasSubstr("path 'p23'"));
    EXPECT_EQ(skip.values.at(job::Column::k).size(), 28u * 9u);
    EXPECT_TRUE(rows_of(skip, 17).empty());
    EXPECT_EQ(rows_of(skip, 18).at(job::Column::k).size(), 9u);
  }
}

TEST(JobMany, TheSummaryAddsUpThePaths) {
  const PathSet set = walks(12, 2, 15, 6);
  Recorder r;
  const nlohmann::json j = job::run_many(spec_of({{"count", "11"}, {"method", "fast"}}), set, r);
  double total = 0.0, low = 1e300, high = 0.0, worst_bound = 0.0;
  for (const PointData& p : set.paths) {
    Recorder alone;
    const nlohmann::json one = job::run_sample(spec_of({{"count", "11"}, {"method", "fast"}}), p, alone);
    const double L = one["length"].get<double>();
    total += L, low = std::min(low, L), high = std::max(high, L);
    worst_bound = std::max(worst_bound, one["max_abs_s_error"].get<double>());
  }
  EXPECT_DOUBLE_EQ(j["length"]["total"].get<double>(), total);
  EXPECT_EQ(j["length"]["min"].get<double>(), low);
  EXPECT_EQ(j["length"]["max"].get<double>(), high);
  EXPECT_EQ(j["max_abs_s_error"].get<double>(), worst_bound);
  EXPECT_EQ(j["count"], 11);
  EXPECT_EQ(j["samples"], 12 * 11);
}

TEST(JobMany, PathsOfDifferentDimensionsAndOptionsThatDoNotApplyAreRefused) {
  PathSet set = walks(3, 2, 5, 7);
  set.paths.push_back(walk(4, 3, 9));
  set.paths.back().source = "many.csv";
  set.ids.push_back("three");
  Recorder r;
  EXPECT_THAT([&] { (void)job::run_many(spec_of({{"count", "5"}}), set, r); },
              ::testing::ThrowsMessage<Error>(HasSubstr("path 'three': has 3 coordinates, path 'p0' has 2")));
  EXPECT_THAT([] { (void)spec_of({{"count", "5"}, {"on-error", "skip"}}); },
              ::testing::ThrowsMessage<Error>(HasSubstr("--on-error is for many paths")));
}

TEST(IoMany, LongCsvAndNdjsonGiveTheSamePaths) {
  const std::string csv =
      "id,x,y\n"
      "a,0,0\na,1,2\na,3,1\n"
      "# a comment between paths\n"
      "7,0,0\n7,2,2\n7,4,0\n7,6,3\n";
  const std::string ndjson =
      "{\"id\": \"a\", \"points\": [[0,0],[1,2],[3,1]]}\n\n"
      "{\"id\": 7, \"points\": [[0,0],[2,2],[4,0],[6,3]]}\n";
  const PathSet a = io::parse_paths_csv(csv, "m.csv", "id"), b = io::parse_paths_ndjson(ndjson, "m.ndjson");
  ASSERT_EQ(a.ids, (std::vector<std::string>{"a", "7"}));
  ASSERT_EQ(b.ids, a.ids);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(a.paths[i].coords, b.paths[i].coords);
  EXPECT_EQ(a.paths[1].lines, (std::vector<std::size_t>{6, 7, 8, 9}));
  EXPECT_EQ(b.paths[1].lines, (std::vector<std::size_t>{3, 3, 3, 3}));
  // --coords on a wider table: the other columns (text too) are ignored.
  const PathSet c = io::parse_paths_csv("track,t,lon,lat,name\nA,0,0,0,x\nA,1,1,2,\"y, z\"\nA,2,3,1,w\n", "t.csv", "track",
                                        io::PointColumns{{"lon", "lat"}});
  ASSERT_EQ(c.paths.size(), 1u);
  EXPECT_EQ(c.paths[0].coords, a.paths[0].coords);
}

TEST(IoMany, BadManyPathInputNamesTheLine) {
  const auto csv = [](const std::string& text) { return [text] { (void)io::parse_paths_csv(text, "m.csv", "id"); }; };
  EXPECT_THAT(csv("id,x,y\na,0,0\nb,1,1\na,2,2\n"),
              ::testing::ThrowsMessage<Error>(HasSubstr("m.csv:4: path 'a' appears again after other paths")));
  EXPECT_THAT(csv("id,x,y\n,0,0\n"), ::testing::ThrowsMessage<Error>(HasSubstr("m.csv:2: the id column is empty")));
  EXPECT_THAT(csv("x,y\n0,0\n"), ::testing::ThrowsMessage<Error>(HasSubstr("no column 'id' in the header")));
  EXPECT_THAT(csv("id,x,y,w\na,0,0,1\n"), ::testing::ThrowsMessage<Error>(HasSubstr("unknown column 'w'")));
  EXPECT_THAT(csv("id,x,y\na,0,zero\n"), ::testing::ThrowsMessage<Error>(HasSubstr("m.csv:2: y is not a number")));
  const auto nd = [](const std::string& text) { return [text] { (void)io::parse_paths_ndjson(text, "m.ndjson"); }; };
  EXPECT_THAT(nd("{\"id\": 1, \"points\": [[0,0],[1,1]]}\n{\"id\": 1, \"points\": [[0,0],[1,1]]}\n"),
              ::testing::ThrowsMessage<Error>(HasSubstr("m.ndjson:2: path '1' appears twice (first at line 1)")));
  EXPECT_THAT(nd("{\"id\": 1, \"points\": [[0,0],[1,1]]}\n{\"points\": [[0,0],[1,1]]}\n"),
              ::testing::ThrowsMessage<Error>(HasSubstr("m.ndjson:2: no \"id\"")));
  EXPECT_THAT(nd("{\"id\": 1.5, \"points\": [[0,0],[1,1]]}\n"),
              ::testing::ThrowsMessage<Error>(HasSubstr("must be a string or a whole number")));
  EXPECT_THAT(nd("{\"id\": \"a\", \"points\": [[0,0],[1,\"x\"]]}\n"),
              ::testing::ThrowsMessage<Error>(HasSubstr("m.ndjson:1: points[1][1] is string, expected a number")));
  EXPECT_THAT(nd("{\"id\": \"a\", \"points\": [[0,0],[1,1]]}\n{\"id\": \"b\", \"points\": [[0,0,0],[1,1,1]]}\n"),
              ::testing::ThrowsMessage<Error>(HasSubstr("m.ndjson:2: path 'b' has 3 coordinates")));
  EXPECT_THAT(nd("{\"id\": \"a\", \"points\": [[0,0],[1,1]]\n"), ::testing::ThrowsMessage<Error>(HasSubstr("m.ndjson:1: invalid JSON")));
  EXPECT_THAT(nd("\n\n"), ::testing::ThrowsMessage<Error>(HasSubstr("no paths")));
}
