#include "splinepace/io/samples.hpp"

#include <array>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <nlohmann/json.hpp>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"

namespace splinepace::io {
namespace {

constexpr std::size_t kChunk = 1 << 20;

template <int D>
std::vector<std::string> column_names(SampleColumns c) {
  std::vector<std::string> n{"k", "segment", "t", "tau", "x", "y"};
  if (D == 3) n.push_back("z");
  n.insert(n.end(), {"s", "L"});
  if (c.lap) n.push_back("lap");
  if (c.kinematics) {
    n.insert(n.end(), {"time", "speed", "accel", "vx", "vy"});
    if (D == 3) n.push_back("vz");
  }
  return n;
}

}  // namespace

OutputFormat format_for_path(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0 ? OutputFormat::json : OutputFormat::csv;
}

template <int D>
SampleWriter<D>::SampleWriter(OutputFile& out, OutputFormat format, SampleColumns columns)
    : out_(out), format_(format), columns_(columns) {
  buffer_.reserve(kChunk + 4096);
  const std::vector<std::string> names = column_names<D>(columns);
  if (format_ == OutputFormat::csv) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i) buffer_ += ',';
      buffer_ += std::string_view(names[i]);
    }
    buffer_ += '\n';
  } else {
    buffer_ += "{\"samples\": [\n";
  }
  for (std::size_t i = 0; i < names.size(); ++i) names_.push_back((i ? ", \"" : "{\"") + names[i] + "\": ");
}

template <int D>
void SampleWriter<D>::write(std::size_t k, const Sample<D>& s, const SampleExtras<D>& x) {
  format(buffer_, k, s, x);
  flush_if_full();
}

template <int D>
void SampleWriter<D>::write_formatted(std::string_view rows) {
  if (!buffer_.empty()) out_.write(buffer_);  // what came before, then the rows without a copy
  buffer_.clear();
  out_.write(rows);
}

template <int D>
void SampleWriter<D>::format(TextBuffer& buffer, std::size_t k, const Sample<D>& s, const SampleExtras<D>& x) const {
  // The row's values in column order; the integer columns (k, segment, lap) are marked.
  std::array<double, 17> v;
  std::array<bool, 17> whole{};
  std::size_t n = 0;
  const auto add = [&](double value, bool integer = false) {
    whole[n] = integer;
    v[n++] = value + 0.0;  // -0 (a zero speed times a tangent) is written as 0
  };
  add(static_cast<double>(k), true);
  add(static_cast<double>(s.segment + 1), true);
  add(s.t);
  add(s.tau);
  for (std::size_t c = 0; c < D; ++c) add(s.point[c]);
  add(s.s);
  add(s.target);
  if (columns_.lap) add(static_cast<double>(x.lap), true);  // |lap| < 2^53: exact
  if (columns_.kinematics) {
    add(x.time);
    add(x.speed);
    add(x.accel);
    for (std::size_t c = 0; c < D; ++c) add(x.velocity[c]);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw Error(ErrorCode::computation_failed, "sample " + std::to_string(k) + ": " +
                                                     names_[i].substr(names_[i].find('"') + 1, names_[i].rfind('"') - names_[i].find('"') - 1) +
                                                     " is not finite");
  // The row is composed in a local array, numbers written in place by to_chars, and appended
  // once: one copy per row rather than one per field.
  std::array<char, 2048> row;  // 17 fields of at most 24 characters, JSON names, separators
  char* out = row.data();
  char* const end = row.data() + row.size();
  const auto put = [&](std::string_view text) { out = std::copy(text.begin(), text.end(), out); };
  if (format_ == OutputFormat::json) put(k == 1 ? "  " : ",\n  ");
  std::string_view previous;  // the last number's text
  for (std::size_t i = 0; i < n; ++i) {
    if (format_ == OutputFormat::csv) {
      if (i) *out++ = ',';
    } else {
      put(names_[i]);
    }
    // A number equal to the one before (s and L nearly always are) is the same text: copied.
    char* const begin = out;
    if (whole[i]) {
      if (v[i] < 0.0) *out++ = '-';
      out = std::to_chars(out, end, static_cast<std::size_t>(std::fabs(v[i]))).ptr;
    } else if (i > 0 && !whole[i - 1] && v[i] == v[i - 1]) {
      out = std::copy(previous.data(), previous.data() + previous.size(), out);
    } else {
      out = detail::to_chars(out, end, v[i]).ptr;
    }
    previous = std::string_view(begin, static_cast<std::size_t>(out - begin));
  }
  *out++ = format_ == OutputFormat::csv ? '\n' : '}';
  buffer.append(row.data(), static_cast<std::size_t>(out - row.data()));
}

template <int D>
void SampleWriter<D>::flush_if_full() {
  if (buffer_.size() >= kChunk) {
    out_.write(buffer_);
    buffer_.clear();
  }
}

template <int D>
void SampleWriter<D>::finish(const nlohmann::json& summary) {
  if (format_ == OutputFormat::json) {
    buffer_ += "\n],\n\"summary\": ";
    buffer_ += summary.dump(2);
    buffer_ += "}\n";
  }
  out_.write(buffer_);
  buffer_.clear();
}

template class SampleWriter<2>;
template class SampleWriter<3>;

}  // namespace splinepace::io
