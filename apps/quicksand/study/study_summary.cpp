#include "study_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>

#include "mohr_coulomb.hpp"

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

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

// The sheared plate's velocity (shear.csv's plate_vx_m_s) at the first sample at or after t, and
// its largest magnitude from then on, m/s.
std::pair<double, double> velocities_from(const fs::path& shear_csv, double t) {
  std::ifstream in(shear_csv);
  std::string line;
  std::getline(in, line);
  const auto header = cells(line);
  const auto column = static_cast<std::size_t>(std::find(header.begin(), header.end(), "plate_vx_m_s") - header.begin());
  double first = none, peak = none;
  while (column < header.size() && std::getline(in, line)) {
    const auto row = cells(line);
    if (row.size() <= column || std::stod(row[0]) < t - 1e-12) continue;
    const double v = std::stod(row[column]);
    if (std::isnan(first)) first = v, peak = std::abs(v);
    peak = std::max(peak, std::abs(v));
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
}  // namespace

void write_summary(const StudyPlan& plan, const Scope& scope) {
  std::vector<std::string> keys;  // every matrix key, in the order the stages name them
  for (const auto& stage : plan.stages)
    for (const auto& [key, v] : stage.matrix.items())
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  std::ofstream csv(plan.output / "summary.csv"), md(plan.output / "summary.md");
  std::string head = "stage,case,status";
  for (const auto& k : keys) head += "," + k;
  csv << head << ",tau_Pa,sigma_n_Pa,tau_ss_Pa,tau_over_tau_ss,p_f_Pa,p_f_predicted_Pa,time_to_failure_s,friction_drop,"
                 "slip_velocity_m_s,peak_slip_velocity_m_s\n";
  std::string md_head = "| stage | case | status |", rule = "|---|---|---|";
  for (const auto& k : keys) md_head += " " + k + " |", rule += "---|";
  md << md_head << " τ (Pa) | σ_n (Pa) | τ_ss (Pa) | τ/τ_ss | p_f (Pa) | p_f predicted (Pa) | time to failure (s) | friction drop |"
                   " slip velocity at failure (m/s) | peak slip velocity (m/s) |\n"
     << rule << "---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& stage : plan.stages)
    for (const auto& c : stage.cases) {
      const Row r = stage.mohr_coulomb ? calibration_row(c) : failure_row(c, scope);
      std::string vars_csv, vars_md;
      for (const auto& k : keys) {
        const std::string v = c.variables.contains(k) ? text(c.variables[k]) : "";
        vars_csv += "," + v, vars_md += " " + v + " |";
      }
      const json resolved = read_json(c.output / "resolved.json");
      const std::string status =
          resolved.is_object() && resolved.contains("provenance") ? resolved["provenance"].value("status", "") : "";
      csv << fmt::format("{},{},{}{},{},{},{},{},{},{},{},{},{},{}\n", stage.name, c.name, status, vars_csv, num(r.tau, "{:.6g}"),
                         num(r.sigma, "{:.6g}"), num(r.tau_ss, "{:.6g}"), num(r.ratio, "{:.4f}"), num(r.p_f, "{:.6g}"),
                         num(r.predicted, "{:.6g}"), num(r.t_f, "{:.6g}"), num(r.drop, "{:.4f}"), num(r.v, "{:.4g}"),
                         num(r.v_peak, "{:.4g}"));
      md << fmt::format("| {} | {} | {} |{} {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", stage.name, c.name, status, vars_md,
                        num(r.tau, "{:.0f}"), num(r.sigma, "{:.0f}"), num(r.tau_ss, "{:.0f}"), num(r.ratio, "{:.2f}"),
                        num(r.p_f, "{:.0f}"), num(r.predicted, "{:.0f}"), num(r.t_f, "{:.4f}"), num(r.drop, "{:.3f}"),
                        num(r.v, "{:.3g}"), num(r.v_peak, "{:.3g}"));
    }
}

}  // namespace quicksand::cli::study
