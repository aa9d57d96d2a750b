#include "splinepace/io/samples.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string_view>

#include "splinepace/detail/charconv.hpp"

namespace splinepace::io {

OutputFormat format_for_path(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0 ? OutputFormat::json : OutputFormat::csv;
}

SampleFileSink::SampleFileSink(OutputFile& out, OutputFormat format) : out_(out), format_(format) {}

SampleFileSink::~SampleFileSink() {
  if (writing_.valid()) writing_.wait();
}

void SampleFileSink::start(const job::SampleLayout& layout) {
  columns_.assign(layout.columns.begin(), layout.columns.end());
  for (auto& r : rows_) r = std::vector<Rows>(layout.parts);
  keys_.clear();
  std::string head;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const std::string name(job::column_name(columns_[i]));
    keys_.push_back((i ? ", \"" : "{\"") + name + "\": ");
    head += (i ? "," : "") + name;
  }
  out_.write(format_ == OutputFormat::csv ? head + "\n" : std::string("{\"samples\": [\n"));
  header_written_ = true;
}

void SampleFileSink::format_row(TextBuffer& text, const job::SampleChunk& chunk, std::size_t i) const {
  // The row is composed in a local array, numbers written in place by to_chars, and appended
  // once: one copy per row rather than one per field.
  std::array<char, 2048> row;  // 16 fields of at most 24 characters, JSON names, separators
  char* out = row.data();
  const auto put = [&](std::string_view s) { out = std::copy(s.begin(), s.end(), out); };
  const bool csv = format_ == OutputFormat::csv;
  if (!csv) put(chunk.first + i == 0 ? "  " : ",\n  ");
  std::string_view previous;  // the last number's text
  double previous_value = 0.0;
  bool previous_whole = true;
  for (std::size_t f = 0; f < columns_.size(); ++f) {
    if (csv) {
      if (f) *out++ = ',';
    } else {
      put(keys_[f]);
    }
    const job::Column c = columns_[f];
    const double v = chunk[c][i];
    char* const begin = out;
    const bool whole = job::integer_column(c);
    if (whole) {
      if (v < 0.0) *out++ = '-';
      out = std::to_chars(out, row.data() + row.size(), static_cast<std::size_t>(std::fabs(v))).ptr;
    } else if (f > 0 && !previous_whole && v == previous_value) {
      // A number equal to the one before (s and L nearly always are) is the same text: copied.
      out = std::copy(previous.data(), previous.data() + previous.size(), out);
    } else {
      out = detail::to_chars(out, row.data() + row.size(), v).ptr;
    }
    previous = std::string_view(begin, static_cast<std::size_t>(out - begin));
    previous_value = v;
    previous_whole = whole;
  }
  *out++ = csv ? '\n' : '}';
  text.append(row.data(), static_cast<std::size_t>(out - row.data()));
}

void SampleFileSink::prepare(const job::SampleChunk& part_of_chunk, unsigned part) {
  TextBuffer& text = rows_[chunks_ % 2][part].text;
  text.clear();
  for (std::size_t i = 0; i < part_of_chunk.size; ++i) format_row(text, part_of_chunk, i);
}

void SampleFileSink::wait() {
  if (writing_.valid()) writing_.get();  // rethrows a write error
}

void SampleFileSink::consume(const job::SampleChunk&) {
  std::vector<Rows>& made = rows_[chunks_ % 2];
  ++chunks_;
  wait();  // in order
  const auto write = [this, &made] {
    for (Rows& r : made) {
      out_.write(r.text);
      r.text.clear();
    }
  };
  if (made.size() > 1) writing_ = std::async(std::launch::async, write);
  else write();
}

void SampleFileSink::finish(const nlohmann::json& summary) {
  wait();
  if (format_ == OutputFormat::json) out_.write("\n],\n\"summary\": " + summary.dump(2) + "}\n");
}

}  // namespace splinepace::io
