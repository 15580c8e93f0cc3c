// parallel::choose_threads (docs/parallel.md): /run/threads wins, then the first value of
// OMP_NUM_THREADS when it is a positive integer, then the CPUs of the affinity mask.
#include <gtest/gtest.h>
#include <sched.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "quicksand/parallel/threads.hpp"

namespace quicksand::parallel {
namespace {

// Sets OMP_NUM_THREADS for one test and puts the old value back.
class OmpNumThreads {
 public:
  explicit OmpNumThreads(const char* value) {
    if (const char* old = std::getenv("OMP_NUM_THREADS")) old_ = old;
    if (value)
      ::setenv("OMP_NUM_THREADS", value, 1);
    else
      ::unsetenv("OMP_NUM_THREADS");
  }
  ~OmpNumThreads() {
    if (old_)
      ::setenv("OMP_NUM_THREADS", old_->c_str(), 1);
    else
      ::unsetenv("OMP_NUM_THREADS");
  }

 private:
  std::optional<std::string> old_;
};

std::size_t affinity_cpus() {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  EXPECT_EQ(::sched_getaffinity(0, sizeof mask, &mask), 0);
  return static_cast<std::size_t>(CPU_COUNT(&mask));
}

TEST(ThreadChoice, TheCasesCountWinsOverTheEnvironment) {
  OmpNumThreads env("5");
  const ThreadChoice c = choose_threads(3);
  EXPECT_EQ(c.threads, 3u);
  EXPECT_EQ(c.source, "/run/threads");
}

TEST(ThreadChoice, OmpNumThreadsGivesTheCountWhenTheCaseSaysZero) {
  OmpNumThreads env("4,2");  // nested levels: the first is the outer team
  const ThreadChoice c = choose_threads(0);
  EXPECT_EQ(c.threads, 4u);
  EXPECT_EQ(c.source, "OMP_NUM_THREADS");
}

TEST(ThreadChoice, WithoutAUsableOmpNumThreadsEveryCpuOfTheAffinityMaskIsUsed) {
  for (const char* value : {static_cast<const char*>(nullptr), "", "0", "-2", "two", "99999999"}) {
    OmpNumThreads env(value);
    const ThreadChoice c = choose_threads(0);
    EXPECT_EQ(c.threads, affinity_cpus()) << (value ? value : "(unset)");
    EXPECT_EQ(c.source, "cores available");
    EXPECT_EQ(c.cores_available, affinity_cpus());
  }
}

TEST(ThreadChoice, UseThreadsSetsTheTeamOfTheParallelLoops) {
  use_threads(3);
  EXPECT_EQ(threads_in_use(), 3u);
  use_threads(1);
  EXPECT_EQ(threads_in_use(), 1u);
}

TEST(ThreadChoice, SharesAreContiguousAndCoverTheRange) {
  // Outside a parallel region the caller is the whole team.
  EXPECT_EQ(my_share(10), std::make_pair(std::size_t{0}, std::size_t{10}));
  std::size_t covered[3] = {};
#pragma omp parallel num_threads(3)
  {
    const auto [first, last] = my_share(10);
    covered[my_thread()] = last - first;
    EXPECT_EQ(first, 10 * my_thread() / 3);
  }
  EXPECT_EQ(covered[0] + covered[1] + covered[2], 10u);
}

}  // namespace
}  // namespace quicksand::parallel
