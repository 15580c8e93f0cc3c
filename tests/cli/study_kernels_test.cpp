// The study's stateless parts: the expression evaluator and the Mohr-Coulomb fit.
#include <gtest/gtest.h>

#include <stdexcept>

#include "study/expression.hpp"
#include "study/mohr_coulomb.hpp"

namespace quicksand::cli::study {
namespace {

TEST(StudyExpression, ArithmeticVariablesAndFunctions) {
  Scope s;
  s.numbers["ratio"] = 0.9;
  s.functions["tau_ss"] = [](double x) { return 100 + 0.4 * x; };
  EXPECT_DOUBLE_EQ(evaluate("0.9 * tau_ss(20000)", s), 0.9 * 8100);
  EXPECT_DOUBLE_EQ(evaluate(" ratio*(2 + 3) - -1 / 4", s), 0.9 * 5 + 0.25);
  EXPECT_DOUBLE_EQ(evaluate("1e3", s), 1000);
  EXPECT_THROW(evaluate("ratio * mu", s), std::invalid_argument);       // unknown variable
  EXPECT_THROW(evaluate("fit(3)", s), std::invalid_argument);           // unknown function
  EXPECT_THROW(evaluate("(1 + 2", s), std::invalid_argument);           // unbalanced
}

// The message evaluate() throws for `expression` ("" when it evaluates).
std::string refusal(const std::string& expression) {
  try {
    evaluate(expression, Scope{});
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(StudyExpression, NestingIsLimitedBeforeTheStackOverflows) {
  // 1e5 nested parentheses overflowed the recursive-descent parser's stack (SIGSEGV). A level
  // is a '(', a function call or a '-': 100 of them are allowed, the 101st is refused.
  EXPECT_DOUBLE_EQ(evaluate(std::string(100, '(') + "2" + std::string(100, ')'), Scope{}), 2);
  EXPECT_DOUBLE_EQ(evaluate(std::string(100, '-') + "2", Scope{}), 2);
  EXPECT_NE(refusal(std::string(101, '(') + "2" + std::string(101, ')')), "");
  const std::string deep = std::string(100000, '(') + "1" + std::string(100000, ')');
  EXPECT_NE(refusal(deep).find(": parentheses, function calls and signs are nested more than 100 deep"), std::string::npos);
  EXPECT_NE(refusal(std::string(100000, '-') + "1").find("nested more than 100 deep"), std::string::npos);
  // The expression is shown cut to 80 characters.
  const std::string shown = "in the expression \"" + std::string(80, '(') + "...\": parentheses, ";
  EXPECT_EQ(refusal(deep).substr(0, shown.size()), shown);
}

TEST(StudyExpression, NonFiniteValuesAreRefused) {
  // A value of inf or NaN would be written into the case as null.
  EXPECT_EQ(refusal("1e400"), "in the expression \"1e400\": its value is not a finite number");
  EXPECT_EQ(refusal("1 / 0"), "in the expression \"1 / 0\": its value is not a finite number");
}

TEST(MohrCoulombFit, ExactLineAndAResidual) {
  // tau = 150 + 0.45 sigma through four normal stresses: recovered exactly.
  const std::vector<double> sigma = {10000, 20000, 30000, 40000};
  std::vector<double> tau;
  for (const double s : sigma) tau.push_back(150 + 0.45 * s);
  const MohrCoulomb fit = fit_mohr_coulomb(sigma, tau);
  EXPECT_NEAR(fit.cohesion, 150, 1e-8);
  EXPECT_NEAR(fit.friction, 0.45, 1e-12);
  EXPECT_NEAR(fit.r2, 1.0, 1e-12);
  // +100, -100, +100, -100 Pa on top: their own slope is sum (x - 25 kPa) r / sum (x - 25 kPa)^2
  // = (-1500 + 500 + 500 - 1500) / 500 = -4 Pa per kPa, so mu = 0.45 - 0.004, and the intercept
  // moves by +0.004 x 25 kPa = +100 Pa.
  tau = {4650 + 100, 9150 - 100, 13650 + 100, 18150 - 100};
  const MohrCoulomb noisy = fit_mohr_coulomb(sigma, tau);
  EXPECT_NEAR(noisy.friction, 0.45 - 0.004, 1e-12);
  EXPECT_NEAR(noisy.cohesion, 150 + 100, 1e-8);
  EXPECT_LT(noisy.r2, 1.0);
  EXPECT_GT(noisy.r2, 0.999);
  EXPECT_THROW(fit_mohr_coulomb({20000, 20000}, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace quicksand::cli::study
