#include "common.hpp"

#include "splinepace/error.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::cli {

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void usage_error(const std::string& what) { throw Error(ErrorCode::invalid_argument, what); }

io::OutputFormat output_format(const std::string& out, const std::string& format) {
  if (format.empty()) return io::format_for_path(out);
  if (format == "csv") return io::OutputFormat::csv;
  if (format == "json") return io::OutputFormat::json;
  if (format == "npy") return io::OutputFormat::npy;
  usage_error("--format " + io::quote_value(format) + " is not one of csv, json, npy");
}

void refuse_overwriting_input(const std::string& in, const std::string& out) {
  if (io::same_file(in, out)) usage_error("--out " + out + " is the input file; refusing to overwrite it");
}

void write_json(const std::string& path, const nlohmann::json& doc) {
  io::OutputFile out(path);
  out.write(doc.dump(2) + "\n");
  out.commit();
}

}  // namespace splinepace::cli
