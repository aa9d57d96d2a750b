// User expressions (muParser): the speed of the speed rule, the increments of the
// increments rule. Constants pi and e; ^ for powers; functions sin cos tan asin acos atan
// atan2 sinh cosh tanh exp ln log (both natural) log10 log2 sqrt abs min max floor ceil.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace splinepace::expr {

class Expression {
 public:
  /// Parses `text` with the given variable names. `what` names the expression in messages
  /// (e.g. "--speed-expr").
  /// @throws Error (invalid_argument) "WHAT 'TEXT': problem at position N" for a syntax error,
  ///         an unknown name, or a variable name that is not an identifier.
  Expression(std::string text, std::vector<std::string> variables, std::string what);
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  ~Expression();

  /// The value with the variables set to `values` (in the order given at construction).
  /// @throws Error (computation_failed) if the evaluation fails.
  double operator()(std::span<const double> values) const;

  const std::string& text() const { return text_; }
  const std::vector<std::string>& variables() const { return variables_; }

  /// The constants, operators and functions, for --help.
  static std::string help();

 private:
  struct Impl;
  std::string text_, what_;
  std::vector<std::string> variables_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace splinepace::expr
