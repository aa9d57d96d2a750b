// Running sum with Neumaier compensation: value() is the exact sum rounded about once.
#pragma once

#include <cmath>

namespace splinepace::detail {

struct CompensatedSum {
  double sum = 0.0, carry = 0.0;
  void add(double x) {
    const double next = sum + x;
    carry += std::fabs(sum) >= std::fabs(x) ? (sum - next) + x : (x - next) + sum;
    sum = next;
  }
  double value() const { return sum + carry; }
};

}  // namespace splinepace::detail
