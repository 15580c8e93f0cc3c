// A quicksand without MPI started as several processes of a parallel launcher (mpirun, or srun
// of an MPI program) refuses to run: the copies would each run the whole case into one folder.
// A study is refused in either build (it starts its cases itself). The launcher is simulated by
// the variables it sets (OpenMPI: OMPI_COMM_WORLD_SIZE; MPICH and Slurm's PMI: PMI_SIZE), so the
// test needs no MPI installed; an MPI build's real runs over ranks are tests/analytic/ranks_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;

bool mpi_build() {
  const TempDir here("launch");  // run_shell keeps its output in the folder: one of its own
  return run_shell(cli() + " --version", here.path()).out.find("MPI domain decomposition: on") != std::string::npos;
}

TEST(Launch, AStudyAsSeveralLauncherProcessesIsRefused) {
  TempDir dir("launch");
  const auto o = run_shell("OMPI_COMM_WORLD_SIZE=4 OMPI_COMM_WORLD_RANK=1 " + cli() + " study none.json", dir.path());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("quicksand study runs as one process and starts its cases itself"), std::string::npos) << o.err;
}

TEST(Launch, SeveralLauncherProcessesAreRefusedBeforeAnythingIsWritten) {
  if (mpi_build()) GTEST_SKIP() << "an MPI build runs them over the ranks (tests/analytic/ranks_test.cpp)";
  TempDir dir("launch");
  dir.write("small.json", small_case());
  for (const std::string env : {"OMPI_COMM_WORLD_SIZE=4 OMPI_COMM_WORLD_RANK=1", "PMI_SIZE=2 PMI_RANK=0"}) {
    for (const std::string command : {"run small.json --output out", "bench small.json --steps 10"}) {
      const auto o = run_shell(env + " " + cli() + " " + command, dir.path());
      EXPECT_EQ(o.exit_code, 1) << env << " " << command;
      EXPECT_NE(o.err.find("usage error: this process is one of "), std::string::npos) << o.err;
      EXPECT_NE(o.err.find("copies would each run the whole case into the same output folder"), std::string::npos);
      EXPECT_NE(o.err.find("run it as one process"), std::string::npos);
    }
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

TEST(Launch, OneLauncherProcessRunsAsUsual) {
  TempDir dir("launch");
  dir.write("small.json", small_case());
  const auto o = run_shell("OMPI_COMM_WORLD_SIZE=1 OMPI_COMM_WORLD_RANK=0 " + cli() + " run small.json --output out", dir.path());
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "resolved.json"));
}

}  // namespace
}  // namespace quicksand::test
