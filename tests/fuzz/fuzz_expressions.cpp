// Expressions and easing functions: parse anything, evaluate what parses.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "splinepace/easing.hpp"
#include "splinepace/error.hpp"
#include "splinepace/expr/expression.hpp"

FUZZ_TARGET(expressions) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using splinepace::Error;
  try {
    const splinepace::expr::Expression e(text, {"s", "K", "i"}, "fuzz");
    const double v[3] = {0.5, 0.01, 3};
    (void)e(v);  // any double, NaN included, is a value; the rules check it
  } catch (const Error&) {
  }
  try {
    const splinepace::Easing e = splinepace::Easing::parse(text);
    for (double th : {0.0, 0.1, 0.5, 0.999, 1.0}) {
      const double y = e(th);
      fuzz::require(std::isfinite(y), "easing output not finite");
      try {
        fuzz::require(std::isfinite(e.slope(th)), "easing slope not finite");
      } catch (const Error&) {  // a vertical tangent
      }
    }
  } catch (const Error&) {
  }
  return 0;
}
