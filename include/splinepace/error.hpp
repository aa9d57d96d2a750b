// The one exception type the library throws for bad input or a computation that cannot
// succeed. Messages name the input, its index and the rule broken; the I/O layer adds the
// file and line, and the CLI maps the code to an exit status.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace splinepace {

enum class ErrorCode {
  invalid_argument,    ///< an option or parameter out of its domain (bad usage of the API)
  bad_rule_input,      ///< values given to a rule (relative positions, increments) unusable
  too_few_points,      ///< fewer points than the fit needs
  non_finite_input,    ///< NaN or Inf in the data
  coincident_points,   ///< consecutive points coincide: the chord (and the parameter step) is 0
  parse_error,         ///< a file that cannot be read as the format it should be
  degenerate_geometry, ///< the curve cannot support the request (e.g. zero length)
  computation_failed,  ///< a numerical result would not be finite
  io_error,            ///< a file that cannot be opened, read or written
};

/// Thrown by every validating entry point of splinepace.
/// `item()` is the index of the offending input element (a point, a row of a rule file)
/// when there is one, so a reader can turn it into a file line.
class Error : public std::invalid_argument {
 public:
  Error(ErrorCode code, const std::string& message, std::optional<std::size_t> item = {})
      : std::invalid_argument(message), code_(code), item_(item) {}

  ErrorCode code() const noexcept { return code_; }
  std::optional<std::size_t> item() const noexcept { return item_; }

 private:
  ErrorCode code_;
  std::optional<std::size_t> item_;
};

}  // namespace splinepace
