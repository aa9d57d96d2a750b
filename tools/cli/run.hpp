// One run of the command line, for main() and for the web page's WebAssembly module.
#pragma once

#include <string>
#include <vector>

namespace splinepace::cli {

/// Runs `splinepace ARGS...` (the arguments after the program name): prints to std::cout and
/// std::cerr and returns the exit status (0 success, 1 bad input or a failed computation,
/// 2 bad usage). Never throws.
int run_command_line(const std::vector<std::string>& arguments);

}  // namespace splinepace::cli
