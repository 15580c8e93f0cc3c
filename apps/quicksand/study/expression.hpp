#pragma once
#include <functional>
#include <map>
#include <string>

namespace quicksand::cli::study {

/// Variables and one-argument functions an expression may use.
struct Scope {
  std::map<std::string, double> numbers;
  std::map<std::string, std::function<double(double)>> functions;
};

/// Evaluates an arithmetic expression: numbers, variables, f(expr) calls, + - * / and
/// parentheses, e.g. "0.9 * tau_ss(20000)". Throws std::invalid_argument naming the problem.
double evaluate(const std::string& expression, const Scope& scope);

}  // namespace quicksand::cli::study
