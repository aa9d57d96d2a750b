// Helpers shared by the unit tests: conversions between the library's and the reference's
// types, and the bundled figure-eight.
#pragma once

#include <gmock/gmock.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "reference.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/splinepace.hpp"

namespace test {

/// x with 3 significant digits (for RecordProperty: a measured figure in the test's XML).
inline std::string sci(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

/// The spacing of doubles at |x|: one unit in the last place.
inline double ulp(double x) {
  return std::nextafter(std::fabs(x), std::numeric_limits<double>::infinity()) - std::fabs(x);
}

/// Matches a callable that throws splinepace::Error with this code and item (and fails when it
/// throws nothing, unlike a try/catch).
inline auto throws_error_at(splinepace::ErrorCode code, std::size_t item) {
  using ::testing::Property;
  return ::testing::Throws<splinepace::Error>(::testing::AllOf(
      Property(&splinepace::Error::code, code), Property(&splinepace::Error::item, std::optional<std::size_t>(item))));
}

template <int D>
std::vector<splinepace::Vec<D>> to_vecs(const std::vector<std::vector<double>>& pts) {
  std::vector<splinepace::Vec<D>> out(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t c = 0; c < D; ++c) out[i][c] = pts[i][c];
  return out;
}

/// The paper's figure-eight as bundled (examples/figure8.csv): 19 points and the
/// additional 20th (= P2), paper-notes.md §3.
inline std::vector<splinepace::Vec2> figure8() {
  return splinepace::io::read_points(SPLINEPACE_EXAMPLES_DIR "/figure8.csv").points<2>();
}

}  // namespace test
