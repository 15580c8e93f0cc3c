#pragma once
#include <functional>

namespace quicksand::cli {

/// Exit codes of the quicksand CLI.
enum ExitCode : int {
  exit_ok = 0,
  exit_usage = 1,      ///< bad command line (unknown option, missing argument)
  exit_config = 2,     ///< the case was refused before anything ran; nothing was written
  exit_diverged = 3,   ///< the run blew up; what it wrote is kept, with a diagnostic
  exit_plugin = 4,     ///< a plugin could not be loaded
  exit_failure = 5,    ///< anything else (an output that could not be written, an internal error)
  exit_interrupted = 6,  ///< ended by SIGINT, SIGTERM or SIGHUP; what it wrote is kept and it can resume
};

/// Runs `body`, turning each kind of error into its message on stderr and its exit code.
int guarded(const std::function<int()>& body);
/// In a run over several MPI ranks, stops every rank with `code` (MPI_Abort); in one process,
/// returns.
void stop_every_rank(int code);

}  // namespace quicksand::cli
