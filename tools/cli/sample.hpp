// `splinepace sample`: the job layer's run, written as CSV or JSON, with plots of the run.
#pragma once

#include "commands.hpp"
#include "common.hpp"

namespace splinepace::cli {

/// Adds --out, --format, --summary-only, --svg and --animate.
void add_output_options(CLI::App& cmd, OutputArgs& a);
int run_sample(const job::OptionList& options, const OutputArgs& a);

}  // namespace splinepace::cli
