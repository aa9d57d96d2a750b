// The samples of a run as CSV or JSON (design.md "Output CSV"): a header, then one row per
// sample with the run's columns (job/columns.hpp), integers for k, segment and lap, every
// other number in the shortest form that reads back to the same double. The sink formats the
// rows of a chunk on the run's workers and writes them in order, the writing of one chunk
// overlapping the making of the next, so any number of samples streams in bounded memory.
#pragma once

#include <array>
#include <cstddef>
#include <future>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splinepace/io/text.hpp"
#include "splinepace/job/sample_sink.hpp"

namespace splinepace::io {

enum class OutputFormat { csv, json };

/// csv unless the path ends in .json.
OutputFormat format_for_path(const std::string& path);

class SampleFileSink final : public job::SampleSink {
 public:
  /// Writes to `out`, which the caller commits after finish().
  SampleFileSink(OutputFile& out, OutputFormat format);
  SampleFileSink(const SampleFileSink&) = delete;
  SampleFileSink& operator=(const SampleFileSink&) = delete;
  ~SampleFileSink() override;

  void start(const job::SampleLayout& layout) override;
  void prepare(const job::SampleChunk& part_of_chunk, unsigned part) override;
  void consume(const job::SampleChunk& chunk) override;
  /// After the run: the last rows, then for JSON the summary object, and the document closed.
  /// @throws Error (io_error) on a write error.
  void finish(const nlohmann::json& summary);

  /// Appends the row of sample `i` of `chunk` (the CSV line or the JSON object) to `text`.
  void format_row(TextBuffer& text, const job::SampleChunk& chunk, std::size_t i) const;

 private:
  struct alignas(64) Rows {  // one cache line each: every append writes the string's size
    TextBuffer text;
  };
  void wait();

  OutputFile& out_;
  OutputFormat format_;
  std::vector<job::Column> columns_;
  std::vector<std::string> keys_;  // JSON: the column names with their quotes and ": "
  std::size_t chunks_ = 0;         // chunks consumed
  bool header_written_ = false;
  // Two sets of rows: chunk c - 1 is written (a copy into the kernel, as costly as formatting)
  // on its own thread while the workers format chunk c.
  std::array<std::vector<Rows>, 2> rows_;
  std::future<void> writing_;
};

}  // namespace splinepace::io
