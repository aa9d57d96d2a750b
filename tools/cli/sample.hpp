// `splinepace sample`: rules, methods, the time axis, laps, and the output of samples.
#pragma once

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "common.hpp"

namespace splinepace::cli {

void add_sample_options(CLI::App& cmd, SampleArgs& a);
int run_sample(const io::PointData& data, const SplineArgs& sa, const SampleArgs& a, Clock::time_point t_start);

}  // namespace splinepace::cli
