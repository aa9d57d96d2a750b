// SVG path data ("M 0 0 C 10 20, 30 20, 40 0 S ...") and SVG files as cubic Bézier segments.
//
// Commands M, L, H, V, C, S, Q, T, Z in absolute and relative forms, with the SVG grammar's
// implicit repetition (extra pairs after M are L). Lines and quadratics become cubics exactly
// (control points at 1/3 and 2/3; the degree elevation 2/3 Q1 + 1/3 P). A closing Z of zero
// length adds no segment. Arcs (A) are refused with a clear error: convert them to curves in
// the editor (Inkscape: Path > Object to Path). A path of several subpaths is refused unless
// `subpath` (1-based) picks one. In a file, transform attributes of the path and its ancestors
// (matrix, translate, scale, rotate, skewX, skewY) are applied exactly to the control points.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "splinepace/interpolants.hpp"

namespace splinepace::io {

/// @throws splinepace::Error (parse_error) "WHERE: problem at position N".
std::vector<BezierSegment<2>> parse_svg_path(std::string_view d, std::optional<std::size_t> subpath = std::nullopt,
                                             const std::string& where = "--svg-path");

/// The path with id `path_id` (or the only path when `path_id` is empty) of an SVG file.
/// @throws splinepace::Error (parse_error or io_error) naming the file.
std::vector<BezierSegment<2>> read_svg_file_path(const std::string& file, const std::string& path_id,
                                                 std::optional<std::size_t> subpath = std::nullopt);

}  // namespace splinepace::io
