#include "splinepace/expr/speed_expression.hpp"

#include <algorithm>
#include <cmath>

#include "splinepace/error.hpp"
#include "splinepace/io/text.hpp"
#include "splinepace/rules.hpp"

namespace splinepace::expr {
namespace {

const std::vector<std::string> kBuiltins{"s", "S", "K", "kappa", "x", "y", "z"};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw Error(ErrorCode::parse_error, where + ": " + what);
}

}  // namespace

void FeatureTable::at(double q, std::span<double> out) const {
  const std::size_t n = s.size();
  std::size_t hi = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), q) - s.begin());
  for (std::size_t f = 0; f < names.size(); ++f) {
    const std::vector<double>& v = values[f];
    if (hi == 0) out[f] = v.front();
    else if (hi == n) out[f] = v.back();
    else {
      const double w = (q - s[hi - 1]) / (s[hi] - s[hi - 1]);
      out[f] = v[hi - 1] + w * (v[hi] - v[hi - 1]);
    }
  }
}

FeatureTable features_from_csv(const io::CsvTable& t) {
  if (t.header.empty())
    fail(t.rows() ? t.where(0) : t.source, "a features file needs a header naming its columns (s and the features)");
  const std::string head = t.source + ":" + std::to_string(t.header_line);
  const std::size_t sc = t.column("s");
  if (sc == t.columns) fail(head, "a features file needs a column s (the arc length as a fraction 0..1)");
  if (t.columns < 2) fail(head, "a features file needs at least one feature column besides s");
  if (t.rows() == 0) fail(t.source, "the features file has no rows");
  FeatureTable out;
  for (std::size_t c = 0; c < t.columns; ++c) {
    if (c == sc) continue;
    const std::string& name = t.header[c];
    if (std::find(kBuiltins.begin(), kBuiltins.end(), name) != kBuiltins.end())
      fail(head, "feature column " + io::quote_value(name) + " has the name of a built-in variable");
    if (std::find(out.names.begin(), out.names.end(), name) != out.names.end())
      fail(head, "feature column " + io::quote_value(name) + " appears twice");
    out.names.push_back(name);
    std::vector<double> v(t.rows());
    for (std::size_t r = 0; r < t.rows(); ++r) v[r] = t.at(r, c);
    out.values.push_back(std::move(v));
  }
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double s = t.at(r, sc);
    if (!(s >= 0.0 && s <= 1.0)) fail(t.where(r), "s = " + std::to_string(s) + " is outside 0..1 (s is a fraction of the path)");
    if (r > 0 && !(s > out.s.back()))
      fail(t.where(r), "s must increase strictly from row to row (the file is unsorted or has a repeated s)");
    out.s.push_back(s);
  }
  return out;
}

FeatureTable read_features(const std::string& path) {
  return features_from_csv(io::parse_csv(io::read_text(path), io::display_name(path)));
}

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
