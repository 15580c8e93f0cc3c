#include "expression.hpp"

#include <cctype>
#include <cstdlib>
#include <cmath>
#include <stdexcept>

namespace quicksand::cli::study {

namespace {
// The expression as a message shows it: at most 80 characters, control characters as '?'.
std::string shown(const std::string& text) {
  std::string out = text.substr(0, 80);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return text.size() > 80 ? out + "..." : out;
}

// Recursive descent: sum := product (('+'|'-') product)*; product := unary (('*'|'/') unary)*;
// unary := '-' unary | atom; atom := number | name | name '(' sum ')' | '(' sum ')'.
class Parser {
 public:
  Parser(const std::string& text, const Scope& scope) : text_(text), scope_(scope) {}

  double parse() {
    const double v = sum();
    skip();
    if (at_ < text_.size()) fail("unexpected '" + shown(std::string(1, text_[at_])) + "'");
    if (!std::isfinite(v)) fail("its value is not a finite number");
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
    throw std::invalid_argument("in the expression \"" + shown(text_) + "\": " + what);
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
  // Counts the nesting of parentheses, function calls and unary minus, so a hostile expression
  // is refused before the recursion overflows the stack.
  struct Deeper {
    Parser& p;
    explicit Deeper(Parser& parser) : p(parser) {
      if (++p.depth_ > most_depth)
        p.fail("parentheses, function calls and signs are nested more than " + std::to_string(most_depth) + " deep");
    }
    ~Deeper() { --p.depth_; }
    Deeper(const Deeper&) = delete;
    Deeper& operator=(const Deeper&) = delete;
  };
  double unary() {
    if (!take('-')) return atom();
    const Deeper deeper(*this);
    return -unary();
  }
  double atom() {
    skip();
    if (take('(')) {
      const Deeper deeper(*this);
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
    if (name.empty()) fail(at_ < text_.size() ? "unexpected '" + shown(std::string(1, text_[at_])) + "'" : "it ends too early");
    if (take('(')) {
      const Deeper deeper(*this);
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
  std::size_t depth_ = 0;
  static constexpr std::size_t most_depth = 100;
};
}  // namespace

double evaluate(const std::string& expression, const Scope& scope) { return Parser(expression, scope).parse(); }

}  // namespace quicksand::cli::study
