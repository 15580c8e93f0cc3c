#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <boost/program_options.hpp>
#include <functional>
#include <iostream>
#include <optional>

#include "case_session.hpp"
#include "commands.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "logging.hpp"
#include "console.hpp"
#include "progress.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/io/output_files.hpp"
#include "output_folder.hpp"
#include "run_record.hpp"
#include "signals.hpp"

namespace quicksand::cli {

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

struct RunOptions {
  fs::path case_file;
  fs::path output;
  bool overwrite = false;
  bool verbose = false;
  std::vector<std::string> sets;
  fs::path restart;
  StageOptions stage;
};

std::string command_line(const std::vector<std::string>& args) {
  std::string line = "quicksand run";
  for (const auto& a : args) line += " " + a;
  return line;
}

// What the run reads: the case, a stage's checkpoint, and every existing absolute path in the
// resolved case (plugins, particle files). Its output folder may hold none of them.
std::vector<fs::path> case_inputs(const CaseSession& session, const RunOptions& o) {
  std::vector<fs::path> inputs{o.case_file};
  if (!session.stage.empty()) inputs.push_back(session.stage.checkpoint);
  std::vector<const nlohmann::json*> todo{&session.validated.resolved};
  std::error_code ec;
  while (!todo.empty()) {
    const auto* v = todo.back();
    todo.pop_back();
    if (v->is_structured())
      for (const auto& child : *v) todo.push_back(&child);
    else if (v->is_string() && fs::path(v->get_ref<const std::string&>()).is_absolute() &&
             fs::exists(v->get_ref<const std::string&>(), ec))
      inputs.emplace_back(v->get<std::string>());
  }
  return inputs;
}

// A restart into another folder: its series begin with the rows the checkpoint's own run wrote
// before it (that run's folder: the one above its checkpoints/ folder).
void resume_from_earlier_folder(CoupledLoop& loop, const fs::path& restart) {
  const fs::path earlier = fs::absolute(restart).parent_path().parent_path();
  loop.outputs().resume({loop.state().step.time, 0.5 * loop.time_steps().dem, earlier});
}

struct Outcome {
  std::string status = "completed";
  int code = exit_ok;
  RunEnding ending = RunEnding::completed;
  void failed(const std::string& status_word, int exit_code, const std::string& why) {
    spdlog::error("run stopped: {}", why);
    status = status_word, code = exit_code, ending = RunEnding::failed;
  }
};

// Runs the loop to its end, a stop criterion or a signal; every failure becomes the outcome.
Outcome run_loop(CoupledLoop& loop, Progress& progress, Console& console) {
  Outcome outcome;
  const parallel::Communicator& comm = loop.state().comm;
  bool signalled = false;
  try {
    loop.initialize();
    const bool root = comm.is_root();  // the only rank that reports (the console sums over all)
    if (console.due(loop.state())) console.print(loop.state());
    loop.run([&](const StepInfo&, double d) {
      if (console.due(loop.state())) {
        if (root) progress.clear();
        console.print(loop.state());
      }
      if (root) progress(loop.state(), d);
      const int signal = pending_signal();
      // Over ranks, every rank stops at the same fluid step when any was signalled.
      if (comm.any(signal != 0)) {
        signalled = true;
        loop.request_stop("signal " + (signal ? signal_name(signal) : std::string("on another rank")));
      }
    });
  } catch (const RunDiverged& e) {
    outcome.failed("diverged", exit_diverged, e.what());
  } catch (const io::OutputError& e) {
    outcome.failed("failed", exit_failure, std::string("an output could not be written: ") + e.what());
  } catch (const std::exception& e) {
    outcome.failed("failed", exit_failure, e.what());
  }
  // A failure one rank met alone leaves the others waiting for it: all stop, with its code.
  if (comm.distributed() && outcome.code != exit_ok && !loop.failure_is_collective()) {
    spdlog::error("rank {} of {} stops every rank (MPI_Abort); what rank 0 wrote so far is kept", comm.rank(), comm.size());
    stop_every_rank(outcome.code);
  }
  if (comm.is_root()) progress.done();
  if (outcome.code == exit_ok || !comm.distributed()) console.done(loop.state());  // collective over ranks
  if (outcome.code == exit_ok && (comm.distributed() ? signalled : pending_signal() != 0)) {
    outcome.status = "interrupted", outcome.code = exit_interrupted, outcome.ending = RunEnding::interrupted;
  }
  return outcome;
}

// The end checkpoints, the models' last files, timing.txt: an output that cannot be written
// turns a completed run into a failed one.
void finish(CoupledLoop& loop, Outcome& outcome) {
  try {
    loop.finalize(outcome.ending);
    write_timing(loop.outputs(), loop);
  } catch (const std::exception& e) {
    outcome.failed("failed", exit_failure, std::string("an output could not be written: ") + e.what());
  }
}

// A stop criterion's reason with the value of /run/stop that set it off.
std::string stop_detail(const std::string& reason, const nlohmann::json& stop) {
  const auto number = [&](const char* key) { return stop.contains(key) ? fmt::format("{:g}", stop[key].get<double>()) : "?"; };
  const auto plate = stop.value("plate", std::string("?"));
  if (reason == "slip") return fmt::format("slip (plate {} moved {} m)", plate, number("slip"));
  if (reason == "base pressure") return fmt::format("base pressure (reached {} Pa)", number("base_pressure"));
  if (reason == "plate speed") return fmt::format("plate speed (plate {} faster than {} m/s)", plate, number("plate_speed"));
  if (reason == "creep settled")
    return fmt::format("creep settled (plate {} slower than {} m/s)", plate, number("plate_speed_below"));
  if (reason == "at rest")
    return fmt::format("rest (kinetic energy per particle below {} J)", number("kinetic_energy_per_particle"));
  return reason;
}

// Why the run ended, in words: the stop criterion or signal that ended it, its duration, or the failure.
std::string ending(const Outcome& outcome, const CoupledLoop& loop, const nlohmann::json& stop) {
  if (outcome.status == "diverged") return "ended by divergence";
  if (outcome.status == "failed") return "ended by a failure";
  if (!loop.stop_reason().empty()) return "stopped by " + stop_detail(loop.stop_reason(), stop);
  return "reached its duration";
}

// The command that resumes an interrupted run: a stage is prepared from its start again.
std::string resume_command(const RunOptions& o, const CaseSession& session, std::uint64_t dem_step) {
  std::string line = fmt::format("quicksand run {} --output {} --restart {}/checkpoints/step_{:09d}.qsc",
                                 o.case_file.string(), o.output.string(), o.output.string(), dem_step);
  if (!session.stage.empty() && session.stage.source.empty()) {  // a start the case records needs no --from
    line += " --from " + session.stage.checkpoint.string();
    for (const auto& r : session.stage.resets) line += " --reset " + r;
  }
  return line;
}

void report(const Outcome& outcome, const RunOptions& o, const CaseSession& session, const nlohmann::json& stop) {
  const CoupledLoop& loop = *session.loop;
  const auto& step = loop.state().step;
  spdlog::info("{}: {} DEM steps to t = {:.6g} s, {}; output in {}", outcome.status, step.dem_step, step.time,
               ending(outcome, loop, stop), o.output.string());
  if (outcome.code == exit_interrupted)
    spdlog::info("what was written so far is kept in {}", o.output.string());
  else if (outcome.code != exit_ok)
    spdlog::error("what was written so far is kept in {}", o.output.string());
  if (outcome.code == exit_interrupted && fs::exists(o.output / "checkpoints"))
    spdlog::info("resume with: {}", resume_command(o, session, step.dem_step));
}

// Over MPI ranks only rank 0 touches the output folder: it checks and prepares it, then tells
// the others whether the run goes ahead (its exit code, 0 for yes).
int agree_to_start(const parallel::Communicator& comm, const std::function<int()>& prepare) {
  const int code = comm.is_root() ? guarded(prepare) : exit_ok;
  return static_cast<int>(comm.max(static_cast<double>(code)));  // the others' 0 leaves rank 0's code
}

// `together` turns true once every rank of a run over MPI ranks is known to go the same way (past
// rank 0's go-ahead): an error before it may be this rank's alone.
int execute(const RunOptions& o, const std::vector<std::string>& args, bool& together) {
  log_to_console(o.verbose);
  install_signal_handlers();
  Framework framework;
  CaseSession session = open_case(framework, o.case_file, o.sets, o.output, o.stage);
  if (!o.restart.empty()) restore_from(session, o.restart);
  auto& loop = *session.loop;
  split_over_ranks(session);  // over MPI ranks: a brick each (a bad split is refused here, exit 2)
  const parallel::Communicator& comm = loop.state().comm;
  if (!comm.is_root()) spdlog::set_level(spdlog::level::err);  // rank 0 tells the story
  // Checked here, before the output folder is touched: a column needing a missing plate is refused.
  Console console(session.validated.resolved["run"]["output"]["console"], loop.state());
  std::optional<OutputLock> lock;
  const auto line = command_line(args);
  const int refused = agree_to_start(comm, [&] {
    const OutputMode mode = check_output_folder(o.output, o.overwrite, case_inputs(session, o), o.restart);
    if (pending_signal()) return static_cast<int>(exit_interrupted);  // before anything was written
    // Validation passed: from here on the run writes into its folder and keeps what it wrote.
    fs::create_directories(o.output);
    lock.emplace(o.output);
    if (mode == OutputMode::replace) remove_marked_outputs(o.output);
    if (mode != OutputMode::fresh) remove_stale_temporaries(o.output);
    if (!o.restart.empty() && mode != OutputMode::resume_in_place) resume_from_earlier_folder(loop, o.restart);
    also_log_to(o.output / "run.log", mode == OutputMode::resume_in_place);
    loop.outputs().record("run.log");
    write_resolved(loop.outputs(), resolved_record(session, framework, line, "running"));
    return static_cast<int>(exit_ok);
  });
  together = true;  // from here every rank ends the run as the others do (or stops them all)
  if (refused != exit_ok) return refused;
  const auto& steps = loop.time_steps();
  const auto particles = loop.particles_in_run();  // over the ranks
  spdlog::info("case {}: {} particles, DEM step {:.4g} s x {} per fluid step of {:.4g} s, {} fluid steps",
               o.case_file.string(), particles, steps.dem, steps.substeps, steps.fluid, steps.fluid_steps);
  const auto& threads = loop.threads();
  spdlog::info("threads: {} (from {}; {} core(s) available to this process){}", threads.threads, threads.source,
               threads.cores_available, comm.distributed() ? fmt::format(" on each of {} MPI ranks", comm.size()) : "");
  if (const auto* split = loop.decomposition()) {
    const auto& b = split->bricks();
    spdlog::info("ranks: {} as {} x {} x {} bricks; rank 0 holds {} of the {} particles", comm.size(), b[0], b[1], b[2],
                 loop.state().particles.size(), particles);
  }
  const auto& run = session.validated.resolved["run"];
  Progress progress(run["output"]["progress"].get<std::string>(), run["output"]["log_every"].get<double>(),
                    particles, run["stop"]);
  Outcome outcome = run_loop(loop, progress, console);
  finish(loop, outcome);
  if (!comm.is_root()) return outcome.code;
  try {
    write_resolved(loop.outputs(), resolved_record(session, framework, line, outcome.status));
  } catch (const std::exception& e) {
    spdlog::error("the run's status ({}) could not be recorded: {}", outcome.status, e.what());
    return exit_failure;
  }
  report(outcome, o, session, run["stop"]);
  return outcome.code;
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  po::options_description opts("usage: quicksand run CASE.json [options]\n\noptions");
  opts.add_options()("help,h", "show this help")(
      "output,o", po::value<std::string>(), "output folder (default: <case name>_output in the current folder)")(
      "overwrite", "replace an existing output folder of an earlier run (deletes only the files that run wrote)")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "override a value: /json/pointer=VALUE (VALUE parsed as JSON, else a string); repeatable")(
      "restart", po::value<std::string>(), "resume from a checkpoint of this case (checkpoints/step_N.qsc)")(
      "from", po::value<std::string>(),
      "start a new stage from another run's checkpoint: its particles, plates, contact history and fluid "
      "pressure carry over, time starts at 0 (the case has no sources); resolved.json records it under "
      "/run/start, and a --from here replaces the start a case records")(
      "reset", po::value<std::vector<std::string>>()->composing(),
      "with --from: zero the particles' accumulated 'rotation' or the plates' 'shear' displacement; repeatable")(
      "verbose,v", "show debug messages");
  bool together = false;
  const int code = guarded([&] {
    const auto parsed = parse_arguments(args, opts, "case", 1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    if (!vm.count("case")) throw po::error("missing the case file: quicksand run CASE.json");
    RunOptions o;
    o.case_file = vm["case"].as<std::string>();
    o.output = vm.count("output") ? fs::path(vm["output"].as<std::string>())
                                  : fs::path(o.case_file.stem().string() + "_output");
    o.overwrite = vm.count("overwrite") > 0;
    o.verbose = vm.count("verbose") > 0;
    o.sets = set_values(vm);
    if (vm.count("restart")) o.restart = vm["restart"].as<std::string>();
    if (vm.count("from")) o.stage.checkpoint = vm["from"].as<std::string>();
    if (vm.count("reset")) o.stage.resets = vm["reset"].as<std::vector<std::string>>();
    if (o.stage.checkpoint.empty() && !o.stage.resets.empty()) throw po::error("--reset needs --from");
    // --from with --restart: a stage case resumed from its own checkpoint (--from prepares it).
    return execute(o, args, together);
  });
  // Over MPI ranks, an error met before the ranks agreed to start may be this rank's alone (a file
  // only it cannot read): the others would wait for it for ever. It stops them all with its code.
  if (code != exit_ok && !together) stop_every_rank(code);
  return code;
}

}  // namespace quicksand::cli
