#pragma once
// Expressions in decks (boundary-condition values, horizons, influence functions), compiled once
// with muparser and evaluated many times. Peridigm's C-like syntax
//   if(x < 0.0){value = 1.0;} else{value = 2.0;}
// is translated to muparser's ternary form first.
#include <memory>
#include <string>
#include <vector>

namespace mu {
class Parser;
}

namespace kerf {

class Expression {
 public:
  // `variables`: the names the expression may use, in the order eval() takes their values.
  Expression(const std::string& text, const std::vector<std::string>& variables, const std::string& deck_path);
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  ~Expression();

  double eval(const double* values) const;
  double operator()(double a) const { return eval(&a); }
  double operator()(double a, double b) const {
    double v[2] = {a, b};
    return eval(v);
  }
  double operator()(double x, double y, double z, double t) const {
    double v[4] = {x, y, z, t};
    return eval(v);
  }
  // True when the value does not depend on any variable (lets callers evaluate once).
  bool is_constant() const { return constant_; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::unique_ptr<double[]> vars_;
  size_t nvars_ = 0;
  std::unique_ptr<mu::Parser> parser_;
  bool constant_ = false;
};

// Peridigm/RTCompiler syntax -> muparser syntax. Exposed for tests.
std::string translate_peridigm_expression(const std::string& text);

}  // namespace kerf
