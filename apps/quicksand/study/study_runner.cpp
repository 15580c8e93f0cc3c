#include "study_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <thread>

#include "expression.hpp"
#include "mohr_coulomb.hpp"
#include "quicksand/errors.hpp"

namespace quicksand::cli::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string status_of(const fs::path& output) {
  std::ifstream in(output / "resolved.json");
  if (!in) return "";
  try {
    return json::parse(in)["provenance"].value("status", "");
  } catch (const std::exception&) {
    return "";
  }
}

std::optional<fs::path> last_checkpoint(const fs::path& output) {
  std::optional<fs::path> last;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(output / "checkpoints", ec))
    if (e.path().filename().string().rfind("step_", 0) == 0 && (!last || e.path() > *last)) last = e.path();
  return last;
}

// A case's --set values: "= expr" evaluated in the scope, "${var}" replaced in strings.
std::vector<std::string> set_values(const Stage& stage, const StudyCase& c, const Scope& base) {
  Scope scope = base;
  for (const auto& [key, v] : c.variables.items())
    if (v.is_number()) scope.numbers[key] = v.get<double>();
  std::vector<std::string> out;
  for (const auto& [pointer, v] : stage.set.items()) {
    json value = v;
    if (v.is_string()) {
      std::string text = v.get<std::string>();
      if (text.rfind("=", 0) == 0) {
        try {
          value = evaluate(text.substr(1), scope);
        } catch (const std::invalid_argument& e) {
          throw ConfigError("stage " + stage.name, {{"/set" + pointer, e.what(), {}}});
        }
      } else {
        for (const auto& [key, var] : c.variables.items()) {
          const std::string token = "${" + key + "}";
          for (std::size_t at; (at = text.find(token)) != std::string::npos;)
            text.replace(at, token.size(), var.is_string() ? var.get<std::string>() : var.dump());
        }
        value = text;
      }
    }
    out.push_back(pointer + "=" + value.dump());
  }
  return out;
}

// The checkpoint a case starts from: a file, or the stage checkpoint of the earlier stage's case
// whose variables agree with this case's on the keys they share.
std::string start_from(const Stage& stage, const StudyCase& c, const StudyPlan& plan) {
  if (stage.from.rfind("stage:", 0) != 0) return stage.from;
  const std::string source = stage.from.substr(6);
  for (const auto& s : plan.stages) {
    if (s.name != source) continue;
    for (const auto& candidate : s.cases) {
      bool agrees = true;
      for (const auto& [key, v] : candidate.variables.items())
        if (c.variables.contains(key) && c.variables[key] != v) agrees = false;
      if (agrees) return (candidate.output / "checkpoints" / "stage.qsc").string();
    }
  }
  throw ConfigError("stage " + stage.name, {{"/from", fmt::format("no case of stage '{}' matches case {}", source, c.name), {}}});
}

class Log {
 public:
  explicit Log(const fs::path& file) : out_(file, std::ios::app), start_(std::chrono::steady_clock::now()) {}
  void line(const std::string& event, const StudyCase& c, int running) {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    out_ << fmt::format("{:.3f} {} {}/{} running={}\n", t, event, c.stage, c.name, running) << std::flush;
  }

 private:
  std::ofstream out_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
};

void write_mohr_coulomb(const Stage& stage, const StudyPlan& plan, Scope& scope) {
  std::vector<double> sigma, tau;
  json cases = json::array();
  for (const auto& c : stage.cases) {
    const SteadyState s = steady_state(c.output / "shear.csv");
    sigma.push_back(s.sigma_n), tau.push_back(s.tau);
    cases.push_back({{"case", c.name}, {"sigma_n_Pa", s.sigma_n}, {"tau_ss_Pa", s.tau}, {"tau_sd_Pa", s.tau_sd}, {"samples", s.samples}});
  }
  const MohrCoulomb fit = fit_mohr_coulomb(sigma, tau);
  std::ofstream(plan.output / stage.name / "mohr_coulomb.json")
      << json{{"cases", cases}, {"cohesion_Pa", fit.cohesion}, {"mu_mc", fit.friction}, {"r2", fit.r2}}.dump(2) << "\n";
  scope.numbers["mu_mc"] = fit.friction;
  scope.numbers["c_mc"] = fit.cohesion;
  scope.functions["tau_ss"] = [fit](double s) { return fit.cohesion + fit.friction * s; };
}

// The applied value of the first controller of `type` in a resolved case, or NaN.
double controller_value(const json& resolved, const std::string& type, const std::string& key) {
  for (const auto& c : resolved.value("controllers", json::array()))
    if (c.value("type", "") == type && c.contains(key) && c[key].value("type", "") == "constant") return c[key]["value"].get<double>();
  return std::nan("");
}

void write_summary(const StudyPlan& plan, const Scope& scope) {
  std::ofstream csv(plan.output / "summary.csv"), md(plan.output / "summary.md");
  csv << "stage,case,status,tau_Pa,sigma_n_Pa,tau_over_tau_ss,p_f_Pa,p_f_predicted_Pa,time_to_failure_s,friction_drop,slip_velocity_m_s\n";
  md << "| stage | case | status | tau/tau_ss | p_f (Pa) | p_f predicted (Pa) | time to failure (s) | friction drop | slip velocity at failure (m/s) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  const auto fit = scope.functions.find("tau_ss");
  for (const auto& stage : plan.stages)
    for (const auto& c : stage.cases) {
      const std::string status = status_of(c.output);
      json resolved, failure;
      if (std::ifstream in(c.output / "resolved.json"); in) resolved = json::parse(in, nullptr, false);
      if (std::ifstream in(c.output / "failure.json"); in) failure = json::parse(in, nullptr, false);
      const double tau = resolved.is_object() ? controller_value(resolved, "shear_stress", "stress") : std::nan("");
      const double sigma = resolved.is_object() ? controller_value(resolved, "servo_normal_stress", "stress") : std::nan("");
      double p_f = std::nan(""), t_f = std::nan(""), drop = std::nan(""), v = std::nan("");
      if (failure.is_object() && failure.contains("slip_onset") && failure["slip_onset"].is_object()) {
        p_f = failure["slip_onset"]["p_Pa"].get<double>(), t_f = failure["slip_onset"]["time_s"].get<double>();
      }
      if (failure.is_object() && failure.value("failed", false)) drop = failure["friction_drop"].get<double>();
      if (!std::isnan(t_f)) {  // the plate's velocity at the onset, from shear.csv
        std::ifstream in(c.output / "shear.csv");
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line)) {
          const double t = std::stod(line.substr(0, line.find(',')));
          if (t < t_f - 1e-12) continue;
          std::size_t at = 0;
          for (int k = 0; k < 9; ++k) at = line.find(',', at) + 1;
          v = std::stod(line.substr(at));
          break;
        }
      }
      double ratio = std::nan(""), predicted = std::nan("");
      if (fit != scope.functions.end() && !std::isnan(tau) && !std::isnan(sigma)) {
        ratio = tau / fit->second(sigma);
        const double mu = scope.numbers.at("mu_mc"), cohesion = scope.numbers.at("c_mc");
        predicted = sigma - (tau - cohesion) / mu;  // tau = c + mu (sigma_n - p)
      }
      auto num = [](double x, const char* f) { return std::isnan(x) ? std::string() : fmt::format(fmt::runtime(f), x); };
      csv << fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", stage.name, c.name, status, num(tau, "{:.6g}"), num(sigma, "{:.6g}"),
                         num(ratio, "{:.4f}"), num(p_f, "{:.6g}"), num(predicted, "{:.6g}"), num(t_f, "{:.6g}"),
                         num(drop, "{:.4f}"), num(v, "{:.4g}"));
      md << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", stage.name, c.name, status, num(ratio, "{:.2f}"),
                        num(p_f, "{:.0f}"), num(predicted, "{:.0f}"), num(t_f, "{:.4f}"), num(drop, "{:.3f}"), num(v, "{:.3g}"));
    }
}
}  // namespace

std::size_t run_study(const StudyPlan& plan, const fs::path& quicksand, const RunLimits& limits) {
  fs::create_directories(plan.output);
  Log log(plan.output / "study.log");
  const std::size_t jobs = limits.jobs.value_or(plan.jobs);
  std::size_t started = 0, incomplete = 0;
  Scope scope;
  for (const auto& stage : plan.stages) {
    std::vector<const StudyCase*> todo;
    for (const auto& c : stage.cases) {
      const std::string status = status_of(c.output);
      if (status == "completed" || status == "diverged") {
        log.line("skip", c, 0);
        continue;
      }
      todo.push_back(&c);
    }
    std::atomic<std::size_t> next{0};
    std::atomic<int> running{0};
    std::mutex count;
    auto worker = [&] {
      for (;;) {
        const std::size_t k = next++;
        if (k >= todo.size()) return;
        const StudyCase& c = *todo[k];
        {
          std::lock_guard<std::mutex> lock(count);
          if (limits.most_cases && started >= *limits.most_cases) return;
          ++started;
        }
        std::string command = quote(quicksand.string()) + " run " + quote(stage.case_file.string()) + " --output " +
                              quote(c.output.string()) + " --overwrite --set /run/output/progress=none" +
                              " --set /run/checkpoint/stage_at_end=true";
        for (const auto& s : set_values(stage, c, scope)) command += " --set " + quote(s);
        const auto checkpoint = fs::exists(c.output) ? last_checkpoint(c.output) : std::nullopt;
        if (checkpoint) {  // interrupted: resume it from its last checkpoint, keeping what it wrote
          const fs::path kept = c.output.string() + ".interrupted";
          fs::remove_all(kept);
          fs::rename(c.output, kept);
          command += " --restart " + quote((kept / "checkpoints" / checkpoint->filename()).string());
        }
        if (!stage.from.empty()) {  // (a resumed stage case is prepared from it too)
          command += " --from " + quote(start_from(stage, c, plan));
          for (const auto& r : stage.resets) command += " --reset " + r;
        }
        fs::create_directories(c.output.parent_path());
        log.line(checkpoint ? "resume" : "start", c, ++running);
        const int rc = std::system((command + " > " + quote(c.output.string() + ".log") + " 2>&1").c_str());
        log.line(rc == 0 ? "done" : fmt::format("exit-{}", rc), c, --running);
      }
    };
    std::vector<std::thread> threads;
    for (std::size_t w = 0; w < std::max<std::size_t>(1, jobs); ++w) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
    bool complete = true;
    for (const auto& c : stage.cases) {
      const std::string status = status_of(c.output);
      if (status != "completed" && status != "diverged") ++incomplete, complete = false;
    }
    if (!complete) break;  // later stages need this one's results
    if (stage.mohr_coulomb) write_mohr_coulomb(stage, plan, scope);
  }
  write_summary(plan, scope);
  return incomplete;
}

}  // namespace quicksand::cli::study
