// Helpers shared by the subcommands: options that fit the spline, usage errors, output checks.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "splinepace/io/points.hpp"
#include "splinepace/io/samples.hpp"
#include "splinepace/splinepace.hpp"

namespace splinepace::cli {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0);

/// @throws Error (invalid_argument): the CLI maps it to exit status 2.
[[noreturn]] void usage_error(const std::string& what);

void add_spline_options(CLI::App& cmd, SplineArgs& a);

/// Fits the spline of the options; library errors get the file and line of the point.
template <int D>
CubicSpline<D> fit_from(const io::PointData& data, const SplineArgs& a);

/// The input: points from --in, or the control polygon of an SVG path (--svg-path, or an
/// SVG --in file), which sets the curve to bezier.
io::PointData read_input(SplineArgs& a);

/// --count as a whole number in [2, 10^9]; a usage error otherwise.
std::size_t parse_count(const std::string& text);

/// `format` if given, else from the extension of `out`.
io::OutputFormat output_format(const std::string& out, const std::string& format);

void refuse_overwriting_input(const std::string& in, const std::string& out);
void require_planar(const io::PointData& data, const std::string& what);
void write_json(const std::string& path, const nlohmann::json& doc);

template <int D>
nlohmann::json spline_summary(const io::PointData& data, const SplineArgs& a, const CubicSpline<D>& spline);

}  // namespace splinepace::cli
