#include "summary_table.hpp"

#include <algorithm>

namespace quicksand::cli::study {

std::size_t SummaryTable::add_column(const std::string& csv_name, const std::string& markdown_name,
                                     bool always) {
  Column c{csv_name, markdown_name, always, std::vector<std::string>(rows_),
           std::vector<std::string>(rows_)};
  columns_.push_back(std::move(c));
  return columns_.size() - 1;
}

std::size_t SummaryTable::find(const std::string& csv_name) const {
  const auto it = std::find_if(columns_.begin(), columns_.end(),
                               [&](const Column& c) { return c.csv_name == csv_name; });
  return static_cast<std::size_t>(it - columns_.begin());
}

void SummaryTable::add_row() {
  ++rows_;
  for (auto& c : columns_) c.csv.emplace_back(), c.markdown.emplace_back();
}

void SummaryTable::set(std::size_t column, const std::string& csv, const std::string& markdown) {
  if (rows_ == 0 || column >= columns_.size()) return;
  columns_[column].csv.back() = csv;
  columns_[column].markdown.back() = markdown;
}

bool SummaryTable::printed(const Column& c) const {
  return c.always || std::any_of(c.markdown.begin(), c.markdown.end(),
                                 [](const std::string& s) { return !s.empty(); });
}

void SummaryTable::write_csv(std::ostream& out) const {
  for (std::size_t k = 0; k < columns_.size(); ++k) out << (k ? "," : "") << columns_[k].csv_name;
  out << "\n";
  for (std::size_t r = 0; r < rows_; ++r) {
    for (std::size_t k = 0; k < columns_.size(); ++k) out << (k ? "," : "") << columns_[k].csv[r];
    out << "\n";
  }
}

void SummaryTable::write_markdown(std::ostream& out) const {
  std::string head = "|", rule = "|";
  for (const auto& c : columns_)
    if (printed(c)) head += " " + c.markdown_name + " |", rule += "---|";
  out << head << "\n" << rule << "\n";
  for (std::size_t r = 0; r < rows_; ++r) {
    std::string line = "|";
    for (const auto& c : columns_)
      if (printed(c)) line += " " + c.markdown[r] + " |";
    out << line << "\n";
  }
}

}  // namespace quicksand::cli::study
