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
#include "quicksand/config/schema_check.hpp"
#include "study/case_state.hpp"
#include "study/slurm_cases.hpp"
#include "study/study_plan.hpp"
#include "study/study_runner.hpp"

namespace quicksand::cli_schemas {
std::string_view schema(std::string_view key);  // embedded by quicksand_embed_schemas()
}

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

// The launcher block of the study file with the command line's flags over it, each flag's value
// checked against the block's schema (a refusal names the flag).
nlohmann::json launcher_block(const study::StudyPlan& plan, const po::variables_map& vm) {
  nlohmann::json flags = nlohmann::json::object();
  const std::vector<std::pair<const char*, const char*>> texts = {
      {"launcher", "type"}, {"partition", "partition"}, {"account", "account"}, {"time-limit", "time_limit"}, {"srun", "srun"},
      {"driver-time-limit", "driver_time_limit"}};
  for (const auto& [flag, key] : texts)
    if (vm.count(flag)) flags[key] = vm[flag].as<std::string>();
  const std::vector<std::pair<const char*, const char*>> counts = {
      {"nodes-per-case", "nodes_per_case"}, {"ranks-per-case", "ranks_per_case"}, {"threads-per-rank", "threads_per_rank"}};
  for (const auto& [flag, key] : counts)
    if (const auto n = count_option(vm, flag, 1, 1048576)) flags[key] = *n;
  if (vm.count("sbatch-arg")) flags["sbatch_args"] = vm["sbatch-arg"].as<std::vector<std::string>>();
  static const auto schema = nlohmann::json::parse(cli_schemas::schema("study"))["definitions"]["launcher"];
  for (const auto& d : check_against_schema(schema, flags, "")) {
    const std::string key = d.pointer.substr(1, d.pointer.find('/', 1) - 1);
    std::string flag = key == "type" ? "launcher" : key == "sbatch_args" ? "sbatch-arg" : key;
    for (auto& c : flag) c = c == '_' ? '-' : c;
    const auto& property = schema["properties"][key];
    throw po::error(fmt::format("--{} {}: {}\n  allowed: {}", flag, flags[key].dump(), d.message,
                                property.contains("pattern") ? property.value("description", "") : describe_allowed(property)));
  }
  nlohmann::json block = plan.launcher;
  block.merge_patch(flags);
  return block;
}

// The SLURM launcher's settings, where the block asks for it; refuses what cannot work.
std::optional<study::SlurmSettings> slurm_launcher(const nlohmann::json& block, const po::variables_map& vm) {
  if (block.value("type", "local") != "slurm") {
    for (const char* flag : {"partition", "account", "time-limit", "nodes-per-case", "ranks-per-case", "threads-per-rank", "sbatch-arg",
                             "srun", "detach", "driver-time-limit"})
      if (vm.count(flag)) throw po::error(fmt::format("--{} is the SLURM launcher's: add --launcher slurm", flag));
    return std::nullopt;
  }
  for (const char* flag : {"ranks", "threads"})
    if (vm.count(flag))
      throw po::error(fmt::format("--{} is the local launcher's: with --launcher slurm use --ranks-per-case and --threads-per-rank", flag));
  const auto s = study::slurm_settings(block);
  if (s.ranks_per_case > 1 && !parallel::mpi_built())
    throw po::error("ranks_per_case above 1 needs an MPI build (this quicksand was built without MPI: install libopenmpi-dev and rebuild)");
  if (s.nodes_per_case && (*s.nodes_per_case > s.ranks_per_case || s.ranks_per_case % *s.nodes_per_case != 0))
    throw po::error(fmt::format("{} rank(s) per case do not spread evenly over {} node(s): choose ranks_per_case a multiple of "
                                "nodes_per_case", s.ranks_per_case, *s.nodes_per_case));
  return s;
}

// --detach: this same command, less --detach, as a batch job of its own.
int detach_driver(const study::StudyPlan& plan, const study::SlurmSettings& s, const std::vector<std::string>& args,
                  const fs::path& self) {
  std::string command = study::shell_quote(self.string()) + " study";
  for (const auto& a : args)
    if (a != "--detach") command += " " + study::shell_quote(a);
  const std::string id = study::submit_driver(plan, s, command);
  std::cout << "study: its driver is job " << id << " (" << (plan.output / ("driver-" + id + ".out")).string()
            << "); `quicksand study " << plan.file.string() << " --status` shows the cases\n";
  return static_cast<int>(exit_ok);
}
}  // namespace

int study_command(const std::vector<std::string>& args) {
  po::options_description opts(
      "usage: quicksand study STUDY.json [--jobs N] [--threads T] [--ranks R] [--most-cases N] [--dry-run | --status]\n"
      "       quicksand study STUDY.json --launcher slurm [--partition P] [--account A] [--time-limit T]\n"
      "                       [--nodes-per-case K] [--ranks-per-case N] [--threads-per-rank M] [--sbatch-arg=OPT ...]\n"
      "                       [--srun CMD] [--detach [--driver-time-limit T]]\n\n"
      "Runs a study: its stages in order, each stage's case for every combination of its matrix, up to\n"
      "N cases at once, into the study's output folder. Rerun it to resume: completed cases are skipped\n"
      "and interrupted ones continue from their last checkpoint. Writes study.log, each Mohr-Coulomb\n"
      "stage's mohr_coulomb.json, and summary.csv and summary.md (with the columns the stages declare\n"
      "in their summary). The study file (schemas/study.schema.json)\n"
      "and every case's file with its values are checked before the first case runs. Each case gets\n"
      "the cores divided by the cases at once as its threads (OMP_NUM_THREADS; a case's /run/threads\n"
      "wins), unless --threads says otherwise or OMP_NUM_THREADS is set. With --ranks R each case runs\n"
      "over R MPI ranks (mpirun -np R, or $QUICKSAND_MPIRUN R; an MPI build), its\n"
      "threads the cores / (cases at once x R).\n\n"
      "With --launcher slurm (or the study file's \"launcher\" block) every case is a SLURM batch job\n"
      "(its script in CASE/slurm/job.sbatch), N of them in the queue at once; this driver submits a\n"
      "stage when the stages above it are complete and waits for its jobs; a job the scheduler stops\n"
      "early (its time limit) is resubmitted at once from the case's checkpoint. Rerun the command to\n"
      "resubmit what is neither done nor queued. --status shows each case as pending, queued,\n"
      "running, done, failed or interrupted.\n"
      "--detach submits this driver as a one-CPU job of its own and returns (docs/studies.md).\n\noptions");
  opts.add_options()("help,h", "show this help")("jobs", po::value<std::string>(), "cases at once, 1 to 1024 (default: the study's jobs)")(
      "threads", po::value<std::string>(), "threads of each case, 1 to 4096 (default: the cores available / the cases at once)")(
      "ranks", po::value<std::string>(), "MPI ranks of each case, 1 to 65536 (default: one process per case)")(
      "most-cases", po::value<std::string>(), "start at most this many case runs, then stop (a partial run)")(
      "dry-run", "check the study file and print each case's command line (or batch script); run nothing")(
      "status", "show each case's state from its folder and the scheduler; run nothing")(
      "launcher", po::value<std::string>(), "local (the default: cases as processes here) or slurm (cases as batch jobs)")(
      "partition", po::value<std::string>(), "SLURM partition of the jobs")("account", po::value<std::string>(), "SLURM account")(
      "time-limit", po::value<std::string>(), "each job's time limit: minutes, HH:MM:SS or D-HH:MM:SS")(
      "nodes-per-case", po::value<std::string>(), "nodes of each job (its ranks spread evenly)")(
      "ranks-per-case", po::value<std::string>(), "MPI ranks of each job (default 1)")(
      "threads-per-rank", po::value<std::string>(), "threads of each rank (default 1)")(
      "srun", po::value<std::string>(), "what starts the ranks in a job (default srun; e.g. \"srun --mpi=pmix\")")(
      "sbatch-arg", po::value<std::vector<std::string>>(), "a further sbatch option, as --sbatch-arg=--qos=long (repeatable)")(
      "detach", "submit this driver itself as a one-CPU batch job and return (with --launcher slurm)")(
      "driver-time-limit", po::value<std::string>(), "the --detach driver job's time limit");
  return guarded([&] {
    const auto parsed = parse_arguments(args, opts, "study", 1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    if (!vm.count("study")) throw po::error("missing the study file: quicksand study STUDY.json");
    study::RunLimits limits;
    limits.jobs = count_option(vm, "jobs", 1, 1024);
    limits.threads = count_option(vm, "threads", 1, 4096);
    limits.ranks = count_option(vm, "ranks", 1, 65536);
    limits.most_cases = count_option(vm, "most-cases", 0, std::numeric_limits<std::uint32_t>::max());
    if (vm.count("dry-run") + vm.count("status") + vm.count("detach") > 1) throw po::error("--dry-run, --status and --detach: choose one");
    const auto plan = study::make_plan(vm["study"].as<std::string>());
    limits.slurm = slurm_launcher(launcher_block(plan, vm), vm);
    if (limits.slurm) study::check_case_folders(plan);
    if (limits.ranks && !parallel::mpi_built())
      throw po::error("--ranks needs an MPI build (this quicksand was built without MPI: install libopenmpi-dev and rebuild)");
    if (vm.count("status")) {
      study::print_status(plan, std::cout);
      return static_cast<int>(exit_ok);
    }
    log_to_console(false);
    check_stage_cases(plan);
    const auto self = fs::read_symlink("/proc/self/exe");
    if (vm.count("dry-run")) {
      study::print_plan(plan, self, std::cout, limits);
      return static_cast<int>(exit_ok);
    }
    if (vm.count("detach")) return detach_driver(plan, *limits.slurm, args, self);
    install_signal_handlers();
    const std::size_t incomplete = study::run_study(plan, self, limits);
    std::cout << "study: " << plan.output.string() << "/summary.md; " << incomplete << " case(s) not complete"
              << (incomplete ? " (rerun the same command to resume)" : "") << "\n";
    if (pending_signal() != 0) return static_cast<int>(exit_interrupted);
    return static_cast<int>(incomplete == 0 ? exit_ok : exit_failure);
  });
}

}  // namespace quicksand::cli
