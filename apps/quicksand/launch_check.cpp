#include "launch_check.hpp"

#include <fmt/format.h>

#include "quicksand/parallel/communicator.hpp"

namespace quicksand::cli {

std::optional<std::string> refused_parallel_launch(const std::string& command) {
  const auto [n, name] = parallel::launched_processes();
  if (n > 1) {
    if (command == "study")
      return fmt::format(
          "this process is one of {} started together ({}={}): quicksand study runs as one process and starts "
          "its cases itself\n  run the study as one process (its cases share the cores: --jobs, --threads)", n, name, n);
    if (parallel::mpi_built()) return std::nullopt;  // run and bench split the case over the ranks
    return fmt::format(
        "this process is one of {} started together ({}={}), and this quicksand runs a case in one process: "
        "{} copies would each run the whole case into the same output folder\n"
        "  run it as one process (it uses the machine's cores through threads: /run/threads, docs/parallel.md); "
        "this build has no MPI domain decomposition (it was built without MPI: install libopenmpi-dev and rebuild, "
        "docs/parallel.md)",
        n, name, n, n);
  }
  return std::nullopt;
}

}  // namespace quicksand::cli
