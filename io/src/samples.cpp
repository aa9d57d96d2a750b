#include "splinepace/io/samples.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "splinepace/error.hpp"

namespace splinepace::io {
namespace {

constexpr std::size_t kChunk = 1 << 20;

template <int D>
constexpr const char* column_names() {
  return D == 2 ? "k,segment,t,tau,x,y,s,L\n" : "k,segment,t,tau,x,y,z,s,L\n";
}

template <int D>
void check_finite(std::size_t k, const Sample<D>& s) {
  bool ok = std::isfinite(s.t) && std::isfinite(s.tau) && std::isfinite(s.s) && std::isfinite(s.target);
  for (std::size_t c = 0; c < D; ++c) ok = ok && std::isfinite(s.point[c]);
  if (!ok) throw Error(ErrorCode::computation_failed, "sample " + std::to_string(k) + " is not finite");
}

}  // namespace

OutputFormat format_for_path(const std::string& path) {
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0 ? OutputFormat::json : OutputFormat::csv;
}

template <int D>
SampleWriter<D>::SampleWriter(OutputFile& out, OutputFormat format) : out_(out), format_(format) {
  buffer_.reserve(kChunk + 4096);
  buffer_ += format_ == OutputFormat::csv ? column_names<D>() : "{\"samples\": [\n";
}

template <int D>
void SampleWriter<D>::write(std::size_t k, const Sample<D>& s) {
  check_finite(k, s);
  if (format_ == OutputFormat::csv) {
    append_number(buffer_, k);
    buffer_ += ',';
    append_number(buffer_, s.segment + 1);
    for (double v : {s.t, s.tau}) {
      buffer_ += ',';
      append_number(buffer_, v);
    }
    for (std::size_t c = 0; c < D; ++c) {
      buffer_ += ',';
      append_number(buffer_, s.point[c]);
    }
    buffer_ += ',';
    append_number(buffer_, s.s);
    buffer_ += ',';
    append_number(buffer_, s.target);
    buffer_ += '\n';
  } else {
    static constexpr const char* axis[] = {"\"x\": ", "\"y\": ", "\"z\": "};
    buffer_ += first_ ? "  {\"k\": " : ",\n  {\"k\": ";
    append_number(buffer_, k);
    buffer_ += ", \"segment\": ";
    append_number(buffer_, s.segment + 1);
    buffer_ += ", \"t\": ";
    append_number(buffer_, s.t);
    buffer_ += ", \"tau\": ";
    append_number(buffer_, s.tau);
    for (std::size_t c = 0; c < D; ++c) {
      buffer_ += ", ";
      buffer_ += axis[c];
      append_number(buffer_, s.point[c]);
    }
    buffer_ += ", \"s\": ";
    append_number(buffer_, s.s);
    buffer_ += ", \"L\": ";
    append_number(buffer_, s.target);
    buffer_ += '}';
  }
  first_ = false;
  flush_if_full();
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
