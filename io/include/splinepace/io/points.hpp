// Data points from CSV (x,y or x,y,z columns) or JSON ({"points": [[x, y], ...]}), with
// the source line of every point so that library errors can name it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "splinepace/vec.hpp"

namespace splinepace::io {

struct PointData {
  std::string source;
  int dimension = 0;
  std::vector<double> coords;      ///< row-major, dimension per point
  std::vector<std::size_t> lines;  ///< 1-based source line of each point (0 if unknown)
  /// Kochanek–Bartels parameters per point, from optional CSV columns tension, continuity,
  /// bias (empty when the file has none of them; a missing one of the three is 0).
  std::vector<double> tension, continuity, bias;

  std::size_t size() const { return lines.size(); }
  template <int D>
  std::vector<Vec<D>> points() const {
    std::vector<Vec<D>> out(size());
    for (std::size_t i = 0; i < size(); ++i)
      for (std::size_t c = 0; c < D; ++c) out[i][c] = coords[i * D + c];
    return out;
  }
  /// "FILE:LINE" (or "FILE" when the line is unknown) of point i; i past the end names the
  /// last point (a point derived from the data, such as a closing or reflected one).
  std::string where(std::size_t i) const;
};

/// CSV: with a header, columns named x, y and optionally z (in any order), and optionally
/// tension, continuity, bias; without one, 2 or 3 columns. @throws splinepace::Error (parse_error) "FILE:LINE: ...".
PointData parse_points_csv(std::string_view text, const std::string& source);

/// JSON: an object with "points", an array of [x, y] or [x, y, z] number arrays.
/// @throws splinepace::Error (parse_error) "FILE:LINE: ..." naming the element.
PointData parse_points_json(std::string_view text, const std::string& source);

/// Reads a file ("-" for stdin), as JSON when it ends in .json or its first non-blank
/// character is '{', else as CSV. An input with no points is an error.
PointData read_points(const std::string& path);

}  // namespace splinepace::io
