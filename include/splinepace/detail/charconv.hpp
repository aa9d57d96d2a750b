// std::from_chars and std::to_chars for double, also where the standard library lacks them:
// Emscripten's libc++ 14 (the web page's build) has only the integer overloads. There a number is
// delimited with from_chars's own grammar (chars_format::general: an optional '-', digits with
// an optional point and exponent, or inf, infinity, nan, nan(chars)) and converted by strtod,
// which rounds correctly as from_chars does; no locale applies in Emscripten's C library.
// Numbers are written with the fewest significant digits that read back exactly (as to_chars
// does), in printf's %g form (so 1e+05 where to_chars writes 100000).
#pragma once

#include <charconv>
#include <system_error>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace splinepace::detail {

/// Length of the longest prefix of [first, last) that from_chars would read as a double; 0 if none.
inline std::size_t number_prefix(const char* first, const char* last) {
  const char* p = first;
  if (p != last && *p == '-') ++p;
  const auto word = [&](const char* w) {
    const std::size_t n = std::strlen(w);
    if (static_cast<std::size_t>(last - p) < n) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (std::tolower(static_cast<unsigned char>(p[i])) != w[i]) return false;
    p += n;
    return true;
  };
  if (word("infinity") || word("inf")) return static_cast<std::size_t>(p - first);
  if (word("nan")) {
    if (p != last && *p == '(') {
      const char* q = p + 1;
      while (q != last && (std::isalnum(static_cast<unsigned char>(*q)) || *q == '_')) ++q;
      if (q != last && *q == ')') p = q + 1;
    }
    return static_cast<std::size_t>(p - first);
  }
  const auto digits = [&] {
    const char* s = p;
    while (p != last && *p >= '0' && *p <= '9') ++p;
    return p != s;
  };
  bool mantissa = digits();
  if (p != last && *p == '.') {
    ++p;
    mantissa = digits() || mantissa;
  }
  if (!mantissa) return 0;
  if (p != last && (*p == 'e' || *p == 'E')) {
    const char* e = p++;
    if (p != last && (*p == '+' || *p == '-')) ++p;
    if (!digits()) p = e;  // "1e" reads as 1
  }
  return static_cast<std::size_t>(p - first);
}

/// from_chars by number_prefix and strtod; compiled everywhere so that tests compare it with
/// std::from_chars.
inline std::from_chars_result from_chars_by_strtod(const char* first, const char* last, double& value) {
  const std::size_t n = number_prefix(first, last);
  if (n == 0) return {first, std::errc::invalid_argument};
  const std::string text(first, n);
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  // strtod also flags a subnormal result, which from_chars returns as it is; an overflow (huge)
  // or an underflow to zero is out of range for both.
  if (errno == ERANGE && (v == 0 || std::abs(v) == HUGE_VAL)) return {first + n, std::errc::result_out_of_range};
  value = v;
  return {first + n, std::errc()};
}

/// to_chars by the shortest %.Ng (N = 1..17) that strtod reads back as `value`.
inline std::to_chars_result to_chars_by_printf(char* first, char* last, double value) {
  char buf[40];
  int n = 0;
  for (int digits = 1; digits <= 17; ++digits) {
    n = std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    if (!std::isfinite(value) || std::strtod(buf, nullptr) == value) break;
  }
  if (n < 0 || n > last - first) return {last, std::errc::value_too_large};
  std::memcpy(first, buf, static_cast<std::size_t>(n));
  return {first + n, std::errc()};
}

#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 200000
#define SPLINEPACE_CHARCONV_BY_LIBC 1
#endif

inline std::to_chars_result to_chars(char* first, char* last, double value) {
#ifdef SPLINEPACE_CHARCONV_BY_LIBC
  return to_chars_by_printf(first, last, value);
#else
  return std::to_chars(first, last, value);
#endif
}

inline std::from_chars_result from_chars(const char* first, const char* last, double& value) {
#ifdef SPLINEPACE_CHARCONV_BY_LIBC
  return from_chars_by_strtod(first, last, value);
#else
  return std::from_chars(first, last, value);
#endif
}

}  // namespace splinepace::detail
