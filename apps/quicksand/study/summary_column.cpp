#include "summary_column.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace quicksand::cli::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr double none = std::numeric_limits<double>::quiet_NaN();

Reduce reduce_named(const std::string& name) {
  if (name == "final") return Reduce::final;
  if (name == "mean") return Reduce::mean;
  if (name == "min") return Reduce::min;
  if (name == "max") return Reduce::max;
  if (name == "first_time") return Reduce::first_time;
  throw std::invalid_argument("reduce: unknown reduction '" + name + "'");
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

std::optional<double> number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  while (*end == ' ' || *end == '\r') ++end;
  return *end == '\0' ? std::optional<double>(x) : std::nullopt;
}

// The time-weighted (trapezoidal) mean of the rows in the window; a single row's value.
double window_mean(const Series& s, double from, double to) {
  double area = 0, first = none, last = none, previous_t = none, previous_v = none, sum = 0;
  std::size_t rows = 0;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] < from || s.time[i] > to) continue;
    if (rows > 0) area += 0.5 * (s.value[i] + previous_v) * (s.time[i] - previous_t);
    if (rows == 0) first = s.time[i];
    last = previous_t = s.time[i], previous_v = s.value[i], sum += s.value[i], ++rows;
  }
  if (rows == 0) return none;
  return last > first ? area / (last - first) : sum / static_cast<double>(rows);
}

double window_extreme(const Series& s, double from, double to, bool largest) {
  double out = none;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] < from || s.time[i] > to) continue;
    if (std::isnan(out) || (largest ? s.value[i] > out : s.value[i] < out)) out = s.value[i];
  }
  return out;
}

std::string window_text(const SummaryColumn& c) {
  if (std::isinf(c.from) && std::isinf(c.to)) return "";
  return fmt::format(" in [{:g}, {:g}] s", c.from, c.to);
}

ColumnValue from_json_file(const SummaryColumn& c, const fs::path& path) {
  std::ifstream in(path);
  const json doc = json::parse(in, nullptr, false);
  if (doc.is_discarded()) return {none, fmt::format("{} is not valid JSON", c.file)};
  if (const auto x = number_at(doc, c.pointer)) return {*x, ""};
  return {none, fmt::format("no number at {} in {}", c.pointer, c.file)};
}

ColumnValue from_csv_file(const SummaryColumn& c, const fs::path& path) {
  std::ifstream in(path);
  std::string missing;
  const Series s = read_series(in, c, missing);
  if (!missing.empty()) return {none, missing};
  if (s.time.empty()) return {none, fmt::format("no rows in {}", c.file)};
  const double x = reduce_series(s, c);
  if (!std::isnan(x)) return {x, ""};
  if (c.reduce == Reduce::first_time)
    return {none, fmt::format("{} never {} {:g} in {}{}", c.column, c.below ? "below" : "above",
                              c.below ? *c.below : *c.above, c.file, window_text(c))};
  return {none, fmt::format("no row of {}{}", c.file, window_text(c))};
}
}  // namespace

SummaryColumn summary_column(const json& d) {
  SummaryColumn c;
  c.name = d.at("name").get<std::string>();
  c.units = d.value("units", "");
  c.description = d.value("description", "");
  c.file = d.at("file").get<std::string>();
  c.column = d.value("column", "");
  c.pointer = d.value("pointer", "");
  c.time_column = d.value("time_column", "");
  c.reduce = reduce_named(d.value("reduce", "final"));
  if (d.contains("from")) c.from = d["from"].get<double>();
  if (d.contains("to")) c.to = d["to"].get<double>();
  if (d.contains("below")) c.below = d["below"].get<double>();
  if (d.contains("above")) c.above = d["above"].get<double>();
  if (c.column.empty() == c.pointer.empty())
    throw std::invalid_argument("column/pointer: exactly one of them");
  const bool windowed = c.reduce != Reduce::final;
  if (!c.pointer.empty())
    for (const char* key : {"reduce", "from", "to", "below", "above", "time_column"})
      if (d.contains(key) && !(std::string(key) == "reduce" && c.reduce == Reduce::final))
        throw std::invalid_argument(
            fmt::format("{}: a JSON pointer's value is taken as it is (no {})", key, key));
  if ((d.contains("from") || d.contains("to")) && !windowed)
    throw std::invalid_argument(d.contains("from")
                                    ? "from: a window needs reduce mean, min, max or first_time"
                                    : "to: a window needs reduce mean, min, max or first_time");
  if (c.from > c.to)
    throw std::invalid_argument("to: the window ends before it starts (from > to)");
  const bool conditioned = c.below.has_value() || c.above.has_value();
  if (c.reduce == Reduce::first_time && (c.below.has_value() == c.above.has_value()))
    throw std::invalid_argument("reduce: first_time needs exactly one of below and above");
  if (conditioned && c.reduce != Reduce::first_time)
    throw std::invalid_argument(c.below ? "below: a condition needs reduce first_time"
                                        : "above: a condition needs reduce first_time");
  return c;
}

double reduce_series(const Series& s, const SummaryColumn& c) {
  switch (c.reduce) {
    case Reduce::final:
      return s.value.empty() ? none : s.value.back();
    case Reduce::mean:
      return window_mean(s, c.from, c.to);
    case Reduce::min:
      return window_extreme(s, c.from, c.to, false);
    case Reduce::max:
      return window_extreme(s, c.from, c.to, true);
    case Reduce::first_time:
      for (std::size_t i = 0; i < s.value.size(); ++i) {
        const bool in_window = s.time[i] >= c.from && s.time[i] <= c.to;
        const bool holds = (c.below && s.value[i] < *c.below) || (c.above && s.value[i] > *c.above);
        if (in_window && holds) return s.time[i];
      }
      return none;
  }
  return none;
}

std::optional<double> number_at(const json& doc, const std::string& pointer) {
  try {
    const json::json_pointer at(pointer);
    if (!doc.contains(at)) return std::nullopt;
    const json& v = doc.at(at);
    if (v.is_number()) return v.get<double>();
  } catch (const json::exception&) {
  }
  return std::nullopt;
}

Series read_series(std::istream& csv, const SummaryColumn& c, std::string& missing) {
  std::string line;
  std::getline(csv, line);
  const auto header = cells(line);
  auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  std::size_t t = index(c.time_column.empty() ? "time_s" : c.time_column);
  if (t == header.size() && c.time_column.empty() && !header.empty())
    t = 0;  // no time_s: the first column
  const std::size_t v = index(c.column);
  Series s;
  if (t == header.size())
    missing = fmt::format("no time column '{}' in {}", c.time_column, c.file);
  else if (v == header.size())
    missing = fmt::format("no column '{}' in {}", c.column, c.file);
  if (!missing.empty()) return s;
  while (std::getline(csv, line)) {
    const auto row = cells(line);
    if (row.size() <= std::max(t, v)) continue;
    const auto time = number(row[t]), value = number(row[v]);
    if (!time || !value) continue;
    s.time.push_back(*time), s.value.push_back(*value);
  }
  return s;
}

ColumnValue evaluate_column(const SummaryColumn& c, const fs::path& folder) {
  const fs::path path = folder / c.file;
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return {none, fmt::format("no file {}", c.file)};
  return c.pointer.empty() ? from_csv_file(c, path) : from_json_file(c, path);
}

}  // namespace quicksand::cli::study
