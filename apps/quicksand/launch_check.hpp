#pragma once
#include <optional>
#include <string>

namespace quicksand::cli {

/// Why this process must not run a case: it was started as one of several processes of a
/// parallel launcher (mpirun, mpiexec, or srun of an MPI program: OMPI_COMM_WORLD_SIZE or
/// PMI_SIZE above 1), and this quicksand runs one process per case, so the copies
/// would each run the whole case into the same folder. Empty when the launch is fine (no
/// launcher, or one process).
std::optional<std::string> refused_parallel_launch();

}  // namespace quicksand::cli
