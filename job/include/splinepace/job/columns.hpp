// The columns of a run's samples, named as in the CSV header: k (1..M), segment (1-based),
// t (local parameter), tau (global parameter), x, y[, z], s (exact arc length from P_1, or the
// distance travelled with laps), L (the target); with laps, lap; with a time axis, time, speed
// (ds/dt), accel (d2s/dt2) and the velocity vx, vy[, vz] (speed times the unit tangent); with
// frames, in 3D the quaternion qw, qx, qy, qz (and with frame vectors the tangent tx, ty, tz and
// the up ux, uy, uz), in 2D the heading. A run over many paths (run_many) adds path, the path's
// index among them, first.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace splinepace::job {

enum class Column : unsigned char {
  k, segment, t, tau, x, y, z, s, L, lap, time, speed, accel, vx, vy, vz, a_normal, v_limit,
  qw, qx, qy, qz, tx, ty, tz, ux, uy, uz, heading, path
};

inline constexpr std::size_t column_count = 30;

/// The CSV header name of a column.
std::string_view column_name(Column c);

/// k, segment, lap and path hold whole numbers (the CSV writes them without a decimal point).
inline bool integer_column(Column c) {
  return c == Column::k || c == Column::segment || c == Column::lap || c == Column::path;
}

/// What a run has: its dimension, laps, a time axis, and many paths.
struct ColumnSet {
  int dimension = 2;
  bool lap = false;
  bool kinematics = false;
  bool paths = false;
  bool frames = false;
  bool frame_vectors = false;
  bool limits = false;  ///< the limits rule: the limit curve's speed at each sample (v_limit)

  /// Every column of such a run, in the CSV's order (path first).
  std::vector<Column> all() const;
  bool has(Column c) const;
};

/// Parses a comma-separated list of column names ("x,y", "x,y,z,time"), checked against what
/// the run has; a run over many paths puts path first whatever the list says.
/// @throws Error (invalid_argument) naming an unknown column, one the run does not have (and
///         why: z in 2D, lap without --laps, time without a time axis) or one named twice.
std::vector<Column> parse_columns(std::string_view list, const ColumnSet& available);

}  // namespace splinepace::job
