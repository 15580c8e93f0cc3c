#include <spdlog/spdlog.h>

#include <boost/program_options.hpp>
#include <iostream>

#include "case_session.hpp"
#include "commands.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "logging.hpp"
#include "progress.hpp"
#include "quicksand/errors.hpp"
#include "run_record.hpp"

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

// Refuses an existing folder unless --overwrite, and even then one that is not a run's output.
void check_output_folder(const RunOptions& o) {
  std::error_code ec;
  if (!fs::exists(o.output, ec)) return;
  const std::string where = "--output " + o.output.string();
  if (!o.overwrite)
    throw ConfigError(where, {{"", "the output folder already exists", {"choose another with --output, or pass --overwrite to replace it"}}});
  const bool empty = fs::is_directory(o.output, ec) && fs::is_empty(o.output, ec);
  if (!empty && !fs::exists(o.output / "resolved.json", ec))
    throw ConfigError(where, {{"", "refusing to overwrite a folder that is not a quicksand output folder",
                               {"it has no resolved.json; remove it yourself or choose another --output"}}});
}

std::string command_line(const std::vector<std::string>& args) {
  std::string line = "quicksand run";
  for (const auto& a : args) line += " " + a;
  return line;
}

int execute(const RunOptions& o, const std::vector<std::string>& args) {
  log_to_console(o.verbose);
  Framework framework;
  CaseSession session = open_case(framework, o.case_file, o.sets, o.output, o.stage);
  if (!o.restart.empty()) restore_from(session, o.restart);
  check_output_folder(o);
  // Validation passed: from here on the run writes into its folder and keeps what it wrote.
  fs::remove_all(o.output);
  fs::create_directories(o.output);
  also_log_to(o.output / "run.log");
  const auto line = command_line(args);
  write_resolved(o.output, resolved_record(session, framework, line, "running"));
  auto& loop = *session.loop;
  const auto& steps = loop.time_steps();
  spdlog::info("case {}: {} particles, DEM step {:.4g} s x {} per fluid step of {:.4g} s, {} fluid steps",
               o.case_file.string(), loop.state().particles.size(), steps.dem, steps.substeps, steps.fluid,
               steps.fluid_steps);
  const auto& run = session.validated.resolved["run"];
  Progress progress(run["output"]["progress"].get<std::string>(), run["output"]["log_every"].get<double>(),
                    loop.state().particles.size());
  std::string status = "completed";
  int code = exit_ok;
  try {
    loop.initialize();
    loop.run([&](const StepInfo& s, double d) { progress(s, d); });
    progress.done();
  } catch (const RunDiverged& e) {
    progress.done();
    spdlog::error("run stopped: {}", e.what());
    spdlog::error("what was written so far is kept in {}", o.output.string());
    status = "diverged";
    code = exit_diverged;
  } catch (const std::exception& e) {
    progress.done();
    spdlog::error("run failed: {}", e.what());
    spdlog::error("what was written so far is kept in {}", o.output.string());
    status = "failed";
    code = exit_failure;
  }
  loop.finalize();
  write_timing(o.output, loop);
  write_resolved(o.output, resolved_record(session, framework, line, status));
  spdlog::info("{}: {} DEM steps to t = {:.6g} s; output in {}", status, loop.state().step.dem_step,
               loop.state().step.time, o.output.string());
  return code;
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  po::options_description opts("usage: quicksand run CASE.json [options]\n\noptions");
  opts.add_options()("help,h", "show this help")(
      "output,o", po::value<std::string>(), "output folder (default: <case name>_output in the current folder)")(
      "overwrite", "replace an existing output folder of an earlier run")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "override a value: /json/pointer=VALUE (VALUE parsed as JSON, else a string); repeatable")(
      "restart", po::value<std::string>(), "resume from a checkpoint of this case (checkpoints/step_N.qsc)")(
      "from", po::value<std::string>(),
      "start a new stage from another run's checkpoint: its particles, plates, contact history and fluid "
      "pressure carry over, time starts at 0 (the case has no sources)")(
      "reset", po::value<std::vector<std::string>>()->composing(),
      "with --from: zero the particles' accumulated 'rotation' or the plates' 'shear' displacement; repeatable")(
      "verbose,v", "show debug messages");
  return guarded([&] {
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
    return execute(o, args);
  });
}

}  // namespace quicksand::cli
