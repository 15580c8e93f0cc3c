#include "quicksand/parallel/threads.hpp"

#include <sched.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace quicksand::parallel {

std::size_t cores_available() {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (::sched_getaffinity(0, sizeof(mask), &mask) == 0) {
    const int n = CPU_COUNT(&mask);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  const long online = ::sysconf(_SC_NPROCESSORS_ONLN);
  return online > 0 ? static_cast<std::size_t>(online) : 1;
}

namespace {
// The first entry of OMP_NUM_THREADS ("4" or "4,2" for nested levels), 0 when absent or not a
// positive integer (OpenMP ignores such a value too).
std::size_t omp_num_threads_variable() {
  const char* text = std::getenv("OMP_NUM_THREADS");
  if (!text) return 0;
  const std::string value(text);
  const std::string first = value.substr(0, value.find(','));
  if (first.empty() || first.size() > 6 || first.find_first_not_of("0123456789") != std::string::npos) return 0;
  return static_cast<std::size_t>(std::stoul(first));
}
}  // namespace

std::size_t threshold() {
  static const std::size_t value = [] {
    const char* text = std::getenv("QUICKSAND_PARALLEL_THRESHOLD");
    if (!text) return std::size_t{2048};
    const std::string v(text);
    if (v.empty() || v.size() > 12 || v.find_first_not_of("0123456789") != std::string::npos) return std::size_t{2048};
    return static_cast<std::size_t>(std::stoull(v));
  }();
  return value;
}

ThreadChoice choose_threads(std::size_t requested) {
  ThreadChoice c;
  c.cores_available = cores_available();
  if (requested > 0) {
    c.threads = requested, c.source = "/run/threads";
  } else if (const std::size_t env = omp_num_threads_variable(); env > 0) {
    c.threads = env, c.source = "OMP_NUM_THREADS";
  } else {
    c.threads = c.cores_available, c.source = "cores available";
  }
#ifndef _OPENMP
  c.threads = 1, c.source = "a build without OpenMP";
#endif
  return c;
}

std::pair<std::size_t, std::size_t> my_share(std::size_t n) {
#ifdef _OPENMP
  const auto t = static_cast<std::size_t>(omp_get_thread_num()), threads = static_cast<std::size_t>(omp_get_num_threads());
#else
  const std::size_t t = 0, threads = 1;
#endif
  return {n * t / threads, n * (t + 1) / threads};
}

std::size_t my_thread() {
#ifdef _OPENMP
  return static_cast<std::size_t>(omp_get_thread_num());
#else
  return 0;
#endif
}

std::size_t team_size() {
#ifdef _OPENMP
  return static_cast<std::size_t>(omp_get_num_threads());
#else
  return 1;
#endif
}

void use_threads(std::size_t threads) {
#ifdef _OPENMP
  omp_set_num_threads(static_cast<int>(threads < 1 ? 1 : threads));
#else
  (void)threads;
#endif
}

std::size_t threads_in_use() {
#ifdef _OPENMP
  return static_cast<std::size_t>(omp_get_max_threads());
#else
  return 1;
#endif
}

}  // namespace quicksand::parallel
