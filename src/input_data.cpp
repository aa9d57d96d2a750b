#include "splinepace/input_data.hpp"

#include <algorithm>

namespace splinepace {

std::string PointData::where(std::size_t i) const {
  if (lines.empty()) return source;
  const std::size_t line = lines[std::min(i, lines.size() - 1)];
  return line == 0 ? source : source + ":" + std::to_string(line);
}

std::string NumberColumn::where(std::size_t i) const {
  if (lines.empty()) return source + "[" + std::to_string(i) + "]";
  return source + ":" + std::to_string(lines[std::min(i, lines.size() - 1)]);
}

void FeatureTable::at(double q, std::span<double> out) const {
  const std::size_t n = s.size();
  const std::size_t hi = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), q) - s.begin());
  for (std::size_t f = 0; f < names.size(); ++f) {
    const std::vector<double>& v = values[f];
    if (hi == 0) {
      out[f] = v.front();
    } else if (hi == n) {
      out[f] = v.back();
    } else {
      const double w = (q - s[hi - 1]) / (s[hi] - s[hi - 1]);
      out[f] = v[hi - 1] + w * (v[hi] - v[hi - 1]);
    }
  }
}

}  // namespace splinepace
