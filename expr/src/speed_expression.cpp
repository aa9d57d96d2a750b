#include "splinepace/expr/speed_expression.hpp"

#include <algorithm>
#include <cmath>

#include "splinepace/error.hpp"
#include "splinepace/rules.hpp"

namespace splinepace::expr {
namespace {

const std::vector<std::string> kBuiltins{"s", "S", "K", "kappa", "x", "y", "z"};

}  // namespace

std::vector<std::string> speed_variables(const FeatureTable* features) {
  std::vector<std::string> v = kBuiltins;
  if (features) v.insert(v.end(), features->names.begin(), features->names.end());
  return v;
}

SpeedExpression::SpeedExpression(const std::string& text, std::optional<FeatureTable> features)
    : features_(std::move(features)),
      expression_(text, speed_variables(features_ ? &*features_ : nullptr), "--speed-expr"),
      values_(expression_.variables().size(), 0.0) {}

template <int D>
double SpeedExpression::operator()(const PathPoint<D>& p) const {
  values_[0] = p.s_fraction;
  values_[1] = p.s;
  values_[2] = p.K;
  values_[3] = p.kappa;
  values_[4] = p.point[0];
  values_[5] = p.point[1];
  values_[6] = D == 3 ? p.point[D - 1] : 0.0;
  if (features_) features_->at(p.s_fraction, std::span<double>(values_).subspan(kBuiltins.size()));
  return expression_(values_);
}

template double SpeedExpression::operator()<2>(const PathPoint<2>&) const;
template double SpeedExpression::operator()<3>(const PathPoint<3>&) const;

std::vector<double> increments_from_expression(const std::string& text, std::size_t count) {
  check_sample_count(count);
  const Expression f(text, {"i"}, "--increments-expr");
  std::vector<double> d(count - 1);
  for (std::size_t i = 1; i < count; ++i) {
    const double x = static_cast<double>(i);
    d[i - 1] = f(std::span<const double>(&x, 1));
    if (!std::isfinite(d[i - 1]) || d[i - 1] < 0.0)
      throw Error(ErrorCode::bad_rule_input, "--increments-expr '" + text + "' is " + std::to_string(d[i - 1]) +
                                                 " at i = " + std::to_string(i) +
                                                 "; increments must be finite and >= 0",
                  i - 1);
  }
  return d;
}

}  // namespace splinepace::expr
