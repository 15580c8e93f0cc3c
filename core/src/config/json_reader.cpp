#include "quicksand/config/json_reader.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "quicksand/config/json_pointer.hpp"
#include "quicksand/errors.hpp"

namespace quicksand {

using nlohmann::json;

namespace {

// Steps through the text for nlohmann's lexer and remembers how far it has read, so the SAX
// handler can say where a key or a bracket stands.
struct CountingIterator {
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  const char* at;
  const char** seen;
  reference operator*() const { return *at; }
  CountingIterator& operator++() {
    *seen = ++at;
    return *this;
  }
  bool operator==(const CountingIterator& o) const { return at == o.at; }
  bool operator!=(const CountingIterator& o) const { return at != o.at; }
};

// Line and column (both from 1) of the byte at `offset`.
std::string line_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return fmt::format("line {}, column {}", line, column);
}

enum class Failure { none, syntax, refused };

// Builds the document like nlohmann's own DOM parser, and refuses what that one accepts: nesting
// beyond JsonLimits::depth, a key twice in one object, a number that overflows a double.
class HardenedBuilder {
 public:
  HardenedBuilder(const std::string& text, const char* const* seen, std::string base)
      : text_(text), seen_(seen), base_(std::move(base)) {}

  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const std::string&) { return put(json(v)); }
  bool string(std::string& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t& v) { return put(json(std::move(v))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(std::string& k) {
    if (stack_.back()->contains(k)) {
      const std::string at = pointer_append(pointer_of_open(), k);
      return refuse({at, fmt::format("the key \"{}\" is given twice in this object", printable(k)),
                     {fmt::format("the second one ends at {}", where()),
                      "allowed: each key once (JSON parsers differ in which one they keep)"}});
    }
    tokens_.back() = k;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    if (e.id == 406) {  // out_of_range: "number overflow parsing '1e400'"; `position` is just past it
      failure_ = Failure::refused;
      diagnostic_ = {pointer_of_next(),
                     fmt::format("the number {} at {} is beyond the range of a double", printable(token, 40),
                                 line_column(text_, position >= token.size() ? position - token.size() : 0)),
                     {"allowed: a finite number, |x| < 1.8e308"}};
      return false;
    }
    failure_ = Failure::syntax;
    diagnostic_ = {"", fmt::format("not valid JSON at {}", line_column(text_, position > 0 ? position - 1 : 0)),
                   {printable(e.what(), 300)}};
    return false;
  }

  Failure failure() const { return failure_; }
  const Diagnostic& diagnostic() const { return diagnostic_; }
  json take() { return std::move(root_); }

 private:
  // The place of the next value: for the innermost array its next index, for an object its key.
  std::string pointer_of_next() const {
    std::string p = base_;
    for (std::size_t d = 0; d < stack_.size(); ++d)
      p = pointer_append(p, d + 1 == stack_.size() && stack_[d]->is_array() ? std::to_string(stack_[d]->size())
                                                                            : tokens_[d]);
    return p;
  }
  // The place of the innermost open array or object.
  std::string pointer_of_open() const {
    std::string p = base_;
    for (std::size_t d = 0; d + 1 < stack_.size(); ++d) p = pointer_append(p, tokens_[d]);
    return p;
  }
  std::string where() const { return line_column(text_, static_cast<std::size_t>(*seen_ - text_.data()) - 1); }

  bool refuse(Diagnostic d) {
    failure_ = Failure::refused;
    diagnostic_ = std::move(d);
    return false;
  }
  json* insert(json v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& top = *stack_.back();
    if (top.is_array()) {
      tokens_.back() = std::to_string(top.size());
      top.push_back(std::move(v));
      return &top.back();
    }
    return &(top[tokens_.back()] = std::move(v));
  }
  bool put(json v) {
    insert(std::move(v));
    return true;
  }
  bool open(json container) {
    if (stack_.size() >= JsonLimits::depth) {
      const std::string at = pointer_of_next();
      return refuse({printable(at, 400),
                     fmt::format("arrays and objects are nested more than {} deep here ({})", JsonLimits::depth, where()),
                     {fmt::format("allowed: at most {} levels (no Quicksand file needs more than 8)", JsonLimits::depth)}});
    }
    stack_.push_back(insert(std::move(container)));
    tokens_.emplace_back();
    return true;
  }
  bool close() {
    stack_.pop_back();
    tokens_.pop_back();
    return true;
  }

  const std::string& text_;
  const char* const* seen_;
  std::string base_;
  json root_;
  std::vector<json*> stack_;         // the open arrays and objects, outermost first
  std::vector<std::string> tokens_;  // per open container: the key or index being filled
  Failure failure_ = Failure::none;
  Diagnostic diagnostic_;
};

// Parses `text`; returns the builder's verdict.
Failure parse(const std::string& text, const std::string& base, json& out, Diagnostic& why) {
  const char* seen = text.data();
  HardenedBuilder builder(text, &seen, base);
  CountingIterator first{text.data(), &seen}, last{text.data() + text.size(), &seen};
  json::sax_parse(first, last, &builder, nlohmann::json::input_format_t::json, /*strict=*/true,
                  /*ignore_comments=*/true);
  if (builder.failure() == Failure::none) out = builder.take();
  why = builder.diagnostic();
  return builder.failure();
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& source, const std::string& base) {
  json out;
  Diagnostic why;
  if (parse(text, base, out, why) != Failure::none) throw ConfigError(source, {why});
  return out;
}

std::optional<json> parse_json_value(const std::string& text, const std::string& source, const std::string& base) {
  json out;
  Diagnostic why;
  switch (parse(text, base, out, why)) {
    case Failure::none: return out;
    case Failure::syntax: return std::nullopt;
    case Failure::refused: break;
  }
  throw ConfigError(source, {why});
}

json read_json_file(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw ConfigError(file.string(), {{"", fmt::format("this is a folder, not a {}", what), {}}});
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError(file.string(), {{"", fmt::format("cannot open the {}", what), {}}});
  std::string text;  // read in chunks, so /dev/zero or a huge file stops at the limit
  std::vector<char> chunk(std::size_t{1} << 16);
  while (in && text.size() <= JsonLimits::file_bytes) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (text.size() > JsonLimits::file_bytes)
    throw ConfigError(file.string(), {{"", fmt::format("the {} is longer than {} MiB", what, JsonLimits::file_bytes >> 20),
                                       {"allowed: a JSON file of at most 64 MiB (particles belong in a particle file)"}}});
  return parse_json_text(text, file.string());
}

std::string printable(std::string_view text, std::size_t most) {
  std::string out;
  for (const char c : text) {
    if (out.size() >= most) {
      out += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\u{:04x}", u);
    else
      out += c;
  }
  return out;
}

}  // namespace quicksand
