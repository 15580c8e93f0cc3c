// quicksand bench: times the DEM substep of a case the way the peer benchmarks do (untimed
// warm-up, then a timed run) and reports throughput, memory and where the time goes.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <fstream>
#include <iostream>

#include "case_session.hpp"
#include "commands.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "logging.hpp"
#include "quicksand/dem/contact_graph.hpp"

namespace quicksand::cli {

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace {

// Peak resident memory of this process, bytes (VmHWM of /proc/self/status), 0 when unknown.
double peak_memory_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::stod(line.substr(6));
  return 0;
}

struct PhaseSplit {
  double neighbour, contact, integration, fluid, coupling, other;
};

PhaseSplit split_since(const PhaseTimer& now, const PhaseTimer& before, double total) {
  auto delta = [&](Phase p) { return now.seconds(p) - before.seconds(p); };
  PhaseSplit s{delta(Phase::neighbour_update), delta(Phase::contact_forces), delta(Phase::integration),
               delta(Phase::fluid_advance), delta(Phase::particles_to_grid) + delta(Phase::fluid_forces), 0};
  s.other = total - s.neighbour - s.contact - s.integration - s.fluid - s.coupling;
  return s;
}

int bench(const fs::path& file, const std::vector<std::string>& sets, std::uint64_t warmup, std::uint64_t steps) {
  log_to_console(false);
  Framework framework;
  const fs::path scratch = fs::temp_directory_path() / fmt::format("quicksand_bench_{}", ::getpid());
  fs::create_directories(scratch);
  CaseSession session = open_case(framework, file, sets, scratch);
  auto& loop = *session.loop;
  if (!loop.state().comm.is_root()) spdlog::set_level(spdlog::level::err);  // rank 0 reports
  split_over_ranks(session);
  loop.initialize();
  loop.advance(warmup);
  const PhaseTimer before = loop.timer();
  const std::uint64_t first_step = loop.state().step.dem_step;
  const parallel::Communicator& comm = loop.state().comm;
  comm.reset_traffic();
  const auto start = std::chrono::steady_clock::now();
  loop.advance(steps);
  const parallel::TrafficCount traffic = comm.traffic();
  // Over ranks: the slowest rank's time, every rank's particles and contacts, rank 0's phases.
  const double seconds = comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  const auto split = split_since(loop.timer(), before, seconds);
  const auto& state = loop.state();
  const double n = comm.sum(static_cast<double>(state.particles.size()));
  const double touching = comm.sum(static_cast<double>(dem::touching_contacts(state).size()));
  const double z = n > 0 ? 2.0 * touching / n : 0.0;
  const double substeps = static_cast<double>(state.step.dem_step - first_step);
  const double messages = comm.sum(static_cast<double>(traffic.messages)) / comm.size() / substeps;
  const double bytes = comm.sum(static_cast<double>(traffic.bytes)) / comm.size() / substeps;
  const double collectives = static_cast<double>(traffic.collectives) / substeps;
  const double memory = comm.sum(static_cast<double>(peak_memory_bytes()));
  if (comm.is_root())
    std::cout << fmt::format(
        "BENCH particles={:.0f} steps={:.0f} seconds={:.3f} particle_steps_per_s={:.4g} bytes_per_particle={:.0f} "
        "neighbour_s={:.3f} contact_s={:.3f} integration_s={:.3f} fluid_s={:.3f} coupling_s={:.3f} other_s={:.3f} "
        "neighbour_builds={} Z={:.3f} threads={} ranks={} messages_per_rank_step={:.1f} bytes_per_rank_step={:.0f} "
        "collectives_per_step={:.2f}\n",
        n, substeps, seconds, n * substeps / seconds, memory / n, split.neighbour, split.contact, split.integration,
        split.fluid, split.coupling, split.other, loop.neighbour_builds(), z, loop.threads().threads, comm.size(),
        messages, bytes, collectives);
  loop.finalize();
  fs::remove_all(scratch);
  return exit_ok;
}

}  // namespace

int bench_command(const std::vector<std::string>& args) {
  po::options_description opts(
      "usage: quicksand bench CASE.json [--warmup N] [--steps M] [--set ...]\n\n"
      "Runs N untimed fluid steps, then times M more, and prints one BENCH line: particle-steps per\n"
      "second, peak memory per particle, the time in neighbour search, contact forces, integration,\n"
      "the fluid solver, the particle-grid coupling and the rest, the neighbour-list builds, and the final mean coordination number (centre\n"
      "distance < r_i + r_j, walls excluded: the proof of equal work beside the peers). Probes and\n"
      "writers of the case run too; for a clean figure leave them out.\n\noptions");
  opts.add_options()("help,h", "show this help")("warmup", po::value<std::string>()->default_value("2000"),
                                                 "untimed fluid steps first")(
      "steps", po::value<std::string>()->default_value("10000"), "timed fluid steps (at most 1e9)")(
      "set", po::value<std::vector<std::string>>()->composing(), "override a value: /json/pointer=VALUE; repeatable");
  const int code = guarded([&] {
    const auto parsed = parse_arguments(args, opts, "case", 1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    if (!vm.count("case")) throw po::error("missing the case file: quicksand bench CASE.json");
    const std::uint64_t most_steps = 1'000'000'000;  // a day at 10 us a step: beyond it, a typo
    const auto warmup = *count_option(vm, "warmup", 0, most_steps), steps = *count_option(vm, "steps", 1, most_steps);
    return bench(vm["case"].as<std::string>(), set_values(vm), warmup, steps);
  });
  if (code != exit_ok) stop_every_rank(code);  // over MPI ranks the others may be waiting for this one
  return code;
}

}  // namespace quicksand::cli
