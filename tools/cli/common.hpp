// Helpers shared by the subcommands: timing, usage errors, output files.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>

#include "splinepace/io/samples.hpp"

namespace splinepace::cli {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0);

/// @throws Error (invalid_argument): the CLI maps it to exit status 2.
[[noreturn]] void usage_error(const std::string& what);

/// `format` ("csv", "json") if given, else from the extension of `out`.
io::OutputFormat output_format(const std::string& out, const std::string& format);

void refuse_overwriting_input(const std::string& in, const std::string& out);
void write_json(const std::string& path, const nlohmann::json& doc);

}  // namespace splinepace::cli
