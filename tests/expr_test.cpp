#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "splinepace/error.hpp"
#include "splinepace/expr/expression.hpp"
#include "splinepace/expr/speed_expression.hpp"
#include "splinepace/io/features.hpp"

using namespace splinepace;
using ::testing::HasSubstr;

TEST(Expression, ConstantsFunctionsAndPowers) {
  const expr::Expression f("2^3 + log(e) + ln(e^2) + log10(100) + log2(8) + floor(1.7) + ceil(1.2) + atan2(1, 1)*4/pi "
                           "+ abs(-1) + min(1, 2) + max(1, 2) + sqrt(4) + exp(0) + sinh(0) + cosh(0) + tanh(0)",
                           {}, "test");
  EXPECT_DOUBLE_EQ(f({}), 8 + 1 + 2 + 2 + 3 + 1 + 2 + 1 + 1 + 1 + 2 + 2 + 1 + 0 + 1 + 0);
  const expr::Expression g("sin(x) + cos(y) + tan(0) + asin(0) + acos(1) + atan(0)", {"x", "y"}, "test");
  const double xy[2] = {0.5, 0.25};
  EXPECT_DOUBLE_EQ(g(xy), std::sin(0.5) + std::cos(0.25));
}

TEST(Expression, ErrorsShowTheExpressionAndPosition) {
  EXPECT_THAT([] { expr::Expression("1/(2*", {}, "--speed-expr"); },
              ThrowsMessage<Error>(HasSubstr("--speed-expr '1/(2*': unexpected end of expression at position")));
  EXPECT_THAT([] { expr::Expression("1 + speed", {"s"}, "--speed-expr"); },
              ThrowsMessage<Error>(HasSubstr("unexpected token \"speed\" found at position 4")));
  EXPECT_THAT([] { expr::Expression("  ", {}, "--speed-expr"); }, ThrowsMessage<Error>(HasSubstr("empty")));
  EXPECT_THAT([] { expr::Expression("1", {"a b"}, "x"); }, ThrowsMessage<Error>(HasSubstr("not a valid variable name")));
}

TEST(Features, InterpolateLinearlyAndHoldAtTheEnds) {
  const io::CsvTable t = io::parse_csv("s,size\n0.2,1\n0.6,3\n1,2\n", "f.csv");
  const FeatureTable f = io::features_from_csv(t);
  double v = 0;
  f.at(0.4, std::span<double>(&v, 1));
  EXPECT_DOUBLE_EQ(v, 2.0);
  f.at(0.0, std::span<double>(&v, 1));
  EXPECT_DOUBLE_EQ(v, 1.0);
  f.at(1.0, std::span<double>(&v, 1));
  EXPECT_DOUBLE_EQ(v, 2.0);
}

TEST(Features, BadFilesSaySo) {
  const auto bad = [](const char* text) { return [text] { io::features_from_csv(io::parse_csv(text, "f.csv")); }; };
  EXPECT_THAT(bad("size,mass\n1,2\n"), ThrowsMessage<Error>(HasSubstr("f.csv:1: a features file needs a column s")));
  EXPECT_THAT(bad("s,size\n0.5,1\n0.2,2\n"), ThrowsMessage<Error>(HasSubstr("f.csv:3: s must increase strictly")));
  EXPECT_THAT(bad("s,size\n0,1\n1.5,2\n"), ThrowsMessage<Error>(HasSubstr("f.csv:3: s = 1.5")));
  EXPECT_THAT(bad("0,1\n1,2\n"), ThrowsMessage<Error>(HasSubstr("needs a header")));
  EXPECT_THAT(bad("s,kappa\n0,1\n"), ThrowsMessage<Error>(HasSubstr("name of a built-in variable")));
  EXPECT_THAT(bad("s\n0\n"), ThrowsMessage<Error>(HasSubstr("at least one feature column")));
}

TEST(IncrementsExpression, GivesFigureSixWithoutAFile) {
  const auto d = expr::increments_from_expression("abs(cos(pi*i/21))", 43);
  ASSERT_EQ(d.size(), 42u);
  for (int i = 1; i <= 42; ++i) EXPECT_NEAR(d[i - 1], std::fabs(std::cos(M_PI * i / 21)), 1e-15);
  EXPECT_THAT([] { expr::increments_from_expression("i - 3", 10); },
              ThrowsMessage<Error>(HasSubstr("at i = 1")));
  EXPECT_THAT([] { expr::increments_from_expression("1/(i-2)", 10); }, ThrowsMessage<Error>(HasSubstr("at i = 1")));
}
