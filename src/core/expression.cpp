#include "core/expression.hpp"

#include "core/errors.hpp"

#include <muParser.h>

#include <cctype>
#include <cmath>

namespace kerf {

namespace {

void skip_space(const std::string& s, size_t& i) {
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
}

bool starts_word(const std::string& s, size_t i, const char* w) {
  size_t n = std::char_traits<char>::length(w);
  if (s.compare(i, n, w) != 0) return false;
  return i + n >= s.size() || !(std::isalnum(static_cast<unsigned char>(s[i + n])) || s[i + n] == '_');
}

// Returns the text between the bracket at s[i] and its match; i ends past the closing bracket.
std::string take_balanced(const std::string& s, size_t& i, char open, char close) {
  if (i >= s.size() || s[i] != open) throw std::runtime_error(std::string("expected '") + open + "'");
  int depth = 0;
  size_t start = i + 1;
  for (; i < s.size(); ++i) {
    if (s[i] == open) ++depth;
    else if (s[i] == close && --depth == 0) {
      std::string inner = s.substr(start, i - start);
      ++i;
      return inner;
    }
  }
  throw std::runtime_error(std::string("unbalanced '") + open + "'");
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string translate_statement(const std::string& s);

// if(c){A} [else if(c2){B}]* [else{C}]  ->  (c) ? (A) : (...)
std::string translate_if(const std::string& s, size_t& i) {
  i += 2;
  skip_space(s, i);
  std::string cond = take_balanced(s, i, '(', ')');
  skip_space(s, i);
  std::string then_part = translate_statement(take_balanced(s, i, '{', '}'));
  skip_space(s, i);
  std::string else_part = "0";
  if (starts_word(s, i, "else")) {
    i += 4;
    skip_space(s, i);
    if (starts_word(s, i, "if")) else_part = translate_if(s, i);
    else else_part = translate_statement(take_balanced(s, i, '{', '}'));
  }
  return "((" + trim(cond) + ") ? (" + then_part + ") : (" + else_part + "))";
}

// A statement is an if-chain, `value = expr;`, or a bare expression.
std::string translate_statement(const std::string& text) {
  std::string s = trim(text);
  size_t i = 0;
  if (starts_word(s, 0, "if")) {
    std::string out = translate_if(s, i);
    skip_space(s, i);
    if (i < s.size()) throw std::runtime_error("unexpected text after if/else: '" + s.substr(i) + "'");
    return out;
  }
  if (starts_word(s, 0, "value")) {
    size_t j = 5;
    skip_space(s, j);
    if (j < s.size() && s[j] == '=' && (j + 1 >= s.size() || s[j + 1] != '=')) s = s.substr(j + 1);
  }
  s = trim(s);
  while (!s.empty() && s.back() == ';') s = trim(s.substr(0, s.size() - 1));
  if (s.empty()) throw std::runtime_error("empty expression");
  return s;
}

double fn_pow(double a, double b) { return std::pow(a, b); }
double fn_fabs(double a) { return std::fabs(a); }
double fn_floor(double a) { return std::floor(a); }
double fn_ceil(double a) { return std::ceil(a); }
double fn_fmod(double a, double b) { return std::fmod(a, b); }
double fn_atan2(double a, double b) { return std::atan2(a, b); }
double fn_heaviside(double a) { return a >= 0 ? 1.0 : 0.0; }

}  // namespace

std::string translate_peridigm_expression(const std::string& text) { return translate_statement(text); }

Expression::Expression(const std::string& text, const std::vector<std::string>& variables,
                       const std::string& deck_path)
    : text_(text), vars_(new double[variables.size() + 1]()), nvars_(variables.size()),
      parser_(std::make_unique<mu::Parser>()) {
  std::string translated;
  try {
    translated = translate_peridigm_expression(text);
  } catch (const std::exception& e) {
    throw DeckError(deck_path, "cannot read expression '" + text + "': " + e.what());
  }
  try {
    for (size_t k = 0; k < nvars_; ++k) parser_->DefineVar(variables[k], &vars_[k]);
    parser_->DefineConst("M_PI", M_PI);
    parser_->DefineFun("pow", fn_pow);
    parser_->DefineFun("fabs", fn_fabs);
    parser_->DefineFun("floor", fn_floor);
    parser_->DefineFun("ceil", fn_ceil);
    parser_->DefineFun("fmod", fn_fmod);
    parser_->DefineFun("atan2", fn_atan2);
    parser_->DefineFun("heaviside", fn_heaviside);
    parser_->SetExpr(translated);
    // Compile now so that a bad expression is a deck error, not a failure mid-run, and learn
    // whether any variable is used.
    parser_->Eval();
    constant_ = parser_->GetUsedVar().empty();
  } catch (const mu::Parser::exception_type& e) {
    std::string vars;
    for (const auto& v : variables) vars += (vars.empty() ? "" : ", ") + v;
    throw DeckError(deck_path, "cannot read expression '" + text + "': " + e.GetMsg() +
                                   " (variables available: " + vars + ")");
  }
}

Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

double Expression::eval(const double* values) const {
  for (size_t k = 0; k < nvars_; ++k) vars_[k] = values[k];
  return parser_->Eval();
}

}  // namespace kerf
