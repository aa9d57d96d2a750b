#include "splinepace/io/samples.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string_view>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"
#include "splinepace/io/csv.hpp"

namespace splinepace::io {
namespace {

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// "0" or a whole number without leading zeros that fits in 64 bits (so that it reads back as
/// the same text).
bool whole_number(std::string_view id) {
  const std::string_view digits = !id.empty() && id.front() == '-' ? id.substr(1) : id;
  if (digits.empty() || digits.size() > 18 || (digits.size() > 1 && digits.front() == '0') || (digits == "0" && id != "0"))
    return false;
  return std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// The code points of UTF-8 text (an invalid byte becomes U+FFFD).
std::u32string utf32(std::string_view text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    char32_t cp = n == 1 ? c : n == 2 ? c & 0x1f : n == 3 ? c & 0x0f : c & 0x07;
    bool ok = n > 0 && i + static_cast<std::size_t>(n) <= text.size();
    for (int k = 1; ok && k < n; ++k) {
      const auto b = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
      ok = (b >> 6) == 2;
      cp = (cp << 6) | (b & 0x3f);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? static_cast<std::size_t>(n) : 1;
  }
  return out;
}

/// A Python string literal's body: backslashes and single quotes escaped.
std::string python_literal(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out;
}

std::string json_string(const std::string& text) { return nlohmann::json(text).dump(); }

}  // namespace

OutputFormat format_for_path(const std::string& path) {
  if (ends_with(path, ".json")) return OutputFormat::json;
  if (ends_with(path, ".npy")) return OutputFormat::npy;
  return OutputFormat::csv;
}

SampleFileSink::SampleFileSink(OutputFile& out, OutputFormat format, const PathSet* paths)
    : out_(out), format_(format), paths_(paths) {}

SampleFileSink::~SampleFileSink() {
  if (writing_.valid()) writing_.wait();
}

void SampleFileSink::start(const job::SampleLayout& layout) {
  columns_.assign(layout.columns.begin(), layout.columns.end());
  for (auto& r : rows_made_) r = std::vector<Rows>(layout.parts);
  const std::string id_name = paths_ ? paths_->id_name : "path";
  const auto name_of = [&](job::Column c) { return c == job::Column::path ? id_name : std::string(job::column_name(c)); };
  // The path column's text for each path.
  ids_.clear();
  integer_ids_ = paths_ && std::all_of(paths_->ids.begin(), paths_->ids.end(), whole_number);
  id_width_ = 1;
  if (paths_) {
    for (const std::string& id : paths_->ids) id_width_ = std::max(id_width_, utf32(id).size());
    for (const std::string& id : paths_->ids) {
      if (format_ == OutputFormat::csv) {
        ids_.push_back(csv_field(id));
      } else if (format_ == OutputFormat::json) {
        ids_.push_back(integer_ids_ ? id : json_string(id));
      } else if (integer_ids_) {
        ids_.emplace_back(8, '\0');
        const std::int64_t w = std::stoll(id);
        std::memcpy(ids_.back().data(), &w, 8);
      } else {
        std::u32string wide = utf32(id);
        wide.resize(id_width_, U'\0');
        std::string bytes(wide.size() * 4, '\0');
        for (std::size_t i = 0; i < wide.size(); ++i)
          for (std::size_t b = 0; b < 4; ++b) bytes[i * 4 + b] = static_cast<char>((wide[i] >> (8 * b)) & 0xff);
        ids_.push_back(std::move(bytes));
      }
    }
  }
  keys_.clear();
  std::string head;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    keys_.push_back((i ? ", " : "{") + json_string(name_of(columns_[i])) + ": ");
    head += (i ? "," : "") + csv_field(name_of(columns_[i]));
  }
  if (format_ == OutputFormat::npy) {
    fields_.clear();
    record_size_ = 0;
    for (const job::Column c : columns_) {
      const char kind = c == job::Column::path && paths_ ? (integer_ids_ ? 'p' : 'U') : job::integer_column(c) ? 'i' : 'f';
      fields_.push_back({c, record_size_, kind});
      record_size_ += kind == 'U' ? 4 * id_width_ : 8;
    }
    count_known_ = layout.count > 0;
    if (!count_known_ && !out_.seekable())
      throw Error(ErrorCode::io_error, "an .npy file of many paths cannot go to stdout: its header holds the row "
                                       "count, known at the end (give --out FILE.npy)");
    header_size_ = 0;
    const std::string header = npy_header(layout.count);
    header_size_ = header.size();
    out_.write(header);
  } else {
    out_.write(format_ == OutputFormat::csv ? head + "\n" : std::string("{\"samples\": [\n"));
  }
  rows_ = 0;
}

std::string SampleFileSink::npy_header(std::size_t rows) const {
  const std::string id_name = paths_ ? paths_->id_name : "path";
  std::string dict = "{'descr': [";
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    const job::Column c = fields_[i].column;
    const std::string name = c == job::Column::path ? id_name : std::string(job::column_name(c));
    const char kind = fields_[i].kind;
    const std::string type = kind == 'U' ? "<U" + std::to_string(id_width_) : kind == 'f' ? "<f8" : "<i8";
    dict += (i ? ", ('" : "('") + python_literal(name) + "', '" + type + "')";
  }
  dict += "], 'fortran_order': False, 'shape': (" + std::to_string(rows) + ",), }";
  const bool ascii = std::all_of(dict.begin(), dict.end(), [](char ch) { return static_cast<unsigned char>(ch) < 0x80; });
  const std::size_t prefix = ascii ? 10 : 12;  // magic, version, header length (2 or 4 bytes)
  // Room for a count of 20 digits, so that the header can be rewritten in place at the end.
  const std::size_t total = header_size_ ? header_size_ : (prefix + dict.size() + 20 + 1 + 63) / 64 * 64;
  dict.append(total - prefix - dict.size() - 1, ' ');
  dict += '\n';
  std::string h = "\x93NUMPY";
  h += static_cast<char>(ascii ? 1 : 3);
  h += '\0';
  const std::size_t len = total - prefix;
  for (std::size_t b = 0; b < prefix - 8; ++b) h += static_cast<char>((len >> (8 * b)) & 0xff);
  return h + dict;
}

void SampleFileSink::format_records(TextBuffer& text, const job::SampleChunk& chunk) const {
  // Records are made in a buffer on the stack and appended in blocks (fewer appends, no
  // zero-filled growth of the text).
  std::array<char, 16384> buf;
  const std::size_t per_block = std::max<std::size_t>(1, buf.size() / record_size_);
  std::vector<char> big;  // a record longer than the buffer (very long ids)
  char* const base = record_size_ <= buf.size() ? buf.data() : (big.resize(record_size_), big.data());
  for (std::size_t i0 = 0; i0 < chunk.size; i0 += per_block) {
    const std::size_t n = std::min(per_block, chunk.size - i0);
    for (const Field& f : fields_) {
      const double* v = chunk[f.column] + i0;
      char* out = base + f.offset;
      if (f.kind == 'f') {
        for (std::size_t i = 0; i < n; ++i, out += record_size_) std::memcpy(out, v + i, 8);
      } else if (f.kind == 'i') {
        for (std::size_t i = 0; i < n; ++i, out += record_size_) {
          const auto w = static_cast<std::int64_t>(v[i]);
          std::memcpy(out, &w, 8);
        }
      } else {  // the path's id, as its bytes: a '<i8' ('p') or UTF-32 text ('U')
        for (std::size_t i = 0; i < n; ++i, out += record_size_) {
          const std::string& id = ids_[static_cast<std::size_t>(v[i])];
          std::memcpy(out, id.data(), id.size());
        }
      }
    }
    text.append(base, n * record_size_);
  }
}

void SampleFileSink::format_row(TextBuffer& text, const job::SampleChunk& chunk, std::size_t i) const {
  if (format_ == OutputFormat::npy) {
    format_records(text, chunk.part(i, 1));
    return;
  }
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
  std::string long_row;  // a row with a long id, beyond the local array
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
    if (c == job::Column::path && paths_) {
      const std::string& id = ids_[static_cast<std::size_t>(v)];
      if (id.size() > 512) {  // flush what is composed and append the id itself
        long_row.append(row.data(), static_cast<std::size_t>(out - row.data()));
        long_row += id;
        out = row.data();
      } else {
        put(id);
      }
    } else if (whole) {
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
  if (!long_row.empty()) text.append(long_row.data(), long_row.size());
  text.append(row.data(), static_cast<std::size_t>(out - row.data()));
}

void SampleFileSink::prepare(const job::SampleChunk& part_of_chunk, unsigned part) {
  TextBuffer& text = rows_made_[chunks_ % 2][part].text;
  text.clear();
  if (format_ == OutputFormat::npy) format_records(text, part_of_chunk);
  else
    for (std::size_t i = 0; i < part_of_chunk.size; ++i) format_row(text, part_of_chunk, i);
}

void SampleFileSink::wait() {
  if (writing_.valid()) writing_.get();  // rethrows a write error
}

void SampleFileSink::consume(const job::SampleChunk& chunk) {
  std::vector<Rows>& made = rows_made_[chunks_ % 2];
  ++chunks_;
  rows_ += chunk.size;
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
  if (format_ == OutputFormat::npy && !count_known_) out_.write_at(0, npy_header(rows_));
}

}  // namespace splinepace::io
