#include "study_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <tuple>
#include <utility>

#include "mohr_coulomb.hpp"
#include "summary_column.hpp"
#include "summary_table.hpp"

namespace quicksand::cli::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr double none = std::numeric_limits<double>::quiet_NaN();

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return in ? json::parse(in, nullptr, false) : json();
}

// The applied value of the first controller of `type` in a resolved case, or NaN.
double controller_value(const json& resolved, const std::string& type, const std::string& key) {
  if (!resolved.is_object()) return none;
  for (const auto& c : resolved.value("controllers", json::array()))
    if (c.value("type", "") == type && c.contains(key) && c[key].value("type", "") == "constant") return c[key]["value"].get<double>();
  return none;
}

// The sheared plate's velocity (shear.csv's plate_vx_m_s) at the first sample at or after t, and
// its largest magnitude from then on, m/s (NaN without the file or column).
std::pair<double, double> velocities_from(const fs::path& shear_csv, double t) {
  std::ifstream in(shear_csv);
  SummaryColumn plate_vx;
  plate_vx.file = shear_csv.filename().string(), plate_vx.column = "plate_vx_m_s";
  std::string missing;
  const Series s = read_series(in, plate_vx, missing);
  double first = none, peak = none;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] < t - 1e-12) continue;
    if (std::isnan(first)) first = s.value[i], peak = std::abs(s.value[i]);
    peak = std::max(peak, std::abs(s.value[i]));
  }
  return {first, peak};
}

struct Row {
  double tau = none, sigma = none, tau_ss = none, ratio = none, p_f = none, predicted = none, t_f = none, drop = none,
         v = none, v_peak = none;
};

Row failure_row(const StudyCase& c, const Scope& scope) {
  Row r;
  const json resolved = read_json(c.output / "resolved.json"), failure = read_json(c.output / "failure.json");
  r.tau = controller_value(resolved, "shear_stress", "stress");
  r.sigma = controller_value(resolved, "servo_normal_stress", "stress");
  if (failure.is_object() && failure.contains("slip_onset") && failure["slip_onset"].is_object()) {
    r.p_f = failure["slip_onset"]["p_Pa"].get<double>(), r.t_f = failure["slip_onset"]["time_s"].get<double>();
    std::tie(r.v, r.v_peak) = velocities_from(c.output / "shear.csv", r.t_f);
  }
  if (failure.is_object() && failure.value("failed", false)) r.drop = failure["friction_drop"].get<double>();
  const auto fit = scope.functions.find("tau_ss");
  if (fit != scope.functions.end() && !std::isnan(r.tau) && !std::isnan(r.sigma)) {
    r.ratio = r.tau / fit->second(r.sigma);
    r.predicted = r.sigma - (r.tau - scope.numbers.at("c_mc")) / scope.numbers.at("mu_mc");  // tau = c + mu (sigma_n - p)
  }
  return r;
}

Row calibration_row(const StudyCase& c) {
  Row r;
  if (!fs::exists(c.output / "shear.csv")) return r;
  const SteadyState s = steady_state(c.output / "shear.csv");
  r.tau_ss = s.tau, r.sigma = s.sigma_n;
  return r;
}

std::string num(double x, const char* format) { return std::isnan(x) ? std::string() : fmt::format(fmt::runtime(format), x); }

std::string text(const json& v) { return v.is_null() ? "" : v.is_string() ? v.get<std::string>() : v.dump(); }

// The built-in columns: CSV header, Markdown header, CSV format, Markdown format, the value.
struct BuiltIn {
  const char *csv, *markdown, *csv_format, *markdown_format;
  double Row::*value;
};
const BuiltIn built_ins[] = {
    {"tau_Pa", "τ (Pa)", "{:.6g}", "{:.0f}", &Row::tau},
    {"sigma_n_Pa", "σ_n (Pa)", "{:.6g}", "{:.0f}", &Row::sigma},
    {"tau_ss_Pa", "τ_ss (Pa)", "{:.6g}", "{:.0f}", &Row::tau_ss},
    {"tau_over_tau_ss", "τ/τ_ss", "{:.4f}", "{:.2f}", &Row::ratio},
    {"p_f_Pa", "p_f (Pa)", "{:.6g}", "{:.0f}", &Row::p_f},
    {"p_f_predicted_Pa", "p_f predicted (Pa)", "{:.6g}", "{:.0f}", &Row::predicted},
    {"time_to_failure_s", "time to failure (s)", "{:.6g}", "{:.4f}", &Row::t_f},
    {"friction_drop", "friction drop", "{:.4f}", "{:.3f}", &Row::drop},
    {"slip_velocity_m_s", "slip velocity at failure (m/s)", "{:.4g}", "{:.3g}", &Row::v},
    {"peak_slip_velocity_m_s", "peak slip velocity (m/s)", "{:.4g}", "{:.3g}", &Row::v_peak},
};

// The table's columns: stage, case, status, every matrix key, the built-in columns, every declared
// column (matrix keys and declared columns in the order the stages name them).
void add_columns(const StudyPlan& plan, SummaryTable& table) {
  table.add_column("stage", "stage", true);
  table.add_column("case", "case", true);
  table.add_column("status", "status");
  for (const auto& stage : plan.stages)
    for (const auto& [key, v] : stage.matrix.items())
      if (table.find(key) == table.columns()) table.add_column(key, key);
  for (const auto& b : built_ins) table.add_column(b.csv, b.markdown);
  for (const auto& stage : plan.stages)
    for (const auto& c : stage.summary)
      if (table.find(c.name) == table.columns()) table.add_column(c.name, c.units.empty() ? c.name : c.name + " (" + c.units + ")");
}

std::string status_of(const StudyCase& c) {
  const json resolved = read_json(c.output / "resolved.json");
  return resolved.is_object() && resolved.contains("provenance") ? resolved["provenance"].value("status", "") : "";
}

// One case's row; what its declared columns lack goes to `notes`.
void add_case(const Stage& stage, const StudyCase& c, const Scope& scope, SummaryTable& table, std::vector<std::string>& notes) {
  table.add_row();
  const std::string status = status_of(c);
  table.set(table.find("stage"), stage.name, stage.name);
  table.set(table.find("case"), c.name, c.name);
  table.set(table.find("status"), status, status);
  for (const auto& [key, v] : c.variables.items()) table.set(table.find(key), text(v), text(v));
  const Row r = stage.mohr_coulomb ? calibration_row(c) : failure_row(c, scope);
  for (const auto& b : built_ins) table.set(table.find(b.csv), num(r.*b.value, b.csv_format), num(r.*b.value, b.markdown_format));
  if (!stage.summary.empty() && !fs::exists(c.output)) {
    notes.push_back(fmt::format("{}/{}: not run (no output folder)", stage.name, c.name));
    return;
  }
  for (const auto& column : stage.summary) {
    const ColumnValue v = evaluate_column(column, c.output);
    table.set(table.find(column.name), num(v.value, "{:.6g}"), num(v.value, "{:.6g}"));
    if (!v.missing.empty()) notes.push_back(fmt::format("{}/{}: {}: {}", stage.name, c.name, column.name, v.missing));
  }
}

// The declared columns' descriptions (each name's first), for the columns printed.
void write_descriptions(const StudyPlan& plan, const SummaryTable& table, std::ostream& md) {
  std::vector<std::string> named, lines;
  for (const auto& stage : plan.stages)
    for (const auto& c : stage.summary) {
      if (std::find(named.begin(), named.end(), c.name) != named.end()) continue;
      named.push_back(c.name);
      if (!c.description.empty() && table.printed(table.find(c.name))) lines.push_back("- " + c.name + ": " + c.description);
    }
  if (lines.empty()) return;
  md << "\nColumns:\n\n";
  for (const auto& l : lines) md << l << "\n";
}
}  // namespace

std::vector<std::string> built_in_summary_columns() {
  std::vector<std::string> names{"stage", "case", "status"};
  for (const auto& b : built_ins) names.emplace_back(b.csv);
  return names;
}

void write_summary(const StudyPlan& plan, const Scope& scope) {
  SummaryTable table;
  add_columns(plan, table);
  std::vector<std::string> notes;
  for (const auto& stage : plan.stages)
    for (const auto& c : stage.cases) add_case(stage, c, scope, table, notes);
  std::ofstream csv(plan.output / "summary.csv"), md(plan.output / "summary.md");
  table.write_csv(csv);
  table.write_markdown(md);
  write_descriptions(plan, table, md);
  if (notes.empty()) return;
  md << "\nMissing values (empty cells):\n\n";
  for (const auto& n : notes) md << "- " << n << "\n";
}

}  // namespace quicksand::cli::study
