// Usage errors (bad options: exit status 2 in the command). Internal to the job layer.
#pragma once

#include <cstddef>
#include <string>

namespace splinepace::job {

/// @throws Error (invalid_argument).
[[noreturn]] void usage_error(const std::string& what);

/// --count as a whole number in [2, 10^9].
std::size_t parse_count(const std::string& text);

/// "%.10g" of x, for messages.
std::string short_number(double x);

}  // namespace splinepace::job
