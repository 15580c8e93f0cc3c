#pragma once
#include <filesystem>
#include <istream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace quicksand::cli::study {

/// How a declared summary column turns a case's time series into one number.
enum class Reduce {
  final,      ///< the value of the last row
  mean,       ///< the time-weighted (trapezoidal) mean over the window's rows
  min,        ///< the smallest value over the window's rows
  max,        ///< the largest value over the window's rows
  first_time  ///< the time of the first row in the window where the condition holds, s
};

/// A summary column declared in a stage's "summary" (schemas/study.schema.json): a number per
/// case read from a file of its output folder, a CSV column reduced or a JSON file's pointer.
struct SummaryColumn {
  std::string name;         ///< its header in summary.csv and summary.md
  std::string units;        ///< shown beside the name in summary.md ("J"); may be empty
  std::string description;  ///< listed under summary.md's table; may be empty
  std::string file;         ///< relative to the case's output folder
  std::string column;       ///< the CSV column reduced; empty when `pointer` is set
  std::string pointer;      ///< a JSON pointer into `file`; empty for a CSV column
  std::string time_column;  ///< the CSV's time column; empty: time_s, else the file's first column
  Reduce reduce = Reduce::final;
  double from = -std::numeric_limits<double>::infinity();  ///< window start (time column), s
  double to = std::numeric_limits<double>::infinity();     ///< window end (time column), s
  std::optional<double> below;  ///< first_time: the first row whose value is < below
  std::optional<double> above;  ///< first_time: the first row whose value is > above
};

/// A CSV column over time: the time column's values and the column's, row by row.
struct Series {
  std::vector<double> time, value;
};

/// A computed cell: the number, or NaN with `missing` saying why there is none.
struct ColumnValue {
  double value = std::numeric_limits<double>::quiet_NaN();
  std::string missing;
};

/// The declaration at a stage's /summary/<i> (already checked by the schema) as a column.
/// Throws std::invalid_argument naming the key when its keys do not fit together (a pointer
/// with a reduction's keys, first_time without exactly one of below/above, a window with final,
/// from > to).
SummaryColumn summary_column(const nlohmann::json& declaration);

/// Reduces `s` as `c` says: the last row's value (final); over the rows with from <= t <= to, the
/// mean, min or max, or the time of the first row where the value is below/above the threshold
/// (first_time). NaN when no row qualifies.
double reduce_series(const Series& s, const SummaryColumn& c);

/// The number at JSON pointer `pointer` in `doc`; nullopt when absent, not a number or when
/// the pointer is malformed.
std::optional<double> number_at(const nlohmann::json& doc, const std::string& pointer);

/// Reads `c`'s time and value columns from CSV text (a header line, then rows; a row cut short
/// or with a cell that is not a number is skipped). Sets `missing` (and returns no rows) when
/// a column is absent.
Series read_series(std::istream& csv, const SummaryColumn& c, std::string& missing);

/// `c` for the case whose output folder is `folder`; a missing file, column, row or pointer
/// gives NaN and a reason, never an exception.
ColumnValue evaluate_column(const SummaryColumn& c, const std::filesystem::path& folder);

}  // namespace quicksand::cli::study
