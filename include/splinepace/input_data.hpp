// Input data as a reader produced it, with the source line of every value, so that a library
// error (which names the index of the offending item) can name the file and line: data
// points (of one path or of many), a column of numbers (the increments and positions rules' files) and features along
// the path (the speed rule's --features file). The readers are in splinepace::io; the job
// layer (splinepace::job) takes these values from any front end.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "splinepace/vec.hpp"

namespace splinepace {

struct PointData {
  std::string source;  ///< a file name, "<stdin>", "--svg-path" or what a front end calls its data
  int dimension = 0;
  std::vector<double> coords;      ///< row-major, dimension per point
  std::vector<std::size_t> lines;  ///< 1-based source line of each point (0 if unknown)
  /// Kochanek–Bartels parameters per point, from optional CSV columns tension, continuity,
  /// bias (empty when the file has none of them; a missing one of the three is 0).
  std::vector<double> tension, continuity, bias;
  /// A roll about the tangent per point, degrees, from an optional CSV column roll (empty when
  /// the file has none): the frames' bank, interpolated linearly in arc length.
  std::vector<double> roll;
  /// The points are the control polygon P0, C, C, P1, ... of an SVG path (a Bézier path).
  bool control_polygon = false;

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

/// Many independent paths (a long-format CSV grouped by an id column, or NDJSON), each with its
/// id as the input spells it.
struct PathSet {
  std::vector<PointData> paths;
  std::vector<std::string> ids;  ///< one per path
  std::string id_name = "id";    ///< what the input calls the id (the CSV column, the JSON key)
};

/// A column of numbers, one per line (the increments and positions rules).
struct NumberColumn {
  std::string source;
  std::vector<double> values;      ///< all finite
  std::vector<std::size_t> lines;  ///< 1-based source line of each value (empty: not from a file)

  std::size_t size() const { return values.size(); }
  /// "FILE:LINE" of value i (i past the end: the last value); "SOURCE[i]" without lines.
  std::string where(std::size_t i) const;
};

/// Named features along the path: values at fractions s of the path length, interpolated
/// linearly in s and held constant before the first and after the last row (the speed rule).
struct FeatureTable {
  std::string source;                       ///< the file, for the summary
  std::vector<std::string> names;           ///< feature columns, s excluded
  std::vector<double> s;                    ///< fractions of the path length, strictly increasing
  std::vector<std::vector<double>> values;  ///< values[feature][row]

  /// Each feature at fraction q, linearly interpolated (constant outside the rows).
  void at(double q, std::span<double> out) const;
};

}  // namespace splinepace
