// Data points from CSV (x,y or x,y,z columns) or JSON ({"points": [[x, y], ...]}), with
// the source line of every point so that library errors can name it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "splinepace/input_data.hpp"

namespace splinepace::io {

/// The data points with their source lines (input_data.hpp).
using PointData = splinepace::PointData;
using PathSet = splinepace::PathSet;

/// Which columns of a CSV file hold the points.
struct PointColumns {
  /// The coordinates' header names (2 or 3, e.g. {"lon", "lat"}); the other columns (but
  /// tension, continuity, bias) are then ignored. Empty: x, y[, z] and no other columns.
  std::vector<std::string> coords;
};

/// CSV: with a header, columns named x, y and optionally z (in any order), and optionally
/// tension, continuity, bias; without one, 2 or 3 columns; or the columns `columns` names.
/// @throws splinepace::Error (parse_error) "FILE:LINE: ..."; (invalid_argument) for a bad list of
///         columns.
PointData parse_points_csv(std::string_view text, const std::string& source, const PointColumns& columns = {});

/// Many paths from a CSV in long format: a column `id_column` (text) and the columns of the
/// points as above, the rows of a path together and in order.
/// @throws splinepace::Error (parse_error) "FILE:LINE: ..." as above, and for a path whose rows
///         are not together or an empty id.
PathSet parse_paths_csv(std::string_view text, const std::string& source, const std::string& id_column,
                        const PointColumns& columns = {});

/// JSON: an object with "points", an array of [x, y] or [x, y, z] number arrays.
/// @throws splinepace::Error (parse_error) "FILE:LINE: ..." naming the element.
PointData parse_points_json(std::string_view text, const std::string& source);

/// Many paths from NDJSON: one JSON object per line, {"ID_KEY": "a" or 7, "points": [[x, y], ...]};
/// blank lines are skipped, ids are unique, every path has the same dimension.
/// @throws splinepace::Error (parse_error) "FILE:LINE: ..." naming the element.
PathSet parse_paths_ndjson(std::string_view text, const std::string& source, const std::string& id_key = "id");

/// Reads a file ("-" for stdin), as JSON when it ends in .json or its first non-blank
/// character is '{', else as CSV. An input with no points is an error.
PointData read_points(const std::string& path, const PointColumns& columns = {});

}  // namespace splinepace::io
