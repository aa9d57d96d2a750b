#include "splinepace/job/columns.hpp"

#include <algorithm>
#include <array>

#include "usage.hpp"

namespace splinepace::job {
namespace {

constexpr std::array<std::string_view, column_count> kNames{
    "k",  "segment", "t",       "tau",     "x",  "y",  "z",  "s",  "L",  "lap", "time", "speed", "accel", "vx", "vy",
    "vz", "a_normal", "v_limit", "qw",      "qx", "qy", "qz", "tx", "ty", "tz",  "ux",   "uy",    "uz",    "heading",
    "path"};
// The names --columns takes (path is not one: many paths always have it).
constexpr std::size_t kNameable = column_count - 1;

}  // namespace

std::string_view column_name(Column c) { return kNames[static_cast<std::size_t>(c)]; }

std::vector<Column> ColumnSet::all() const {
  std::vector<Column> out;
  out.reserve(column_count);
  if (paths) out.push_back(Column::path);
  for (std::size_t i = 0; i < kNameable; ++i) {
    const Column c = static_cast<Column>(i);
    const bool third = c == Column::z || c == Column::vz;
    const bool timed = c == Column::time || c == Column::speed || c == Column::accel || c == Column::vx ||
                       c == Column::vy || c == Column::vz || c == Column::a_normal;
    if ((third && dimension != 3) || (c == Column::lap && !lap) || (timed && !kinematics) ||
        (c == Column::v_limit && !limits))
      continue;
    const bool quaternion = c == Column::qw || c == Column::qx || c == Column::qy || c == Column::qz;
    const bool vector = c >= Column::tx && c <= Column::uz;
    if ((quaternion && !(frames && dimension == 3)) || (vector && !(frame_vectors && dimension == 3)) ||
        (c == Column::heading && !(frames && dimension == 2)))
      continue;
    out.push_back(c);
  }
  return out;
}

bool ColumnSet::has(Column c) const {
  const std::vector<Column> a = all();
  return std::find(a.begin(), a.end(), c) != a.end();
}

std::vector<Column> parse_columns(std::string_view list, const ColumnSet& available) {
  std::vector<Column> out;
  if (available.paths) out.push_back(Column::path);
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    const auto it = std::find(kNames.begin(), kNames.begin() + kNameable, name);
    if (it == kNames.begin() + kNameable)
      usage_error("--columns: unknown column '" + std::string(name) +
                  "'; the columns are k, segment, t, tau, x, y, z, s, L, lap, time, speed, accel, vx, vy, vz, "
                  "a_normal, v_limit, qw, qx, qy, qz, tx, ty, tz, ux, uy, uz, heading");
    const Column c = static_cast<Column>(it - kNames.begin());
    if (!available.has(c)) {
      const bool quaternion = c >= Column::qw && c <= Column::qz, vector = c >= Column::tx && c <= Column::uz;
      const std::string why =
          c == Column::z || c == Column::vz ? "the input is 2D"
          : c == Column::lap                ? "there is no --laps"
          : quaternion                      ? (available.frames ? "the input is 2D (its frame is the heading)" : "there is no --frame")
          : vector ? (available.dimension != 3 ? "the input is 2D" : "there is no --frame-vectors")
          : c == Column::heading ? (available.frames ? "the input is 3D (its frames are qw, qx, qy, qz)" : "there is no --frame")
          : c == Column::v_limit ? "it is the limits rule's (--rule limits)"
                                 : "there is no time axis (--fps or --duration)";
      usage_error("--columns: this run has no column '" + std::string(name) + "' (" + why + ")");
    }
    if (std::find(out.begin(), out.end(), c) != out.end())
      usage_error("--columns: '" + std::string(name) + "' is named twice");
    out.push_back(c);
    start = comma + 1;
  }
  return out;
}

}  // namespace splinepace::job
