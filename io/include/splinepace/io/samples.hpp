// Streaming output of samples as CSV or JSON (design.md "Output CSV"): a header, then one
// row per sample with columns k, segment (1-based), t, tau, x, y[, z], s, L, then, when
// asked for, lap (laps around a closed path, from 1) and the time axis: time, speed
// (ds/dt), accel (d2s/dt2), vx, vy[, vz] (the velocity: speed times the unit tangent). Numbers are
// written by std::to_chars in the shortest form that reads back exactly. Rows are buffered
// and written in chunks, so any number of samples streams in constant memory.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splinepace/io/text.hpp"
#include "splinepace/placement.hpp"

namespace splinepace::io {

enum class OutputFormat { csv, json };

/// Which optional columns a writer has.
struct SampleColumns {
  bool lap = false;
  bool kinematics = false;
};

/// The optional values of one row.
template <int D>
struct SampleExtras {
  long long lap = 1;  ///< laps from 1 (0 or less when a back easing runs before the start)
  double time = 0, speed = 0, accel = 0;
  Vec<D> velocity{};
};

/// csv unless the path ends in .json.
OutputFormat format_for_path(const std::string& path);

template <int D>
class SampleWriter {
 public:
  SampleWriter(OutputFile& out, OutputFormat format, SampleColumns columns = {});
  /// Appends sample k (1-based); `extras` fills the optional columns.
  /// @throws splinepace::Error (computation_failed) if a value is not finite: never NaN out.
  void write(std::size_t k, const Sample<D>& sample, const SampleExtras<D>& extras = {});
  /// Appends row k's text to `buffer` without writing it (k = 1 is the first row). Const:
  /// threads may format disjoint rows at once, then hand them to write_formatted in order.
  /// @throws splinepace::Error (computation_failed) if a value is not finite.
  void format(TextBuffer& buffer, std::size_t k, const Sample<D>& sample, const SampleExtras<D>& extras = {}) const;
  /// Appends rows made by format(), in order.
  void write_formatted(std::string_view rows);
  /// Flushes; JSON output gets the summary object and is closed.
  void finish(const nlohmann::json& summary);

 private:
  void flush_if_full();
  OutputFile& out_;
  OutputFormat format_;
  SampleColumns columns_;
  std::vector<std::string> names_;  // column names, as JSON keys with their quotes and ": "
  TextBuffer buffer_;
};

}  // namespace splinepace::io
