// What `splinepace measure` and `splinepace implicit` print, as JSON values: the lengths of a
// fitted curve, and each segment's coefficients with the implicit form of [HN] eq. (2).
#pragma once

#include <cstddef>

#include <nlohmann/json.hpp>

#include "splinepace/input_data.hpp"
#include "splinepace/job/sample_spec.hpp"

namespace splinepace::job {

struct MeasureSpec {
  InputSpec input;
  FitSpec fit;
  std::size_t m1 = 9;  ///< sample method 1 points per segment (the polyline length)
};

struct ImplicitSpec {
  InputSpec input;
  FitSpec fit;
  bool local = false;  ///< each segment's start moved to the origin
};

/// The fit's summary with `length` (exact, P_1..P_n), `m1`, `polyline_length` (sample method
/// 1), and `segments`: each with `segment` (1-based), `t_length` (the knot interval), `length`
/// (its own exact arc length) and `runout` for the segment of an additional point.
/// @throws Error as the fit (naming the point's file and line).
nlohmann::json measure_report(const MeasureSpec& spec, const PointData& points);

/// {"form": "global" | "local", "segments": [{segment, t_length, a, b, A..J[, origin][, runout]}]}.
/// @throws Error (invalid_argument) for 3D points; as the fit.
nlohmann::json implicit_report(const ImplicitSpec& spec, const PointData& points);

}  // namespace splinepace::job
