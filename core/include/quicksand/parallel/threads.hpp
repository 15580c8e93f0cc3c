#pragma once
#include <cstddef>
#include <string>
#include <utility>

namespace quicksand::parallel {

/// Loops over fewer items than this run on one thread: waking the threads costs a few
/// microseconds, more than such a loop saves. Larger loops are split in the same contiguous
/// ranges in every phase (my_share()), so that a thread mostly reads what it wrote: on the
/// 2-core machine of docs/benchmarks.md, element-wise loops left on one thread while the
/// contact pass ran on two made the step slower, each core then reading lines the other wrote.
/// It decides only who computes, never what. 2048, or the environment variable
/// QUICKSAND_PARALLEL_THRESHOLD (read once: a switch for the tests, which set 1 so that even
/// a small case splits every loop).
std::size_t threshold();

/// How many threads a run uses and where the number came from (docs/parallel.md).
struct ThreadChoice {
  std::size_t threads = 1;          ///< threads the run's parallel loops use
  std::size_t cores_available = 1;  ///< CPUs in the process's affinity mask
  std::string source;               ///< "/run/threads", "OMP_NUM_THREADS" or "cores available"
};

/// CPUs this process may run on (its sched_getaffinity mask; the online CPUs where the mask
/// cannot be read), at least 1.
std::size_t cores_available();

/// The thread count for a case: `requested` when it is not 0 (the case's /run/threads), else
/// the first value of OMP_NUM_THREADS when it is a positive integer, else cores_available().
ThreadChoice choose_threads(std::size_t requested);

/// The calling thread's share [first, last) of `n` items split in contiguous, nearly equal
/// ranges among the threads of the current parallel region ({0, n} outside one).
std::pair<std::size_t, std::size_t> my_share(std::size_t n);

/// The calling thread's number in the current parallel region (0 outside one).
std::size_t my_thread();

/// The number of threads in the current parallel region (1 outside one).
std::size_t team_size();

/// Makes the parallel loops of this process use `threads` threads (omp_set_num_threads).
void use_threads(std::size_t threads);

/// The threads the parallel loops use now (1 in a build without OpenMP).
std::size_t threads_in_use();

}  // namespace quicksand::parallel
