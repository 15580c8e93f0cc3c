#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <filesystem>
#include <iostream>
#include <limits>

#include "case_session.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "quicksand/parallel/communicator.hpp"
#include "exit_codes.hpp"
#include "signals.hpp"
#include "logging.hpp"
#include "quicksand/errors.hpp"
#include "study/study_plan.hpp"
#include "study/study_runner.hpp"

namespace quicksand::cli {

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {
// Every case's file with its values against the schemas: a typo in the last stage, or a bad value
// in its matrix, is refused before the first case runs.
void check_stage_cases(const study::StudyPlan& plan) {
  for (const auto& stage : plan.stages)
    for (const auto& c : stage.cases) {
      Framework framework;
      const auto sets = study::checkable_sets(stage, c, plan);
      try {
        check_case(framework, stage.case_file, sets);
      } catch (const ConfigError& e) {
        throw ConfigError(fmt::format("{} (stage {}, case {})", e.source(), stage.name, c.name), e.diagnostics());
      }
    }
}
}  // namespace

int study_command(const std::vector<std::string>& args) {
  po::options_description opts(
      "usage: quicksand study STUDY.json [--jobs N] [--threads T] [--ranks R] [--most-cases N] [--dry-run]\n\n"
      "Runs a study: its stages in order, each stage's case for every combination of its matrix, up to\n"
      "N cases at once, into the study's output folder. Rerun it to resume: completed cases are skipped\n"
      "and interrupted ones continue from their last checkpoint. Writes study.log, each Mohr-Coulomb\n"
      "stage's mohr_coulomb.json, and summary.csv and summary.md (with the columns the stages declare\n"
      "in their summary). The study file (schemas/study.schema.json)\n"
      "and every case's file with its values are checked before the first case runs. Each case gets\n"
      "the cores divided by the cases at once as its threads (OMP_NUM_THREADS; a case's /run/threads\n"
      "wins), unless --threads says otherwise or OMP_NUM_THREADS is set. With --ranks R each case runs\n"
      "over R MPI ranks (mpirun -np R, or $QUICKSAND_MPIRUN R: e.g. \"srun -n\"; an MPI build), its\n"
      "threads the cores / (cases at once x R).\n\noptions");
  opts.add_options()("help,h", "show this help")("jobs", po::value<std::string>(), "cases at once, 1 to 1024 (default: the study's jobs)")(
      "threads", po::value<std::string>(), "threads of each case, 1 to 4096 (default: the cores available / the cases at once)")(
      "ranks", po::value<std::string>(), "MPI ranks of each case, 1 to 65536 (default: one process per case)")(
      "most-cases", po::value<std::string>(), "start at most this many case runs, then stop (a partial run)")(
      "dry-run", "check the study file and print each case's command line; run nothing");
  return guarded([&] {
    const auto parsed = parse_arguments(args, opts, "study", 1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    if (!vm.count("study")) throw po::error("missing the study file: quicksand study STUDY.json");
    study::RunLimits limits;
    limits.jobs = count_option(vm, "jobs", 1, 1024);
    limits.threads = count_option(vm, "threads", 1, 4096);
    limits.ranks = count_option(vm, "ranks", 1, 65536);
    if (limits.ranks && !parallel::mpi_built())
      throw po::error("--ranks needs an MPI build (this quicksand was built without MPI: install libopenmpi-dev and rebuild)");
    limits.most_cases = count_option(vm, "most-cases", 0, std::numeric_limits<std::uint32_t>::max());
    const auto plan = study::make_plan(vm["study"].as<std::string>());
    log_to_console(false);
    check_stage_cases(plan);
    const auto self = fs::read_symlink("/proc/self/exe");
    if (vm.count("dry-run")) {
      study::print_plan(plan, self, std::cout);
      return static_cast<int>(exit_ok);
    }
    install_signal_handlers();
    const std::size_t incomplete = study::run_study(plan, self, limits);
    std::cout << "study: " << plan.output.string() << "/summary.md; " << incomplete << " case(s) not complete"
              << (incomplete ? " (rerun the same command to resume)" : "") << "\n";
    if (pending_signal() != 0) return static_cast<int>(exit_interrupted);
    return static_cast<int>(incomplete == 0 ? exit_ok : exit_failure);
  });
}

}  // namespace quicksand::cli
