// Expressions (Peridigm syntax -> muparser) and influence functions.
#include "core/errors.hpp"
#include "core/expression.hpp"
#include "core/influence_function.hpp"

#include <gtest/gtest.h>

#include <cmath>

using kerf::Expression;

namespace {
const std::vector<std::string> kXYZT = {"x", "y", "z", "t"};
}

TEST(Expression, TranslatesPeridigmSyntax) {
  using kerf::translate_peridigm_expression;
  EXPECT_EQ(translate_peridigm_expression("1.0"), "1.0");
  EXPECT_EQ(translate_peridigm_expression("  value = 2*x;  "), "2*x");
  EXPECT_EQ(translate_peridigm_expression("if(x < 0.0){value = 1.0;} else{value = 2.0;}"),
            "((x < 0.0) ? (1.0) : (2.0))");
  EXPECT_EQ(translate_peridigm_expression("if(x<0){value=1;} else if(x<1){value=2;} else{value=3;}"),
            "((x<0) ? (1) : (((x<1) ? (2) : (3))))");
  // `value == 1` is a comparison, not an assignment.
  EXPECT_EQ(translate_peridigm_expression("value == 1"), "value == 1");
}

TEST(Expression, Constants) {
  Expression one("1.0", kXYZT, "P");
  EXPECT_TRUE(one.is_constant());
  EXPECT_EQ(one(7, 8, 9, 10), 1.0);
  Expression c("2*M_PI", kXYZT, "P");
  EXPECT_TRUE(c.is_constant());
  EXPECT_DOUBLE_EQ(c(0, 0, 0, 0), 2 * M_PI);
}

TEST(Expression, LinearInTime) {
  Expression e("-0.001*t", kXYZT, "BC/Value");
  EXPECT_FALSE(e.is_constant());
  EXPECT_DOUBLE_EQ(e(1, 2, 3, 0.5), -0.0005);
  EXPECT_DOUBLE_EQ(e(1, 2, 3, -2.0), 0.002);
  EXPECT_EQ(e(0, 0, 0, 0), 0.0);
}

TEST(Expression, IfElse) {
  Expression e("if(x < 0.0){value = 1.0;} else{value = 2.0;}", kXYZT, "P");
  EXPECT_FALSE(e.is_constant());
  EXPECT_EQ(e(-1, 0, 0, 0), 1.0);
  EXPECT_EQ(e(1, 0, 0, 0), 2.0);
  EXPECT_EQ(e(0, 0, 0, 0), 2.0);  // x < 0 is false at 0
}

TEST(Expression, NestedElseIf) {
  Expression e("if(x < 0.0){value = 1.0;} else if(x < 1.0){value = 2.0*y;} else{value = t;}", kXYZT, "P");
  EXPECT_EQ(e(-0.5, 3, 0, 9), 1.0);
  EXPECT_EQ(e(0.5, 3, 0, 9), 6.0);
  EXPECT_EQ(e(1.5, 3, 0, 9), 9.0);
  // An if without else is 0 where the condition is false.
  Expression f("if(z > 1){value = 5;}", kXYZT, "P");
  EXPECT_EQ(f(0, 0, 2, 0), 5.0);
  EXPECT_EQ(f(0, 0, 0, 0), 0.0);
}

TEST(Expression, ValueAssignmentAndFunctions) {
  Expression e("value = 2*x;", kXYZT, "P");
  EXPECT_EQ(e(3.5, 0, 0, 0), 7.0);
  Expression p("pow(x, 3) + fabs(y) + sqrt(z)", kXYZT, "P");
  EXPECT_DOUBLE_EQ(p(2.0, -1.5, 16.0, 0), 8.0 + 1.5 + 4.0);
  Expression q("fmod(x, 3) + floor(y) + ceil(z) + heaviside(t)", kXYZT, "P");
  EXPECT_DOUBLE_EQ(q(7.0, 2.7, 2.1, -1.0), 1.0 + 2.0 + 3.0 + 0.0);
  EXPECT_DOUBLE_EQ(q(7.0, 2.7, 2.1, 0.0), 1.0 + 2.0 + 3.0 + 1.0);
  Expression a("atan2(y, x)", kXYZT, "P");
  EXPECT_DOUBLE_EQ(a(-1.0, 1.0, 0, 0), 3 * M_PI / 4);
  Expression logic("(x > 0 && y > 0) || t > 5", kXYZT, "P");
  EXPECT_EQ(logic(1, 1, 0, 0), 1.0);
  EXPECT_EQ(logic(1, -1, 0, 0), 0.0);
  EXPECT_EQ(logic(1, -1, 0, 6), 1.0);
}

TEST(Expression, VariablesInDeclaredOrder) {
  Expression e("a - 10*b", {"a", "b"}, "P");
  EXPECT_EQ(e(5.0, 1.0), -5.0);
  const double v[2] = {1.0, 5.0};
  EXPECT_EQ(e.eval(v), -49.0);
}

TEST(Expression, MovedExpressionStillEvaluates) {
  Expression e("x + t", kXYZT, "P");
  Expression moved(std::move(e));
  EXPECT_EQ(moved(1, 0, 0, 2), 3.0);
  Expression other("0", kXYZT, "P");
  other = std::move(moved);
  EXPECT_EQ(other(4, 0, 0, 2), 6.0);
}

TEST(Expression, SyntaxErrorIsDeckErrorWithPath) {
  for (const char* bad : {"2*x +", "if(x < 0){value = 1;", "foo(x)", "x +* 2", "", "w + 1",
                          "if(x<0){value=1;} junk"}) {
    try {
      Expression e(bad, kXYZT, "Boundary Conditions/Left/Value");
      ADD_FAILURE() << "no error for '" << bad << "'";
    } catch (const kerf::DeckError& err) {
      EXPECT_EQ(err.path(), "Boundary Conditions/Left/Value") << bad;
      const std::string msg = err.what();
      EXPECT_EQ(msg.rfind("Boundary Conditions/Left/Value: cannot read expression", 0), 0u) << msg;
    }
  }
}

TEST(InfluenceFunction, BuiltIns) {
  kerf::InfluenceFunction one("One", "D/IF");
  EXPECT_EQ(one.kind(), kerf::InfluenceFunction::Kind::One);
  EXPECT_EQ(one(0.7, 1.0), 1.0);
  EXPECT_EQ(kerf::InfluenceFunction()(0.3, 1.0), 1.0);

  kerf::InfluenceFunction pd("Parabolic Decay", "D/IF");
  EXPECT_EQ(pd.kind(), kerf::InfluenceFunction::Kind::ParabolicDecay);
  EXPECT_EQ(pd(0.25, 1.0), 1.0);
  EXPECT_EQ(pd(0.49, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pd(0.5, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(pd(0.75, 1.0), -4.0 * 0.5625 + 3.0);  // 0.75
  EXPECT_DOUBLE_EQ(pd(1.5, 2.0), 0.75);                  // depends on zeta / horizon only
  EXPECT_DOUBLE_EQ(pd(1.0, 1.0), 0.0);

  kerf::InfluenceFunction g("Gaussian", "D/IF");
  EXPECT_EQ(g.kind(), kerf::InfluenceFunction::Kind::Gaussian);
  EXPECT_DOUBLE_EQ(g(0.5, 1.0), std::exp(-0.25));
  EXPECT_DOUBLE_EQ(g(0.3, 0.2), std::exp(-0.09 / 0.04));
  EXPECT_EQ(g(0.0, 1.0), 1.0);
}

TEST(InfluenceFunction, Expression) {
  kerf::InfluenceFunction w("1.0/zeta", "D/IF");
  EXPECT_EQ(w.kind(), kerf::InfluenceFunction::Kind::Expression);
  EXPECT_DOUBLE_EQ(w(0.25, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(w(2.0, 1.0), 0.5);
  kerf::InfluenceFunction v("1.0 - zeta/horizon", "D/IF");
  EXPECT_DOUBLE_EQ(v(0.3, 1.2), 0.75);
  // Copies share the compiled expression and still evaluate.
  kerf::InfluenceFunction copy = v;
  EXPECT_DOUBLE_EQ(copy(0.6, 1.2), 0.5);
  try {
    kerf::InfluenceFunction bad("1.0/zet", "Discretization/Influence Function");
    ADD_FAILURE() << "no error";
  } catch (const kerf::DeckError& e) {
    EXPECT_EQ(e.path(), "Discretization/Influence Function");
    EXPECT_NE(std::string(e.what()).find("zeta, horizon"), std::string::npos) << e.what();
  }
}
