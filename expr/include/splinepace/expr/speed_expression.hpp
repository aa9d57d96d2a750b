// The speed rule's expression: v as a function of the place on the path, with the columns of
// a features file as extra variables, and the increments rule's expression in i.
//
// Variables: s (arc length as a fraction 0..1), S (arc length), K (eq. 5), kappa (|curvature|),
// x, y, z (z = 0 for planar paths), and every feature column. Features come from a CSV with a
// column s (fractions 0..1, strictly increasing) and any named columns; they are interpolated
// linearly in s and held constant before the first and after the last row.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "splinepace/expr/expression.hpp"
#include "splinepace/input_data.hpp"
#include "splinepace/motion.hpp"

namespace splinepace::expr {

using FeatureTable = splinepace::FeatureTable;  // input_data.hpp; read by io::read_features

/// The variable names of a speed expression: s, S, K, kappa, x, y, z, then the features.
std::vector<std::string> speed_variables(const FeatureTable* features);

class SpeedExpression {
 public:
  /// @throws Error (invalid_argument) for an expression that does not parse.
  SpeedExpression(const std::string& text, std::optional<FeatureTable> features = std::nullopt);

  template <int D>
  double operator()(const PathPoint<D>& p) const;
  const Expression& expression() const { return expression_; }

 private:
  std::optional<FeatureTable> features_;
  Expression expression_;
  mutable std::vector<double> values_;
};

/// Increments d_i = f(i) for i = 1..count-1 (the increments rule without a file).
/// @throws Error (invalid_argument) for an expression that does not parse; (bad_rule_input)
///         naming i where a value is negative or not finite.
std::vector<double> increments_from_expression(const std::string& text, std::size_t count);

}  // namespace splinepace::expr
