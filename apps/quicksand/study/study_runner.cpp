#include "study_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>

#include "case_state.hpp"
#include "expression.hpp"
#include "mohr_coulomb.hpp"
#include "slurm_cases.hpp"
#include "slurm_launcher.hpp"
#include "study_log.hpp"
#include "study_summary.hpp"
#include "../exit_codes.hpp"
#include "../output_folder.hpp"
#include "../signals.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/parallel/threads.hpp"

namespace quicksand::cli::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// Whether a case's wait status says it was ended by SIGINT, SIGTERM or SIGHUP: the clean end of
// `quicksand run` (exit 6), the signal itself, or a shell's 128 + signal.
bool interrupted_by_user(int status) {
  if (status == -1) return false;
  const auto stop_signal = [](int s) { return s == SIGINT || s == SIGTERM || s == SIGHUP; };
  if (WIFSIGNALED(status)) return stop_signal(WTERMSIG(status));
  if (!WIFEXITED(status)) return false;
  const int code = WEXITSTATUS(status);
  return code == exit_interrupted || (code > 128 && stop_signal(code - 128));
}

// Waits (up to `most` s) while a live run holds the case's folder, as one the killed driver of an
// earlier study started may, ending on its SIGTERM; whether the folder is free.
bool wait_for_folder(const fs::path& output, double most) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(most);
  while (live_lock_owner(output) != 0) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

// Runs `command` with /bin/sh in a child process that gets SIGTERM when the study's driver dies
// (a killed driver leaves no orphaned case: each ends cleanly, with its checkpoint); the first
// SIGINT, SIGTERM or SIGHUP the driver receives is passed on. The case learns the driver's pid
// (QUICKSAND_STUDY_DRIVER): the death signal comes once for each of the driver's threads as they
// die (the worker thread that forked, then the others), and only the first may count. Unless
// `threads` is 0 the case gets OMP_NUM_THREADS=threads. Returns the child's wait status.
int run_case_process(const std::string& command, std::size_t threads) {
  const pid_t parent = ::getpid();
  std::string script = "QUICKSAND_STUDY_DRIVER=" + std::to_string(parent) + "; export QUICKSAND_STUDY_DRIVER; ";
  if (threads > 0) script += "OMP_NUM_THREADS=" + std::to_string(threads) + "; export OMP_NUM_THREADS; ";
  script += "exec " + command;
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(128 + SIGTERM);  // the driver died before the line above
    ::execl("/bin/sh", "sh", "-c", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  bool passed_on = false;
  for (;;) {
    const pid_t done = ::waitpid(child, &status, WNOHANG);
    if (done == child) return status;
    if (done < 0 && errno != EINTR) return -1;
    if (!passed_on && pending_signal() != 0) {
      ::kill(child, pending_signal());
      passed_on = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// A string value with its "${key}" tokens replaced by the case's matrix values and its
// "${stage:NAME}" tokens by the output folder of the earlier stage's case it refers to.
std::string substituted(std::string text, const StudyCase& c, const StudyPlan& plan) {
  for (const auto& source : stage_tokens(text)) {
    const std::string token = "${stage:" + source + "}";
    const std::string folder = referred_case(plan, source, json::object(), c).output.string();
    for (std::size_t at; (at = text.find(token)) != std::string::npos;) text.replace(at, token.size(), folder);
  }
  for (const auto& [key, var] : c.variables.items()) {
    const std::string token = "${" + key + "}";
    for (std::size_t at; (at = text.find(token)) != std::string::npos;)
      text.replace(at, token.size(), var.is_string() ? var.get<std::string>() : var.dump());
  }
  return text;
}

// What to do with an expression that cannot be evaluated (yet: it needs a later fit).
enum class Unevaluated { refuse, keep, drop };

// Whether `expression` would evaluate once the fits of the stages above `stage` exist (their
// values stand in as placeholders): what a check before the run can say of it.
bool evaluates_after_fits(const std::string& expression, Scope scope, const Stage& stage, const StudyPlan& plan) {
  bool fit_above = false;
  for (const auto& s : plan.stages) {
    if (&s == &stage) break;
    fit_above = fit_above || s.mohr_coulomb;
  }
  if (!fit_above) return false;
  scope.numbers["mu_mc"] = 1, scope.numbers["c_mc"] = 0;
  scope.functions["tau_ss"] = [](double x) { return x; };
  try {
    evaluate(expression, scope);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

// A case's --set values: "= expr" evaluated in the scope, other strings substituted.
std::vector<std::string> set_values(const Stage& stage, const StudyCase& c, const Scope& base, const StudyPlan& plan,
                                    Unevaluated unevaluated) {
  Scope scope = base;
  for (const auto& [key, v] : c.variables.items())
    if (v.is_number()) scope.numbers[key] = v.get<double>();
  std::vector<std::string> out;
  for (const auto& [pointer, v] : stage.set.items()) {
    json value = v;
    if (v.is_string()) {
      const std::string text = v.get<std::string>();
      if (text.rfind("=", 0) == 0) {
        try {
          value = evaluate(text.substr(1), scope);
        } catch (const std::invalid_argument& e) {
          if (unevaluated == Unevaluated::refuse || !evaluates_after_fits(text.substr(1), scope, stage, plan))
            throw ConfigError(fmt::format("{} (stage {}, case {}) in its set", plan.file.string(), stage.name, c.name),
                              {{pointer, e.what(), {"numbers, matrix keys, + - * / ( ), sqrt(x); tau_ss(s), mu_mc, c_mc after a fit"}}});
          if (unevaluated == Unevaluated::drop) continue;
        }
      } else {
        value = substituted(text, c, plan);
      }
    }
    out.push_back(pointer + "=" + value.dump());
  }
  return out;
}

// The checkpoint a case starts from: a file, or the stage checkpoint of the earlier stage's case
// it refers to.
std::string start_from(const Stage& stage, const StudyCase& c, const StudyPlan& plan) {
  if (stage.from.stage.empty()) return stage.from.file.string();
  return (referred_case(plan, stage.from.stage, stage.from.where, c).output / "checkpoints" / "stage.qsc").string();
}

// `quicksand run` of a case, its values set, from its stage's start (without --restart).
std::string case_command(const Stage& stage, const StudyCase& c, const Scope& scope, const StudyPlan& plan,
                         const fs::path& quicksand, Unevaluated unevaluated) {
  std::string command = shell_quote(quicksand.string()) + " run " + shell_quote(stage.case_file.string()) + " --output " +
                        shell_quote(c.output.string()) + " --overwrite --set /run/output/progress=none" +
                        " --set /run/checkpoint/stage_at_end=true";
  for (const auto& s : set_values(stage, c, scope, plan, unevaluated)) command += " --set " + shell_quote(s);
  if (!stage.from.empty()) {
    command += " --from " + shell_quote(start_from(stage, c, plan));
    for (const auto& r : stage.resets) command += " --reset " + r;
  }
  return command;
}

}  // namespace

std::string over_ranks(const std::string& run_command, std::optional<std::size_t> ranks, const std::string& launcher) {
  if (!ranks) return run_command;
  return launcher + " " + std::to_string(*ranks) + " " + run_command;
}

namespace {

// OMP_NUM_THREADS for the cases of a stage run `workers` at a time: --threads, else the cores
// divided among them (and their ranks); 0 (the cases inherit the variable) where the driver's
// environment sets it.
std::size_t threads_per_case(const RunLimits& limits, std::size_t workers) {
  if (limits.threads) return *limits.threads;
  if (std::getenv("OMP_NUM_THREADS") != nullptr) return 0;
  return case_threads(parallel::cores_available(), workers * limits.ranks.value_or(1));
}

Scope base_scope() {
  Scope scope;
  scope.functions["sqrt"] = [](double x) { return std::sqrt(x); };
  return scope;
}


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

}  // namespace

std::size_t run_study(const StudyPlan& plan, const fs::path& quicksand, const RunLimits& limits) {
  fs::create_directories(plan.output);
  StudyLog log(plan.output / "study.log");
  const std::size_t jobs = limits.jobs.value_or(plan.jobs);
  std::size_t started = 0, incomplete = 0;
  std::atomic<bool> stop{false};  // Ctrl-C (or a TERM, a HUP) ended a case or reached the driver: start no other
  std::size_t threads = 0;        // OMP_NUM_THREADS of the stage's cases (0: inherited)
  SchedulerRefusal refused;       // the scheduler's first refusal: it stops the study
  bool checked = false;           // the SLURM launcher's checks, before the first submission
  Scope scope = base_scope();
  for (const auto& stage : plan.stages) {
    std::vector<const StudyCase*> todo;
    for (const auto& c : stage.cases) {
      const std::string status = recorded_status(c.output);
      if (status == "completed" || status == "diverged") {
        log.line("skip", c, 0);
        continue;
      }
      todo.push_back(&c);
    }
    if (limits.slurm && !checked && !todo.empty()) {
      try {
        check_slurm_launch(*todo.front(), case_command(stage, *todo.front(), scope, plan, quicksand, Unevaluated::refuse),
                           *limits.slurm);
      } catch (const SchedulerError& e) {
        log.note(e.what());
        throw;
      }
      checked = true;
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
          if (stop || (limits.most_cases && started >= *limits.most_cases)) return;
          ++started;
        }
        std::string command = case_command(stage, c, scope, plan, quicksand, Unevaluated::refuse);
        if (limits.slurm) {
          run_slurm_case(c, command, *limits.slurm, log, running, stop, refused);
          continue;
        }
        if (!wait_for_folder(c.output, 120)) {
          log.line("busy", c, running);
          continue;
        }
        const auto checkpoint = last_checkpoint(c.output);
        if (checkpoint)  // (a resumed stage case is prepared from its start too: --from with --restart)
          command += " --restart " + shell_quote(checkpoint->string());
        fs::create_directories(c.output.parent_path());
        log.line(checkpoint ? "resume" : "start", c, ++running);
        const char* launcher = std::getenv("QUICKSAND_MPIRUN");
        command = over_ranks(command, limits.ranks, launcher && *launcher ? launcher : "mpirun -np");
        const int rc = run_case_process(command + " > " + shell_quote(c.output.string() + ".log") + " 2>&1", threads);
        if (interrupted_by_user(rc) || pending_signal() != 0) stop = true;
        log.line(rc == 0 ? "done" : stop ? "interrupted" : fmt::format("exit-{}", rc), c, --running);
      }
    };
    std::vector<std::thread> workers_running;
    // No more threads than cases: a study's "jobs": 1e9 must not start a billion threads.
    const std::size_t workers = std::clamp<std::size_t>(jobs, 1, std::max<std::size_t>(1, todo.size()));
    threads = threads_per_case(limits, workers);
    if (!todo.empty() && limits.slurm)
      log.note(fmt::format("stage {}: up to {} SLURM job(s) in the queue at once, {} MPI rank(s) x {} thread(s) each",
                           stage.name, workers, limits.slurm->ranks_per_case, limits.slurm->threads_per_rank));
    else if (!todo.empty())
      log.note(fmt::format("stage {}: {} case(s) at once, {}{}", stage.name, workers,
                           threads ? fmt::format("{} thread(s) each", threads) : "OMP_NUM_THREADS as set",
                           limits.ranks ? fmt::format(", {} MPI rank(s) each", *limits.ranks) : ""));
    for (std::size_t w = 0; w < workers; ++w) workers_running.emplace_back(worker);
    for (auto& t : workers_running) t.join();
    bool complete = true;
    for (const auto& c : stage.cases) {
      const std::string status = recorded_status(c.output);
      if (status != "completed" && status != "diverged") ++incomplete, complete = false;
    }
    if (!complete) break;  // later stages need this one's results
    if (stage.mohr_coulomb) write_mohr_coulomb(stage, plan, scope);
  }
  write_summary(plan, scope);
  if (!refused.message.empty()) {
    log.note(refused.message);
    throw SchedulerError(refused.message);
  }
  return incomplete;
}

std::size_t case_threads(std::size_t cores, std::size_t workers) {
  return std::max<std::size_t>(1, cores / std::max<std::size_t>(1, workers));
}

std::vector<std::string> checkable_sets(const Stage& stage, const StudyCase& c, const StudyPlan& plan) {
  return set_values(stage, c, base_scope(), plan, Unevaluated::drop);
}

void print_plan(const StudyPlan& plan, const fs::path& quicksand, std::ostream& out, const RunLimits& limits) {
  const Scope scope = base_scope();
  const auto& slurm = limits.slurm;
  out << "study " << plan.file.string() << " -> " << plan.output.string() << " (" << limits.jobs.value_or(plan.jobs)
      << (slurm ? " SLURM job(s) in the queue" : " case(s)") << " at once)\n";
  for (const auto& stage : plan.stages) {
    out << "\nstage " << stage.name << ": " << stage.cases.size() << " case(s)" << (stage.mohr_coulomb ? ", Mohr-Coulomb fit" : "")
        << "\n";
    for (const auto& c : stage.cases) {
      const std::string status = recorded_status(c.output);
      const std::string command = case_command(stage, c, scope, plan, quicksand, Unevaluated::keep);
      out << "  " << c.name << (status.empty() ? "" : " [" + status + "]") << "\n";
      if (!slurm) {
        out << "    " << command << "\n";
        continue;
      }
      out << "    " << (job_folder(c) / "job.sbatch").string() << ":\n";
      std::istringstream script(case_script(c, command, *slurm));
      for (std::string line; std::getline(script, line);) out << "      " << line << "\n";
    }
  }
}

}  // namespace quicksand::cli::study
