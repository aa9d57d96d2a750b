#include "splinepace/expr/expression.hpp"

#include <muParser.h>

#include <cctype>
#include <cmath>

#include "splinepace/error.hpp"

namespace splinepace::expr {
namespace {

double floor_fn(double x) { return std::floor(x); }
double ceil_fn(double x) { return std::ceil(x); }

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

std::string lower_first(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

struct Expression::Impl {
  mu::Parser parser;
  std::vector<double> values;  // the parser holds pointers into this: never resized after set-up
};

Expression::Expression(std::string text, std::vector<std::string> variables, std::string what)
    : text_(std::move(text)), what_(std::move(what)), variables_(std::move(variables)), impl_(std::make_unique<Impl>()) {
  impl_->values.assign(variables_.size(), 0.0);
  const std::string head = what_ + " '" + text_ + "': ";
  try {
    mu::Parser& p = impl_->parser;
    p.DefineConst("pi", std::acos(-1.0));
    p.DefineConst("e", std::exp(1.0));
    p.DefineFun("floor", floor_fn);
    p.DefineFun("ceil", ceil_fn);
    for (std::size_t i = 0; i < variables_.size(); ++i) {
      if (!is_identifier(variables_[i]))
        throw Error(ErrorCode::invalid_argument, head + "'" + variables_[i] + "' is not a valid variable name");
      p.DefineVar(variables_[i], &impl_->values[i]);
    }
    if (text_.find_first_not_of(" \t") == std::string::npos)
      throw Error(ErrorCode::invalid_argument, head + "the expression is empty");
    p.SetExpr(text_);
    (void)p.Eval();  // parses now, so that syntax errors surface here
  } catch (const mu::Parser::exception_type& e) {
    throw Error(ErrorCode::invalid_argument, head + lower_first(e.GetMsg()));
  }
}

Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

double Expression::operator()(std::span<const double> values) const {
  for (std::size_t i = 0; i < impl_->values.size() && i < values.size(); ++i) impl_->values[i] = values[i];
  try {
    return impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw Error(ErrorCode::computation_failed, what_ + " '" + text_ + "': " + lower_first(e.GetMsg()));
  }
}

std::string Expression::help() {
  return "constants pi, e; operators + - * / ^ (power), comparisons, ?: ; functions sin cos tan asin acos atan "
         "atan2 sinh cosh tanh exp ln log (both natural) log10 log2 sqrt abs min max floor ceil";
}

}  // namespace splinepace::expr
