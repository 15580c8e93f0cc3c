#pragma once
#include <optional>
#include <string>

namespace quicksand::cli {

/// Why this process must not run `command` (run, bench, study): it was started as one of
/// several processes of a parallel launcher (mpirun, mpiexec, or srun of an MPI program:
/// parallel::launched_processes() above 1) and either this build has no MPI (the copies would
/// each run the whole case into the same folder) or the command is a study (which starts its
/// cases itself). Empty when the launch is fine: no launcher, one process, or run and bench of
/// an MPI build (which split the case over the ranks).
std::optional<std::string> refused_parallel_launch(const std::string& command);

}  // namespace quicksand::cli
