// quicksand: run, validate and inspect coupled CFD-DEM cases.
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "launch_check.hpp"
#include "quicksand/abi.hpp"
#include "quicksand/parallel/communicator.hpp"
#include "quicksand/version.hpp"

namespace {

constexpr const char* usage = R"(usage: quicksand COMMAND [ARGS] [--help]

commands:
  run CASE.json [--output DIR] [--overwrite] [--set /json/pointer=VALUE ...] [--restart FILE]
                      validate the case, then run it into an output folder
  validate CASE.json [--set ...]
                      check a case without running it or writing anything
  plugins             list every registered type with its plugin and library
  describe FAMILY.NAME
                      the parameters of a type: defaults, units, ranges, descriptions
  schema [FAMILY.NAME] [--dump DIR]
                      print the case schema or a type's schema, or write them all
  bench CASE.json [--warmup N] [--steps M]
                      time the DEM substep: particle-steps per second, memory, phase split
  study STUDY.json [--jobs N]
                      run (or resume) a study: stages of cases over a parameter matrix
  figures STUDY_OUTPUT [--out DIR] [--only fig1,...] [--format png|pdf|svg]
                      the reference paper's figures from a study's output (Python, matplotlib)
  plot STUDY_OUTPUT --y COLUMN [--x COLUMN] [--file NAME.csv] [--group KEY] [--where KEY=VALUE]
                      any time-series column against another over a study's cases
  --version           print the version and source revision
)";

}  // namespace

namespace {
int dispatch(int argc, char** argv);
}  // namespace

int main(int argc, char** argv) { return dispatch(argc, argv); }

namespace {
int dispatch(int argc, char** argv) {
  using namespace quicksand::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << usage;
    return args.empty() ? exit_usage : exit_ok;
  }
  if (args[0] == "--version") {
    std::cout << "quicksand " << quicksand::version() << " (" << quicksand::source_revision() << ")\n"
              << "plugin ABI " << QUICKSAND_ABI_VERSION << ", build tag " << QUICKSAND_BUILD_TAG << "\n"
              << "MPI domain decomposition: " << (quicksand::parallel::mpi_built() ? "on" : "off") << "\n";
    return exit_ok;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "run" || command == "bench" || command == "study") {
    if (const auto why = refused_parallel_launch(command)) {
      std::cerr << "usage error: " << *why << "\n";
      return exit_usage;
    }
  }
  if (command == "run" || command == "bench") {  // over MPI ranks when mpirun or srun started several
    quicksand::parallel::start_mpi(&argc, &argv);
    const int code = command == "run" ? run_command(args) : bench_command(args);
    quicksand::parallel::stop_mpi();
    return code;
  }
  if (command == "run") return run_command(args);
  if (command == "validate") return validate_command(args);
  if (command == "plugins") return plugins_command(args);
  if (command == "describe") return describe_command(args);
  if (command == "schema") return schema_command(args);
  if (command == "bench") return bench_command(args);
  if (command == "study") return study_command(args);
  if (command == "figures") return figures_command(args);
  if (command == "plot") return plot_command(args);
  std::cerr << "usage error: unknown command \"" << command << "\"\n" << usage;
  return exit_usage;
}
}  // namespace
