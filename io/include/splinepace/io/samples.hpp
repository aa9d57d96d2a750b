// The samples of a run as CSV, JSON or NumPy's .npy (design.md "Output CSV"): the run's columns
// (job/columns.hpp), integers for k, segment and lap, every other number in the shortest form
// that reads back to the same double (CSV, JSON) or as the double itself (.npy). A run over many
// paths leads with the path's id as the input spelled it, under the input's name for it. The
// sink formats the rows of a chunk on the run's workers and writes them in order, the writing of
// one chunk overlapping the making of the next, so any number of samples streams in bounded
// memory.
#pragma once

#include <array>
#include <cstddef>
#include <future>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "splinepace/input_data.hpp"
#include "splinepace/io/text.hpp"
#include "splinepace/job/sample_sink.hpp"

namespace splinepace::io {

/// npy: NumPy's format version 1.0 (3.0 when a name is not ASCII): a structured array of one
/// record per sample, one field per column ('<f8', '<i8' for k, segment and lap; the path's id
/// as '<i8' when every id is a whole number, else as '<U' text), readable by numpy.load.
enum class OutputFormat { csv, json, npy };

/// json or npy by the path's extension, else csv.
OutputFormat format_for_path(const std::string& path);

class SampleFileSink final : public job::SampleSink {
 public:
  /// Writes to `out`, which the caller commits after finish(). `paths`, for a run over many
  /// paths, gives the ids of the path column (kept by reference).
  SampleFileSink(OutputFile& out, OutputFormat format, const PathSet* paths = nullptr);
  SampleFileSink(const SampleFileSink&) = delete;
  SampleFileSink& operator=(const SampleFileSink&) = delete;
  ~SampleFileSink() override;

  /// @throws Error (io_error) for .npy on stdout when the count is not known at the start.
  void start(const job::SampleLayout& layout) override;
  void prepare(const job::SampleChunk& part_of_chunk, unsigned part) override;
  void consume(const job::SampleChunk& chunk) override;
  /// After the run: the last rows, then for JSON the summary object and the document closed,
  /// for .npy the header's count.
  /// @throws Error (io_error) on a write error.
  void finish(const nlohmann::json& summary);

  /// Appends the row of sample `i` of `chunk` (the CSV line, the JSON object or the record) to
  /// `text`.
  void format_row(TextBuffer& text, const job::SampleChunk& chunk, std::size_t i) const;

 private:
  struct alignas(64) Rows {  // one cache line each: every append writes the string's size
    TextBuffer text;
  };
  /// A field of an .npy record.
  struct Field {
    job::Column column;
    std::size_t offset;
    char kind;  // 'f' a double, 'i' a whole number, 'p' the path's id as a whole number, 'U' as text
  };
  void wait();
  std::string npy_header(std::size_t rows) const;
  void format_records(TextBuffer& text, const job::SampleChunk& chunk) const;

  OutputFile& out_;
  OutputFormat format_;
  const PathSet* paths_;
  std::vector<job::Column> columns_;
  std::vector<std::string> keys_;  // JSON: the column names with their quotes and ": "
  std::vector<std::string> ids_;   // the path column's text: CSV fields, JSON values or .npy UTF-32
  std::vector<Field> fields_;      // .npy
  std::size_t record_size_ = 0, id_width_ = 0, header_size_ = 0, rows_ = 0;
  bool integer_ids_ = false, count_known_ = false;
  std::size_t chunks_ = 0;  // chunks consumed
  // Two sets of rows: chunk c - 1 is written (a copy into the kernel, as costly as formatting)
  // on its own thread while the workers format chunk c.
  std::array<std::vector<Rows>, 2> rows_made_;
  std::future<void> writing_;
};

}  // namespace splinepace::io
