// Checkpoint and restart through the CLI: a run resumed from a checkpoint ends bitwise equal to
// the uninterrupted run, across neighbour rebuilds, a reordering, sliding contacts and a moving
// plate; a checkpoint of another format version or another case is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Six touching layers of 5 x 5 spheres in a periodic box: a fixed bottom plate, a top plate
// driven slowly along x and free along z. Contacts stick and slide, so the tangential springs
// carry real history (a gentle start matters: in a bed that starts overlapped every contact
// slides and its spring is reset each step, and a restart that recomputed the forces, the bug
// this test must catch, went unnoticed). A small skin and reordering every other build make
// rebuilds and reorderings frequent.
json sheared_bed(double duration) {
  const double d = Glass::diameter;
  json particles = json::array();
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j)
        particles.push_back({{"position", {d * (i + 0.5) + 0.05 * d * (k % 2), d * (j + 0.5), d * (0.5 + k)}},
                             {"diameter", d},
                             {"material", "glass"}});
  json c = contact_case(particles, 0.5, 0.5, {{"type", "hertz_mindlin"}}, duration);
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {5 * d, 5 * d, 10 * d}}, {"periodic", {true, true, false}}};
  c["run"]["gravity"] = {0, 0, -9.81};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}, {"skin_fraction", 0.002}, {"reorder_every", 2}};
  c["run"]["checkpoint"] = {{"every", duration / 2}, {"at_end", true}};
  c["plates"] = {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, 0}}, {"upper", {1, 1, 0.6 * d}}}}},
                 {{"name", "top"},
                  {"region", {{"lower", {-1, -1, 5.3 * d}}, {"upper", {1, 1, 1}}}},
                  {"free_axes", {false, false, true}},
                  {"velocity", {0.001, 0, 0}}}};
  c["probes"] = {{{"type", "plates"}, {"every", duration / 4}}};
  return c;
}

std::string bytes(const fs::path& file) { return read_file(file); }

double builds(const fs::path& out) {
  return json::parse(read_file(out / "resolved.json"))["provenance"]["derived"]["neighbour_builds"].get<double>();
}

TEST(Checkpoint, ARestartedRunEndsBitwiseEqualToTheUninterruptedOne) {
  const double duration = 0.004;  // ~1500 steps
  TempDir dir("checkpoint");
  const auto whole = run_case(dir, "whole", sheared_bed(duration));
  const auto half = run_case(dir, "half", sheared_bed(duration / 2));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(whole / "checkpoints")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 2u) << "one at half time, one at the end ('every' and 'at_end' write the same file)";
  const fs::path middle = files[0], end = files.back();

  dir.write("resume.json", sheared_bed(duration));
  const auto o = run_shell(cli() + " run resume.json --output resumed --restart " + middle.string(), dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const fs::path resumed_end = dir.path() / "resumed" / "checkpoints" / end.filename();
  ASSERT_TRUE(fs::exists(resumed_end));
  // Every array of the state, the contact history and the neighbour lists: byte for byte.
  EXPECT_TRUE(bytes(resumed_end) == bytes(end)) << "the resumed run's final state differs";
  // What happened between the checkpoint and the end: at least two rebuilds, so a reordering.
  EXPECT_GE(builds(whole) - builds(half), 2);
  EXPECT_EQ(builds(dir.path() / "resumed"), builds(whole));
}

// The contact plugin evaluates blocks of pairs with AVX2 where the processor has it (chosen at run
// time) and one pair after another otherwise; without FMA both must give the same bits, so
// results do not depend on the machine's vector unit. Skipped where there is no AVX2.
TEST(Checkpoint, TheAvx2ContactPathEndsBitwiseEqualToTheScalarOne) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this processor: one path only";
  const double duration = 0.002;
  TempDir dir("simd");
  dir.write("bed.json", sheared_bed(duration));
  for (const std::string& prefix : {std::string(), std::string("QUICKSAND_NO_AVX2=1 ")}) {
    const auto o = run_shell(prefix + cli() + " run bed.json --output " + (prefix.empty() ? "avx2" : "scalar"), dir.path());
    ASSERT_EQ(o.exit_code, 0) << o.err;
  }
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path() / "avx2" / "checkpoints")) names.push_back(e.path().filename());
  ASSERT_FALSE(names.empty());
  for (const auto& name : names)
    EXPECT_TRUE(bytes(dir.path() / "avx2" / "checkpoints" / name) == bytes(dir.path() / "scalar" / "checkpoints" / name))
        << name << ": the two contact paths disagree";
}

TEST(Checkpoint, AnotherFormatVersionIsRefused) {
  TempDir dir("checkpoint");
  const auto out = run_case(dir, "bed", sheared_bed(0.0004));
  fs::path file;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) file = e.path();
  std::string data = bytes(file);
  const std::uint32_t old_version = 0;
  data.replace(8, sizeof old_version, reinterpret_cast<const char*>(&old_version), sizeof old_version);
  std::ofstream(dir.path() / "old.qsc", std::ios::binary) << data;
  const auto o = run_shell(cli() + " run bed.json --output again --restart old.qsc", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "config error: --restart old.qsc at /\n"
            "  cannot resume from this checkpoint\n"
            "  the checkpoint has format version 0; this quicksand reads version 5 only\n"
            "  rerun the case from its start with this quicksand, or resume it with the quicksand that wrote it\n");
  EXPECT_FALSE(fs::exists(dir.path() / "again"));
}

TEST(Checkpoint, ACheckpointOfAnotherCaseIsRefused) {
  TempDir dir("checkpoint");
  const auto out = run_case(dir, "bed", sheared_bed(0.0004));
  fs::path file;
  for (const auto& e : fs::directory_iterator(out / "checkpoints")) file = e.path();
  json other = sheared_bed(0.0004);
  other["materials"]["glass"]["youngs_modulus"] = 2e8;
  dir.write("other.json", other);
  const auto o = run_shell(cli() + " run other.json --restart " + file.string(), dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("the checkpoint was written by a case with other materials"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace quicksand::test
