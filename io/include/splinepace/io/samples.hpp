// Streaming output of samples as CSV or JSON (design.md "Output CSV"): a header, then one
// row per sample with columns k, segment (1-based), t, tau, x, y[, z], s, L. Numbers are
// written by std::to_chars in the shortest form that reads back exactly. Rows are buffered
// and written in chunks, so any number of samples streams in constant memory.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "splinepace/io/text.hpp"
#include "splinepace/placement.hpp"

namespace splinepace::io {

enum class OutputFormat { csv, json };

/// csv unless the path ends in .json.
OutputFormat format_for_path(const std::string& path);

template <int D>
class SampleWriter {
 public:
  SampleWriter(OutputFile& out, OutputFormat format);
  /// Appends sample k (1-based).
  /// @throws splinepace::Error (computation_failed) if a value is not finite: never NaN out.
  void write(std::size_t k, const Sample<D>& sample);
  /// Flushes; JSON output gets the summary object and is closed.
  void finish(const nlohmann::json& summary);

 private:
  void flush_if_full();
  OutputFile& out_;
  OutputFormat format_;
  std::string buffer_;
  bool first_ = true;
};

}  // namespace splinepace::io
