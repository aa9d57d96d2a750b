// The `splinepace` command. The only code in the project that exits; the run itself is in
// run.cpp. Exit status: 0 success, 1 bad input or a failed computation, 2 bad usage.
#include <string>
#include <vector>

#include "run.hpp"

int main(int argc, char** argv) { return splinepace::cli::run_command_line(std::vector<std::string>(argv + 1, argv + argc)); }
