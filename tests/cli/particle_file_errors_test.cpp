// Particle files (source.lammps_data and source.csv) are refused, not trusted: numbers that are
// not wholly finite numbers, sizes that are not positive, duplicate ids, spheres outside the
// domain or behind a wall, coincident centres and large overlaps, each at file:line with the
// value (exit 2, nothing written); smaller overlaps are warned with a count. A path that is not
// a regular file, or a file beyond the size limit, is refused at once.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A 10 mm box closed by a floor at z = 0, the spheres from `source`.
json file_case(const json& source) {
  json c = small_case();
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {0.01, 0.01, 0.01}}};
  c["walls"] = {{{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "glass"}}};
  c["sources"] = {source};
  return c;
}

// Three 1 mm glass spheres side by side, 2 mm apart, in LAMMPS form; `atoms` replaces their lines.
std::string lammps(const std::string& atoms = "1 1 0.001 2500 0.002 0.005 0.001\n"
                                              "2 1 0.001 2500 0.004 0.005 0.001\n"
                                              "3 1 0.001 2500 0.006 0.005 0.001\n") {
  return "spheres\n\n3 atoms\n1 atom types\n\nAtoms # sphere\n\n" + atoms;  // atoms from line 8
}

struct Checked {
  Outcome outcome;
  std::string file;  // the data file's path as the messages give it
};

// `validate` and `run` of the case reading `text` as `name`; both must agree.
Checked check(const std::string& name, const std::string& text, const std::string& type = "lammps_data") {
  TempDir dir("particle_files");
  std::ofstream(dir.path() / name) << text;
  dir.write("case.json", file_case({{"type", type}, {"file", name}, {"material", "glass"}}));
  Checked c{run_shell(cli() + " validate case.json", dir.path()), (dir.path() / name).string()};
  const Outcome run = run_shell(cli() + " run case.json --output out", dir.path());
  EXPECT_EQ(run.exit_code, c.outcome.exit_code);
  if (run.exit_code == 2) {
    EXPECT_EQ(run.err, c.outcome.err);
    EXPECT_FALSE(fs::exists(dir.path() / "out")) << "a refused case must write nothing";
  }
  return c;
}

const std::string where = "config error: case.json at /sources/0/file\n  ";
const std::string atoms_form = "  expected a LAMMPS data file with an Atoms section of lines: id type diameter density x y z\n";
const std::string csv_form =
    "  expected a header row with x, y, z, diameter (and optionally vx, vy, vz), then one sphere per row\n";

void expect_refused(const Checked& c, const std::string& message) {
  EXPECT_EQ(c.outcome.exit_code, 2);
  EXPECT_EQ(c.outcome.err, message);
}

TEST(ParticleFiles, AnHonestFileIsRead) {
  const auto c = check("bed.data", lammps());
  EXPECT_EQ(c.outcome.exit_code, 0) << c.outcome.err;
  EXPECT_EQ(c.outcome.err, "");
}

TEST(ParticleFiles, NumbersMustBeWhollyFiniteNumbers) {
  const std::string second = "2 1 0.001 2500 0.004 0.005 0.001\n", third = "3 1 0.001 2500 0.006 0.005 0.001\n";
  auto c = check("bed.data", lammps("1 1 1.0e-3abc 2500 0.002 0.005 0.001\n" + second + third));
  expect_refused(c, where + c.file + ":8: the diameter is \"1.0e-3abc\", not a finite number\n" + atoms_form);
  c = check("bed.data", lammps("1 1 0.001 2500 nan 0.005 0.001\n" + second + third));
  expect_refused(c, where + c.file + ":8: x is \"nan\", not a finite number\n" + atoms_form);
  c = check("bed.data", lammps(second + "1 1 0.001 2500 0.002 inf 0.001\n" + third));
  expect_refused(c, where + c.file + ":9: y is \"inf\", not a finite number\n" + atoms_form);
  c = check("bed.data", lammps() + "\nVelocities\n\n1 0 0 0 0 0 0\n2 0 1e400 0 0 0 0\n3 0 0 0 0 0 0\n");
  expect_refused(c, where + c.file + ":15: vy is \"1e400\", not a finite number\n  a Velocities line is \"id vx vy vz wx wy wz\"\n");
  c = check("spheres.csv", "x,y,z,diameter\n0.002,0.005,0.001,0.001\n0.004,0.005,0.001x,0.001\n", "csv");
  expect_refused(c, where + c.file + ":3: z is \"0.001x\", not a finite number\n" + csv_form);
}

TEST(ParticleFiles, SizesMustBePositive) {
  auto c = check("bed.data", lammps("1 1 0.001 2500 0.002 0.005 0.001\n2 1 -0.001 2500 0.004 0.005 0.001\n"
                                    "3 1 0.001 2500 0.006 0.005 0.001\n"));
  expect_refused(c, where + c.file + ":9: the diameter is -0.001 m, not positive\n" + atoms_form);
  c = check("bed.data", lammps("1 1 0.001 2500 0.002 0.005 0.001\n2 1 0.001 2500 0.004 0.005 0.001\n"
                               "3 1 0.001 0 0.006 0.005 0.001\n"));
  expect_refused(c, where + c.file + ":10: the density is 0 kg/m^3, not positive\n" + atoms_form);
  c = check("spheres.csv", "x,y,z,diameter\n0.002,0.005,0.001,0\n", "csv");
  expect_refused(c, where + c.file + ":2: the diameter is 0 m, not positive\n" + csv_form);
}

TEST(ParticleFiles, DuplicateIdsAreRefused) {
  auto c = check("bed.data", lammps("1 1 0.001 2500 0.002 0.005 0.001\n2 1 0.001 2500 0.004 0.005 0.001\n"
                                    "1 1 0.001 2500 0.006 0.005 0.001\n"));
  expect_refused(c, where + c.file + ":10: atom id 1 is also the id of line 8\n  every atom needs its own id\n");
  c = check("spheres.csv", "id,x,y,z,diameter\n7,0.002,0.005,0.001,0.001\n7,0.004,0.005,0.001,0.001\n", "csv");
  expect_refused(c, where + c.file + ":3: id 7 is also the id of line 2\n  every sphere needs its own id\n");
}

TEST(ParticleFiles, SpheresOutsideTheDomainOrBehindAWallAreRefused) {
  auto c = check("bed.data", lammps("1 1 0.001 2500 0.002 0.005 0.001\n2 1 0.001 2500 0.004 0.005 0.001\n"
                                    "3 1 0.001 2500 0.012 0.005 0.001\n"));
  expect_refused(c, where + c.file +
                        ":10: the sphere's centre x = 0.012 m lies outside the domain, 0 to 0.01 m\n"
                        "  move the sphere inside /domain, or widen /domain\n");
  c = check("spheres.csv", "x,y,z,diameter\n0.002,0.005,0.001,0.001\n0.004,0.005,-0.0005,0.001\n", "csv");
  expect_refused(c, where + c.file +
                        ":3: the sphere's centre z = -0.0005 m lies outside the domain, 0 to 0.01 m\n"
                        "  move the sphere inside /domain, or widen /domain\n");
}

TEST(ParticleFiles, ASphereBehindAWallIsRefused) {
  TempDir dir("particle_files");
  std::ofstream(dir.path() / "spheres.csv") << "x,y,z,diameter\n0.002,0.005,0.003,0.001\n0.004,0.005,0.0015,0.001\n";
  json c = file_case({{"type", "csv"}, {"file", "spheres.csv"}, {"material", "glass"}});
  c["walls"][0]["point"] = {0, 0, 0.002};  // the floor raised to 2 mm: the second sphere lies under it
  dir.write("case.json", c);
  const auto o = run_shell(cli() + " validate case.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, where + (dir.path() / "spheres.csv").string() +
                       ":3: the sphere's centre (0.004, 0.005, 0.0015) lies 0.0005 m behind wall 0\n"
                       "  a sphere must start on the side of a wall that its normal points to\n");
}

TEST(ParticleFiles, CoincidentCentresAndLargeOverlapsAreRefused) {
  auto c = check("bed.data", lammps("1 1 0.001 2500 0.002 0.005 0.001\n2 1 0.001 2500 0.004 0.005 0.001\n"
                                    "3 1 0.001 2500 0.002 0.005 0.001\n"));
  expect_refused(c, where + c.file +
                        ":10: the sphere has the same centre as the one of line 8 (0.002, 0.005, 0.001)\n"
                        "  two spheres cannot share a centre: remove one\n");
  // Centres 0.7 mm apart: an overlap of 0.3 of the diameter, above the 0.2 allowed.
  c = check("bed.data", lammps("1 1 0.001 2500 0.002 0.005 0.001\n2 1 0.001 2500 0.0027 0.005 0.001\n"
                               "3 1 0.001 2500 0.006 0.005 0.001\n"));
  expect_refused(c, where + c.file +
                        ":9: the sphere overlaps the one of line 8 by 0.3 of the smaller diameter\n"
                        "  at most 0.2 is allowed (Hertz contact needs small overlaps): are the units metres, and the "
                        "diameter column diameters?\n");
}

// Overlaps of 5 % and 7 % (centres 0.95 and 0.93 mm apart) are above the 1 % warning, below the
// 20 % refusal: the case runs, with one warning counting the two pairs and naming the larger.
TEST(ParticleFiles, SmallOverlapsAreWarnedWithACount) {
  TempDir dir("particle_files");
  std::ofstream(dir.path() / "bed.data") << lammps("1 1 0.001 2500 0.002 0.005 0.001\n2 1 0.001 2500 0.00295 0.005 0.001\n"
                                                   "3 1 0.001 2500 0.00388 0.005 0.001\n");
  dir.write("case.json", file_case({{"type", "lammps_data"}, {"file", "bed.data"}, {"material", "glass"}}));
  const auto o = run_shell(cli() + " validate case.json", dir.path());
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find((dir.path() / "bed.data").string() +
                       ": 2 pairs of spheres overlap by more than 0.01 of the smaller diameter (the largest 0.07, lines 9 and 10)"),
            std::string::npos)
      << o.err;
}

TEST(ParticleFiles, APathThatIsNotARegularFileIsRefusedAtOnce) {
  TempDir dir("particle_files");
  fs::create_directories(dir.path() / "folder");
  ASSERT_EQ(mkfifo((dir.path() / "pipe").c_str(), 0600), 0);
  for (const std::string& path : {std::string("/dev/zero"), (dir.path() / "folder").string(), (dir.path() / "pipe").string()}) {
    dir.write("case.json", file_case({{"type", "lammps_data"}, {"file", path}, {"material", "glass"}}));
    const auto o = run_shell("timeout 20 " + cli() + " validate case.json", dir.path());
    EXPECT_EQ(o.exit_code, 2) << path;
    EXPECT_EQ(o.err, where + "cannot read " + path +
                         ": it is not a regular file\n  give a text file of spheres (not a folder, a device or a pipe)\n");
  }
  // A (sparse) file one byte beyond the 1 GiB limit: refused from its size, without reading it.
  const fs::path big = dir.path() / "big.csv";
  std::ofstream(big) << "x,y,z,diameter\n";
  fs::resize_file(big, (std::uintmax_t{1} << 30) + 1);
  dir.write("case.json", file_case({{"type", "csv"}, {"file", "big.csv"}, {"material", "glass"}}));
  const auto o = run_shell("timeout 20 " + cli() + " validate case.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, where + "cannot read " + big.string() +
                       ": it is 1073741825 bytes, more than the 1073741824 a particle file may hold\n"
                       "  split the spheres over several sources\n");
}

}  // namespace
}  // namespace quicksand::test
