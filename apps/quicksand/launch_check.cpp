#include "launch_check.hpp"

#include <cstdlib>

#include <fmt/format.h>

#include "quicksand/parallel/communicator.hpp"

namespace quicksand::cli {

namespace {
// The value of `name` when it is a whole number above 1, else 0.
long processes_in(const char* name) {
  const char* text = std::getenv(name);
  if (!text || !*text) return 0;
  char* end = nullptr;
  const long n = std::strtol(text, &end, 10);
  return (*end == '\0' && n > 1) ? n : 0;
}
}  // namespace

std::optional<std::string> refused_parallel_launch(const std::string& command) {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const long n = processes_in(name);
    if (n == 0) continue;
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
