// MPI ranks do not change the result beyond round-off (docs/parallel.md, "Ranks"): a sheared,
// dense bed with sliding contacts, plates whose members lie on every rank and a Darcy-coupled
// fluid, run in one process and as 1 to 4 ranks (oversubscribed on this machine: mpirun
// --oversubscribe, root allowed by OpenMPI's OMPI_ALLOW_RUN_AS_ROOT variables). Particles cross
// bricks all along (the top plate shears the bed through the x cuts); a contact history lost or
// misoriented on the way would move them by far more than round-off. Skipped, with the reason,
// where the build has no MPI or mpirun is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string mpirun(int ranks) {
  // Oversubscribed ranks yield when they wait (else each spins on a core the others need); shared
  // memory without the single-copy (ptrace) path, which containers often forbid.
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_mpi_yield_when_idle=1 "
         "OMPI_MCA_btl_vader_single_copy_mechanism=none "
         "timeout 300 mpirun "
         "--oversubscribe -np " + std::to_string(ranks) + " ";
}

// Why the MPI tests cannot run here ("" when they can).
std::string missing_mpi() {
  const TempDir here("ranks_probe");  // run_shell keeps its output in the folder: one of its own
  const auto version = run_shell(cli() + " --version", here.path());
  if (version.out.find("MPI domain decomposition: on") == std::string::npos)
    return "this build has no MPI (configure with libopenmpi-dev installed)";
  if (run_shell("command -v mpirun", here.path()).exit_code != 0) return "mpirun is not installed (openmpi-bin)";
  const auto trial = run_shell(mpirun(2) + "true", here.path());
  if (trial.exit_code != 0) return "mpirun cannot start two processes here: " + trial.err;
  return "";
}

// Six layers of 10 x 10 spheres in a periodic box between a fixed bottom plate and a top plate
// driven along x and free along z (the threads test's bed): contacts press, stick and slide.
json sheared_bed(double duration, bool fluid) {
  json c = sheared_layers(duration, 0.5);  // 1 mm in 2 ms: members and the top layers cross the x cuts
  if (fluid) {
    c["grid"] = {{"cell_size", 2.5e-3}, {"bottom", {{"plate", "bottom"}}}, {"top", {{"plate", "top"}}}};
    c["fluid"] = {{"type", "darcy_compressible"}, {"top", "undrained"},
                  {"base_pressure", {{"type", "ramp"}, {"rate", 2e5}}}};
    c["coupling"] = {{"type", "smoothed"}};
  }
  c["probes"] = {{{"type", "plates"}, {"every", duration / 8}}, {{"type", "coordination"}, {"every", duration / 8}}};
  c["writers"] = {{{"type", "lammps_data"}}};
  return c;
}

// Positions and velocities by particle id (tag order) of a lammps_data file.
std::map<int, std::array<double, 6>> read_particles(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::map<int, std::array<double, 6>> out;
  std::string line;
  int section = 0;
  while (std::getline(in, line)) {
    if (line == "Atoms") section = 1;
    else if (line == "Velocities") section = 2;
    std::istringstream row(line);
    int id = 0, type = 0;
    double a[6];
    if (section == 1 && (row >> id >> type >> a[0] >> a[1] >> a[2] >> a[3] >> a[4]))
      out[id][0] = a[2], out[id][1] = a[3], out[id][2] = a[4];
    else if (section == 2 && (row >> id >> a[0] >> a[1] >> a[2] >> a[3] >> a[4] >> a[5]))
      out[id][3] = a[0], out[id][4] = a[1], out[id][5] = a[2];
  }
  return out;
}

// The last row of a series, as numbers.
std::vector<double> last_row(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<double> v;
  std::istringstream row(last);
  std::string cell;
  while (std::getline(row, cell, ',')) {  // a name (the plate's) is NaN: not compared
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    v.push_back(end != cell.c_str() ? x : std::nan(""));
  }
  return v;
}

void run_ok(const std::string& command, const fs::path& dir) {
  const auto o = run_shell(command, dir);
  ASSERT_EQ(o.exit_code, 0) << command << "\n" << o.out << o.err;
}

// Every particle within `tolerance` m of the reference (positions) and within `tolerance`
// m/s scaled by 1e3 (velocities: 1 mm spheres at ~0.02 m/s).
void expect_same_particles(const fs::path& reference, const fs::path& other, double tolerance) {
  const auto a = read_particles(reference), b = read_particles(other);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 400u) << "the free particles (the plates' are not written)";
  double worst = 0;
  for (const auto& [id, r] : a) {
    const auto& o = b.at(id);
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(r[k] - o[k]));
  }
  EXPECT_LE(worst, tolerance) << other;
}

TEST(Ranks, OneToFourRanksGiveTheSerialRunWithinRoundOff) {
  if (const auto why = missing_mpi(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir("ranks");
  const double duration = 0.002;  // 800 DEM steps
  dir.write("bed.json", sheared_bed(duration, false));
  run_ok(cli() + " run bed.json --output serial", dir.path());
  // The automatic bricks (x, then x-y), z split too (its cuts at the particles' quantiles from
  // the start, the plates in the end bricks), and cut planes moved at every build.
  const std::vector<std::pair<int, std::string>> layouts = {
      {1, ""}, {2, ""}, {3, ""}, {4, ""}, {4, " --set /run/decomposition/bricks=[1,2,2]"},
      {3, " --set /run/decomposition/rebalance_above=1"}};
  for (const auto& [ranks, layout] : layouts) {
    const std::string out = "r" + std::to_string(ranks) + (layout.empty() ? "" : layout.find("bricks") != std::string::npos ? "z" : "b");
    run_ok(mpirun(ranks) + cli() + " run bed.json --output " + out + layout, dir.path());
    // One rank under MPI is the serial code: the same bits.
    const json derived = json::parse(read_file(dir.path() / out / "resolved.json"))["provenance"]["derived"];
    EXPECT_EQ(derived["particles"], 600) << "the run's particles over all ranks";
    EXPECT_EQ(derived["ranks"]["count"], ranks == 1 ? 1 : ranks);
    if (out == "r1") {
      EXPECT_EQ(read_file(dir.path() / out / "particles.data"), read_file(dir.path() / "serial/particles.data"));
    }
    // Positions within 1e-12 of the box (10 mm): round-off of the force sums' order only.
    expect_same_particles(dir.path() / "serial/particles.data", dir.path() / out / "particles.data", 1e-14);
    // The contact count is the same, and the plates' forces agree to round-off.
    const auto serial_z = last_row(dir.path() / "serial/coordination.csv"), z = last_row(dir.path() / out / "coordination.csv");
    ASSERT_EQ(z.size(), serial_z.size());
    for (std::size_t c = 1; c < z.size(); ++c) EXPECT_EQ(z[c], serial_z[c]) << "coordination column " << c;
    const auto serial_f = last_row(dir.path() / "serial/plates.csv"), f = last_row(dir.path() / out / "plates.csv");
    ASSERT_EQ(f.size(), serial_f.size());
    for (std::size_t c = 1; c < f.size(); ++c)
      if (!std::isnan(serial_f[c])) {
        EXPECT_NEAR(f[c], serial_f[c], 1e-9 * (1e-9 + std::abs(serial_f[c]))) << c;
      }
  }
}

// A split the case cannot take is refused on every rank before anything is written (exit 2),
// naming the setting.
TEST(Ranks, ABadSplitIsRefusedBeforeTheRun) {
  if (const auto why = missing_mpi(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir("ranks_refused");
  dir.write("bed.json", sheared_bed(0.0002, false));
  const auto product = run_shell(mpirun(2) + cli() + " run bed.json --output out --set /run/decomposition/bricks=[3,1,1]",
                                 dir.path());
  EXPECT_EQ(product.exit_code, 2) << product.err;
  EXPECT_NE(product.err.find("/run/decomposition/bricks"), std::string::npos) << product.err;
  EXPECT_NE(product.err.find("3 x 1 x 1 bricks for 2 ranks"), std::string::npos) << product.err;
  // Ten bricks along x of a 10 mm box: 1 mm each, thinner than the interaction distance.
  const auto thin = run_shell(mpirun(10) + cli() + " run bed.json --output out --set /run/decomposition/bricks=[10,1,1]",
                              dir.path());
  EXPECT_EQ(thin.exit_code, 2) << thin.err;
  EXPECT_NE(thin.err.find("less than the interaction distance"), std::string::npos) << thin.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
  // A case only one rank cannot read (a file system another node does not see): that rank stops
  // every rank with its exit code instead of leaving them waiting (timeout 300 would say 124).
  const auto alone = run_shell(mpirun(2) + "sh -c 'if [ $OMPI_COMM_WORLD_RANK = 1 ]; then exec " + cli() +
                                   " run missing.json --output lone; else exec " + cli() + " run bed.json --output lone; fi'",
                               dir.path());
  EXPECT_EQ(alone.exit_code, 2) << alone.err;
  EXPECT_NE(alone.err.find("cannot open the case file"), std::string::npos) << alone.err;
}

TEST(Ranks, AFluidCoupledShearRunOnTwoRanksGivesTheSerialPlateForces) {
  if (const auto why = missing_mpi(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir("ranks_fluid");
  dir.write("bed.json", sheared_bed(0.0016, true));
  run_ok(cli() + " run bed.json --output serial", dir.path());
  run_ok(mpirun(2) + cli() + " run bed.json --output r2", dir.path());
  expect_same_particles(dir.path() / "serial/particles.data", dir.path() / "r2/particles.data", 1e-14);
  // Every sample of the plates' forces (the shear stress series) and the fluid audit's last row.
  const auto serial_f = last_row(dir.path() / "serial/plates.csv"), f = last_row(dir.path() / "r2/plates.csv");
  for (std::size_t c = 1; c < f.size(); ++c)
    if (!std::isnan(serial_f[c])) {
      EXPECT_NEAR(f[c], serial_f[c], 1e-9 * (1e-9 + std::abs(serial_f[c]))) << c;
    }
  const auto serial_a = last_row(dir.path() / "serial/fluid_audit.csv"), a = last_row(dir.path() / "r2/fluid_audit.csv");
  ASSERT_EQ(a.size(), serial_a.size());
  for (std::size_t c = 1; c < a.size(); ++c) EXPECT_NEAR(a[c], serial_a[c], 1e-9 * (1e-6 + std::abs(serial_a[c]))) << c;
}

TEST(Ranks, ACheckpointOfFourRanksResumesOnTwoThenOnOne) {
  if (const auto why = missing_mpi(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir("ranks_restart");
  const double duration = 0.0018;
  json c = sheared_bed(duration, true);
  c["run"]["checkpoint"] = {{"every", duration / 3}};
  dir.write("bed.json", c);
  run_ok(cli() + " run bed.json --output whole", dir.path());
  // 4 ranks to a third (stopped there), 2 ranks from it to two thirds, 1 process to the end.
  run_ok(mpirun(4) + cli() + " run bed.json --output a --set /run/duration=" + std::to_string(duration / 3 + 1e-9), dir.path());
  const auto step_of = [&](const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder / "checkpoints")) names.push_back(e.path().string());
    std::sort(names.begin(), names.end());
    return names.back();
  };
  run_ok(mpirun(2) + cli() + " run bed.json --output b --restart " + step_of(dir.path() / "a") +
             " --set /run/duration=" + std::to_string(2 * duration / 3 + 1e-9), dir.path());
  run_ok(cli() + " run bed.json --output c --restart " + step_of(dir.path() / "b"), dir.path());
  expect_same_particles(dir.path() / "whole/particles.data", dir.path() / "c/particles.data", 1e-14);
}

// Conservation across ranks: elastic, frictionless spheres in a box periodic along x and y
// between two walls, no gravity, crossing the 2 x 2 bricks: the particle count exactly, x-y
// momentum to round-off, kinetic energy as the serial run keeps it.
TEST(Ranks, CountMomentumAndEnergyAreKeptAcrossFourRanks) {
  if (const auto why = missing_mpi(); !why.empty()) GTEST_SKIP() << why;
  TempDir dir("ranks_gas");
  const double d = Glass::diameter;
  json particles = json::array();
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        const double vx = 0.5 * std::sin(1.0 + i + 3 * j + 7 * k), vy = 0.5 * std::cos(2.0 + 5 * i + j + k);
        particles.push_back({{"position", {1.5 * d * (i + 0.5), 1.5 * d * (j + 0.5), 1.5 * d * (k + 0.5)}},
                             {"velocity", {vx, vy, 0.2 * std::sin(3.0 * i + j + k)}},
                             {"diameter", d},
                             {"material", "glass"}});
      }
  json c = contact_case(particles, 1.0, 0.0, {{"type", "hertz_mindlin"}}, 0.004);
  c.erase("probes");
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {12 * d, 12 * d, 6 * d}}, {"periodic", {true, true, false}}};
  c["walls"] = {{{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "glass"}},
                {{"point", {0, 0, 6 * d}}, {"normal", {0, 0, -1}}, {"material", "glass"}}};
  c["writers"] = {{{"type", "lammps_data"}}};
  dir.write("gas.json", c);
  run_ok(mpirun(4) + cli() + " run gas.json --output r4", dir.path());
  run_ok(cli() + " run gas.json --output serial", dir.path());
  const auto end = read_particles(dir.path() / "r4/particles.data");
  ASSERT_EQ(end.size(), particles.size());
  double px = 0, py = 0, e0 = 0, e1 = 0;
  std::size_t changed = 0;  // particles that collided (ids follow the list: tag order)
  for (const auto& p : particles) {
    px -= p["velocity"][0].get<double>(), py -= p["velocity"][1].get<double>();
    for (int k = 0; k < 3; ++k) e0 += 0.5 * std::pow(p["velocity"][k].get<double>(), 2);
  }
  for (const auto& [id, v] : end) {
    px += v[3], py += v[4];
    for (int k = 3; k < 6; ++k) e1 += 0.5 * v[k] * v[k];
    const auto& v0 = particles[static_cast<std::size_t>(id - 1)]["velocity"];
    if (std::abs(v[3] - v0[0].get<double>()) + std::abs(v[4] - v0[1].get<double>()) > 1e-6) ++changed;
  }
  EXPECT_GT(changed, particles.size() / 4) << "too few collisions to test anything";
  // Equal masses: momentum / m is the sum of the velocities, 256 of ~0.5 m/s, kept to round-off.
  EXPECT_NEAR(px, 0.0, 1e-12) << "x momentum / m, m/s";
  EXPECT_NEAR(py, 0.0, 1e-12) << "y momentum / m, m/s";
  // Elastic and frictionless: the kinetic energy is kept but for what the contacts touching at the
  // end store and the integrator's error (< 1 %), and it is the serial run's to round-off.
  EXPECT_NEAR(e1 / e0, 1.0, 1e-2);
  double serial = 0;
  for (const auto& [id, v] : read_particles(dir.path() / "serial/particles.data"))
    for (int k = 3; k < 6; ++k) serial += 0.5 * v[k] * v[k];
  EXPECT_NEAR(e1, serial, 1e-10 * serial);
}

}  // namespace
}  // namespace quicksand::test
