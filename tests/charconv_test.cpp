// The strtod-based from_chars (used where libc++ lacks the double overload, as in the web
// build) must read exactly what std::from_chars reads: the same prefix, value and error.
#include "splinepace/detail/charconv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

void expect_same(const std::string& text) {
  double a = -12345.0, b = -12345.0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto ra = std::from_chars(first, last, a);
  const auto rb = splinepace::detail::from_chars_by_strtod(first, last, b);
  EXPECT_EQ(ra.ec, rb.ec) << '"' << text << '"';
  if (ra.ec == std::errc::invalid_argument) return;  // the pointer is unspecified then
  EXPECT_EQ(ra.ptr - first, rb.ptr - first) << '"' << text << '"';
  if (ra.ec == std::errc()) {
    // Bitwise: correct rounding on both sides, and the same NaN sign.
    if (a != a) {
      EXPECT_TRUE(b != b) << text;
      EXPECT_EQ(std::signbit(a), std::signbit(b)) << text;
    } else {
      EXPECT_EQ(std::bit_cast<unsigned long long>(a), std::bit_cast<unsigned long long>(b)) << '"' << text << '"';
    }
  }
}

TEST(FromChars, AgreesWithTheStandardOnTheGrammar) {
  const std::vector<std::string> cases = {
      "0", "-0", "1", "12.5", ".5", "5.", "-.5", ".", "-", "+1", " 1", "1 ", "1e5", "1E-5", "1e+5", "1e",
      "1e+", "1ex", "2.5e-3x", "0x10", "00012", "1.2.3", "inf", "-inf", "INF", "Infinity", "infinit",
      "nan", "-nan", "NaN", "nan()", "nan(123)", "nan(abc_1)", "nan(", "nan(1 2)", "e5", "abc", "",
      "1e400", "-1e400", "1e-400", "4.9406564584124654e-324", "2.2250738585072011e-308",
      "0.1000000000000000055511151231257827", "9007199254740993", "1,5", "3;4",
      "179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878"
      "171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075"
      "868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026"
      "184124858368"};
  for (const std::string& c : cases) expect_same(c);
}

TEST(FromChars, AgreesWithTheStandardOnRandomText) {
  std::mt19937_64 rng(42);
  const std::string alphabet = "0123456789.eE+-infatyINF() x";
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    const int n = static_cast<int>(rng() % 12);
    for (int i = 0; i < n; ++i) text += alphabet[rng() % alphabet.size()];
    expect_same(text);
  }
}

TEST(FromChars, AgreesWithTheStandardOnShortestRoundTrips) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20000; ++trial) {
    const double x = std::bit_cast<double>(rng());
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    expect_same(std::string(buf, r.ptr));
  }
}

}  // namespace

namespace {

TEST(ToChars, WritesTheFewestDigitsThatReadBack) {
  std::mt19937_64 rng(11);
  std::vector<double> values = {0.0, -0.0, 1.0, 0.1, 1.0 / 3.0, 100000.0, 1e21, 5e-324, 1.7976931348623157e308,
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 20000; ++i) values.push_back(std::bit_cast<double>(rng()));
  const auto significant_digits = [](const std::string& text) {
    // Digits of the mantissa without leading zeros and trailing zeros of an integer part.
    std::string m = text.substr(0, text.find_first_of("eE"));
    std::string digits;
    for (char c : m)
      if (c >= '0' && c <= '9') digits += c;
    digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size()));
    while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
    return digits.empty() ? std::size_t{1} : digits.size();
  };
  for (double v : values) {
    if (v != v) continue;
    char a[64], b[64];
    // The shortest digits, in scientific form so that an integer's zeros are not counted.
    const auto ra = std::to_chars(a, a + sizeof a, v, std::chars_format::scientific);
    const auto rb = splinepace::detail::to_chars_by_printf(b, b + sizeof b, v);
    ASSERT_EQ(rb.ec, std::errc());
    const std::string sa(a, ra.ptr), sb(b, rb.ptr);
    double back = 0;
    ASSERT_EQ(std::from_chars(b, rb.ptr, back).ec, std::errc()) << sb;
    EXPECT_EQ(std::bit_cast<unsigned long long>(back), std::bit_cast<unsigned long long>(v)) << sb;
    EXPECT_EQ(significant_digits(sa), significant_digits(sb)) << sa << " vs " << sb;
  }
}

TEST(ToChars, RefusesATooSmallBuffer) {
  char buf[4];
  EXPECT_EQ(splinepace::detail::to_chars_by_printf(buf, buf + sizeof buf, 1.0 / 3.0).ec, std::errc::value_too_large);
}

}  // namespace
