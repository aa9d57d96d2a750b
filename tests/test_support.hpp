// Helpers shared by the unit tests: conversions between the library's and the reference's
// types, and the bundled figure-eight.
#pragma once

#include <string>
#include <vector>

#include "reference.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/splinepace.hpp"

namespace test {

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
