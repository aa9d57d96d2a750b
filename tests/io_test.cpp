#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "splinepace/error.hpp"
#include "splinepace/io/csv.hpp"
#include "splinepace/io/numbers.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/io/text.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

TEST(Csv, AcceptsHeaderCommentsBlankLinesCrlfBomAndScientific) {
  const std::string text = "\xEF\xBB\xBF# a comment\r\nx, y\r\n\r\n1e0,2.5E-1 # trailing\r\n  -3 , +4\r\n";
  const auto t = io::parse_csv(text, "f.csv");
  ASSERT_EQ(t.header, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(t.header_line, 2u);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.at(0, 0), 1.0);
  EXPECT_EQ(t.at(0, 1), 0.25);
  EXPECT_EQ(t.at(1, 0), -3.0);
  EXPECT_EQ(t.at(1, 1), 4.0);
  EXPECT_EQ(t.lines, (std::vector<std::size_t>{4, 5}));
}

TEST(Csv, NamesFileLineAndProblem) {
  EXPECT_THAT([] { io::parse_csv("1,2\n3,abc\n", "p.csv"); },
              ThrowsMessage<Error>(HasSubstr("p.csv:2: column 2 is not a number: 'abc'")));
  EXPECT_THAT([] { io::parse_csv("1,2\n3\n", "p.csv"); },
              ThrowsMessage<Error>(HasSubstr("p.csv:2: row has 1 fields, expected 2")));
  EXPECT_THAT([] { io::parse_csv("x,y\n1,nan\n", "p.csv"); }, ThrowsMessage<Error>(HasSubstr("p.csv:2: y is NaN")));
  EXPECT_THAT([] { io::parse_csv("1,-inf\n", "p.csv"); }, ThrowsMessage<Error>(HasSubstr("infinite")));
  EXPECT_THAT([] { io::parse_csv("1,1e99999\n", "p.csv"); }, ThrowsMessage<Error>(HasSubstr("out of the range")));
  EXPECT_THAT([] { io::parse_csv("1,0x1p3\n", "p.csv"); }, ThrowsMessage<Error>(HasSubstr("not a number: '0x1p3'")));
  EXPECT_THAT([] { io::parse_csv("1,,2\n", "p.csv"); }, ThrowsMessage<Error>(HasSubstr("column 2 is empty")));
}

TEST(Points, CsvColumnsByNameOrPosition) {
  const auto p = io::parse_points_csv("y,x,z\n1,2,3\n4,5,6\n", "a.csv");
  EXPECT_EQ(p.dimension, 3);
  const auto v = p.points<3>();
  EXPECT_EQ(v[0], (Vec3{{2, 1, 3}}));
  EXPECT_EQ(p.where(1), "a.csv:3");
  EXPECT_EQ(io::parse_points_csv("1,2\n3,4\n", "b.csv").dimension, 2);
}

TEST(Points, CsvRejectsWrongColumnsAndEmptyInput) {
  EXPECT_THAT([] { io::parse_points_csv("1,2,3,4\n", "a.csv"); },
              ThrowsMessage<Error>(HasSubstr("a.csv:1: expected 2 or 3 columns")));
  EXPECT_THAT([] { io::parse_points_csv("x,w\n1,2\n", "a.csv"); },
              ThrowsMessage<Error>(HasSubstr("a.csv:1: unknown column 'w'")));
  EXPECT_THAT([] { io::parse_points_csv("", "a.csv"); }, ThrowsMessage<Error>(HasSubstr("a.csv: no data points")));
  EXPECT_THAT([] { io::parse_points_csv("# only\n\nx,y\n", "a.csv"); },
              ThrowsMessage<Error>(HasSubstr("no data points")));
}

TEST(Points, Json) {
  const auto p = io::parse_points_json(R"({"points": [[0, 1], [2.5, -3e2]]})", "a.json");
  EXPECT_EQ(p.dimension, 2);
  EXPECT_EQ(p.points<2>()[1], (Vec2{{2.5, -300}}));
  EXPECT_THAT([] { io::parse_points_json(R"({"points": [[0, 1], [2, "x"]]})", "a.json"); },
              ThrowsMessage<Error>(HasSubstr("points[1][1] is string, expected a number")));
  EXPECT_THAT([] { io::parse_points_json(R"({"points": [[0, 1], [2, null]]})", "a.json"); },
              ThrowsMessage<Error>(HasSubstr("points[1][1] is null")));
  EXPECT_THAT([] { io::parse_points_json(R"({"points": [[0, 1], [2, 3, 4]]})", "a.json"); },
              ThrowsMessage<Error>(HasSubstr("points[1] has 3 coordinates")));
  EXPECT_THAT([] { io::parse_points_json("{\n\"points\": [[0, 1],\n [2, ]]}", "a.json"); },
              ThrowsMessage<Error>(HasSubstr("a.json:3: invalid JSON")));
  EXPECT_THAT([] { io::parse_points_json(R"({"pts": []})", "a.json"); },
              ThrowsMessage<Error>(HasSubstr("expected a JSON object with \"points\"")));
}

TEST(OutputFile, WritesCompletelyOrNotAtAll) {
  const auto dir = std::filesystem::temp_directory_path() / "splinepace_io_test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / "out.txt").string();
  std::filesystem::remove(path);
  {
    io::OutputFile f(path);
    f.write("partial");
    // destroyed without commit: as if an error happened midway
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  {
    io::OutputFile f(path);
    f.write("whole");
    f.commit();
  }
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "whole");
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "out.txt") << "left a temporary file behind";
  EXPECT_TRUE(io::same_file(path, path));
  EXPECT_THROW(io::OutputFile(dir.string()), Error);
  EXPECT_THROW(io::OutputFile((dir / "no/such/dir/x").string()), Error);
  EXPECT_THAT([&] { io::read_text(dir.string()); }, ThrowsMessage<Error>(HasSubstr("is a directory")));
  EXPECT_THAT([&] { io::read_text((dir / "missing.csv").string()); },
              ThrowsMessage<Error>(HasSubstr("no such file")));
  std::filesystem::remove_all(dir);
}

TEST(Text, NumbersRoundTrip) {
  std::string s;
  io::append_number(s, 0.1);
  EXPECT_EQ(s, "0.1");
  s.clear();
  const double x = 609.4715014447673;
  io::append_number(s, x);
  EXPECT_EQ(std::stod(s), x);
  EXPECT_EQ(io::quote_value(std::string(100, 'a')).size(), 40u + 5u);
}

TEST(NumberColumn, ReadsOneNumberPerLineWithLines) {
  const auto c = io::parse_number_column("# increments\nd\n0.5\n\n1e-1 # small\n2\n", "d.txt");
  EXPECT_EQ(c.values, (std::vector<double>{0.5, 0.1, 2}));
  EXPECT_EQ(c.lines, (std::vector<std::size_t>{3, 5, 6}));
  EXPECT_EQ(c.where(1), "d.txt:5");
  EXPECT_EQ(c.where(9), "d.txt:6");
}

TEST(NumberColumn, NamesTheBadLine) {
  EXPECT_THAT([] { io::parse_number_column("1\n2,3\n", "d.txt"); }, ThrowsMessage<Error>(HasSubstr("d.txt:2:")));
  EXPECT_THAT([] { io::parse_number_column("1,2\n2,3\n", "d.txt"); },
              ThrowsMessage<Error>(HasSubstr("d.txt:1: expected one number per line, got 2 columns")));
  EXPECT_THAT([] { io::parse_number_column("1\nnan\n", "d.txt"); }, ThrowsMessage<Error>(HasSubstr("d.txt:2:")));
  EXPECT_THAT([] { io::parse_number_column("1\nabc\n", "d.txt"); }, ThrowsMessage<Error>(HasSubstr("d.txt:2:")));
  EXPECT_THAT([] { io::parse_number_column("# nothing\n\n", "d.txt"); },
              ThrowsMessage<Error>(HasSubstr("d.txt: no numbers")));
}

// A roll column (degrees per point, the frames' bank) is read beside the coordinates, also
// when --coords names them; without one the roll is empty.
TEST(IoPoints, ARollColumnIsReadPerPoint) {
  const auto p = io::parse_points_csv("x,y,z,roll\n0,0,0,5\n1,2,3,-7.5\n", "r.csv");
  EXPECT_EQ(p.dimension, 3);
  EXPECT_EQ(p.roll, (std::vector<double>{5, -7.5}));
  io::PointColumns named;
  named.coords = {"a", "b", "c"};
  const auto q = io::parse_points_csv("a,b,c,roll,note\n0,0,0,1,x\n1,2,3,2,y\n", "r.csv", named);
  EXPECT_EQ(q.roll, (std::vector<double>{1, 2}));
  EXPECT_TRUE(io::parse_points_csv("x,y,z\n0,0,0\n1,2,3\n", "r.csv").roll.empty());
}
