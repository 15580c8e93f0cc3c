#pragma once
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace quicksand::cli::study {

/// The study summary's table: named columns of text cells, one row per case. Written as CSV with
/// every column (a stable header for scripts) and as Markdown with only the columns that some
/// row fills (and those marked always).
class SummaryTable {
 public:
  /// Adds a column with its CSV and Markdown headers; returns its index. `always`: printed in
  /// Markdown even when every cell is empty.
  std::size_t add_column(const std::string& csv_name, const std::string& markdown_name,
                         bool always = false);
  /// The index of the column whose CSV header is `csv_name`, or columns() when there is none.
  std::size_t find(const std::string& csv_name) const;
  /// The number of columns.
  std::size_t columns() const { return columns_.size(); }
  /// Starts a row with every cell empty.
  void add_row();
  /// Sets a cell of the last row: its CSV text and its Markdown text.
  void set(std::size_t column, const std::string& csv, const std::string& markdown);
  /// Whether write_markdown prints the column: marked always, or some row fills it.
  bool printed(std::size_t column) const { return printed(columns_.at(column)); }
  /// Writes the header and the rows as CSV, every column.
  void write_csv(std::ostream& out) const;
  /// Writes a Markdown table of the columns that some row fills.
  void write_markdown(std::ostream& out) const;

 private:
  struct Column {
    std::string csv_name, markdown_name;
    bool always = false;
    std::vector<std::string> csv, markdown;  // one cell per row
  };
  bool printed(const Column& c) const;
  std::vector<Column> columns_;
  std::size_t rows_ = 0;
};

}  // namespace quicksand::cli::study
