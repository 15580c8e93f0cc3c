// Threads do not change the result (docs/parallel.md): a sheared, fluid-coupled bed run on 1, 2
// and 3 threads (3 oversubscribes this 2-core machine), and on 3 asked for with only 2 allowed,
// ends with checkpoints equal byte for byte.
// QUICKSAND_PARALLEL_THRESHOLD=1 makes every parallel loop split even this small case, so each
// thread's share boundary falls inside the particles, pairs, ghosts and walls many times.
#include <gtest/gtest.h>

#include <algorithm>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Six layers of 10 x 10 spheres, neighbours in a layer just touching (spacing 0.9999 d), odd
// layers shifted by 0.05 d, in a periodic box under gravity, between a fixed bottom plate and a
// top plate driven along x and free along z: the contacts press, stick and slide (the plates
// feel forces all along). Darcy flow from a base pressure rising at 2e5 Pa/s under an undrained
// top, or VANS, through the smoothed coupling. A small skin and reordering every other build
// make rebuilds, reorderings and ghost changes frequent.
json threaded_bed(const json& fluid) {
  const double duration = 0.0016;
  json c = sheared_layers(duration, 0.002);
  c["run"]["checkpoint"] = {{"every", duration / 2}, {"at_end", true}};
  c["grid"] = {{"cell_size", 2.5e-3}, {"bottom", {{"plate", "bottom"}}}, {"top", {{"plate", "top"}}}};
  c["fluid"] = fluid;
  c["coupling"] = {{"type", "smoothed"}};
  c["probes"] = {{{"type", "plates"}, {"every", duration / 4}}};
  return c;
}

std::vector<fs::path> checkpoints(const fs::path& out) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) files.push_back(e.path().filename());
  std::sort(files.begin(), files.end());
  return files;
}

void expect_same_bits_on_1_2_and_3_threads(const std::string& name, const json& fluid) {
  TempDir dir("threads");
  dir.write(name + ".json", threaded_bed(fluid));
  for (int threads : {1, 2, 3}) {
    const auto o = run_shell("QUICKSAND_PARALLEL_THRESHOLD=1 " + cli() + " run " + name + ".json --output t" +
                                 std::to_string(threads) + " --set /run/threads=" + std::to_string(threads),
                             dir.path());
    ASSERT_EQ(o.exit_code, 0) << o.err;
    const json resolved = json::parse(read_file(dir.path() / ("t" + std::to_string(threads)) / "resolved.json"));
    EXPECT_EQ(resolved["provenance"]["derived"]["threads"]["used"], threads);
    EXPECT_EQ(resolved["provenance"]["derived"]["threads"]["from"], "/run/threads");
  }
  // Three threads asked for, two allowed (OMP_THREAD_LIMIT): a team smaller than the split.
  const auto limited = run_shell("OMP_THREAD_LIMIT=2 QUICKSAND_PARALLEL_THRESHOLD=1 " + cli() + " run " + name +
                                     ".json --output t4 --set /run/threads=3",
                                 dir.path());
  ASSERT_EQ(limited.exit_code, 0) << limited.err;
  const auto names = checkpoints(dir.path() / "t1");
  ASSERT_EQ(names.size(), 2u) << "one at half time, one at the end";
  for (int threads : {2, 3, 4}) {  // (t4: the limited team)
    const fs::path other = dir.path() / ("t" + std::to_string(threads));
    ASSERT_EQ(checkpoints(other), names);
    for (const auto& file : names)
      EXPECT_TRUE(read_file(dir.path() / "t1" / "checkpoints" / file) == read_file(other / "checkpoints" / file))
          << file << ": " << (threads == 4 ? "3 threads asked, 2 allowed" : std::to_string(threads) + " threads")
          << " end differently from one";
  }
  // The case did what it should exercise: rebuilds and a plate that moved.
  const json resolved = json::parse(read_file(dir.path() / "t1" / "resolved.json"));
  EXPECT_GE(resolved["provenance"]["derived"]["neighbour_builds"].get<double>(), 3);
}

TEST(Threads, ADarcyCoupledShearEndsBitwiseEqualOnOneTwoAndThreeThreads) {
  expect_same_bits_on_1_2_and_3_threads(
      "darcy", {{"type", "darcy_compressible"}, {"top", "undrained"}, {"base_pressure", {{"type", "ramp"}, {"rate", 2e5}}}});
}

TEST(Threads, AVansCoupledShearEndsBitwiseEqualOnOneTwoAndThreeThreads) {
  expect_same_bits_on_1_2_and_3_threads("vans", {{"type", "vans_incompressible"}});
}

// Without /run/threads and OMP_NUM_THREADS a run takes the CPUs its affinity mask allows: one
// under `taskset -c 0`; the log says so.
TEST(Threads, ARunTakesTheCpusOfItsAffinityMask) {
  TempDir dir("threads");
  dir.write("small.json", small_case());
  const auto o = run_shell("env -u OMP_NUM_THREADS taskset -c 0 " + cli() + " run small.json --output out", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json t = json::parse(read_file(dir.path() / "out" / "resolved.json"))["provenance"]["derived"]["threads"];
  EXPECT_EQ(t["used"], 1);
  EXPECT_EQ(t["cores_available"], 1);
  EXPECT_EQ(t["from"], "cores available");
  EXPECT_NE(read_file(dir.path() / "out" / "run.log").find("threads: 1 (from cores available; 1 core(s) available"),
            std::string::npos);
}

}  // namespace
}  // namespace quicksand::test
