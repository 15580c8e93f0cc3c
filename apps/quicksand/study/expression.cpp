#include "expression.hpp"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace quicksand::cli::study {

namespace {
// Recursive descent: sum := product (('+'|'-') product)*; product := unary (('*'|'/') unary)*;
// unary := '-' unary | atom; atom := number | name | name '(' sum ')' | '(' sum ')'.
class Parser {
 public:
  Parser(const std::string& text, const Scope& scope) : text_(text), scope_(scope) {}

  double parse() {
    const double v = sum();
    skip();
    if (at_ < text_.size()) fail("unexpected '" + std::string(1, text_[at_]) + "'");
    return v;
  }

 private:
  void skip() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  bool take(char c) {
    skip();
    if (at_ < text_.size() && text_[at_] == c) return ++at_, true;
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("in the expression \"" + text_ + "\": " + what);
  }
  double sum() {
    double v = product();
    for (;;) {
      if (take('+')) v += product();
      else if (take('-')) v -= product();
      else return v;
    }
  }
  double product() {
    double v = unary();
    for (;;) {
      if (take('*')) v *= unary();
      else if (take('/')) v /= unary();
      else return v;
    }
  }
  double unary() { return take('-') ? -unary() : atom(); }
  double atom() {
    skip();
    if (take('(')) {
      const double v = sum();
      if (!take(')')) fail("a ')' is missing");
      return v;
    }
    if (at_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[at_])) || text_[at_] == '.')) {
      char* end = nullptr;
      const double v = std::strtod(text_.c_str() + at_, &end);
      at_ = static_cast<std::size_t>(end - text_.c_str());
      return v;
    }
    std::string name;
    while (at_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[at_])) || text_[at_] == '_')) name += text_[at_++];
    if (name.empty()) fail(at_ < text_.size() ? "unexpected '" + std::string(1, text_[at_]) + "'" : "it ends too early");
    if (take('(')) {
      const auto f = scope_.functions.find(name);
      if (f == scope_.functions.end()) fail("no function '" + name + "' (known once the stage that provides it has run)");
      const double x = sum();
      if (!take(')')) fail("a ')' is missing");
      return f->second(x);
    }
    const auto v = scope_.numbers.find(name);
    if (v == scope_.numbers.end()) fail("no variable '" + name + "'");
    return v->second;
  }

  const std::string& text_;
  const Scope& scope_;
  std::size_t at_ = 0;
};
}  // namespace

double evaluate(const std::string& expression, const Scope& scope) { return Parser(expression, scope).parse(); }

}  // namespace quicksand::cli::study
