// The settled beds of the optional peer benchmark data (../shared/peers/data, not part of this
// repository; every test skips without them), read through the lammps_data source and measured by
// the coordination and packing_fraction probes at t = 0, against the figures of
// ../shared/peers/README.md (from tools/dump2data.py: whole contacts, centre distance < r_i + r_j,
// walls excluded; core slab 3 d ... h - 3 d, counted by centres).
#include <gtest/gtest.h>

#include <fstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct PeerBed {
  const char* name;
  double footprint;  // m
  double phi_core, z_all, z_core;
};

// The top of the bed, max(z + r), as dump2data.py computes it.
double bed_top(const fs::path& data) {
  std::ifstream in(data);
  std::string line;
  while (std::getline(in, line) && line.rfind("Atoms", 0) != 0) {
  }
  double top = 0;
  long long id;
  int type;
  double diameter, density, x, y, z;
  while (in >> id >> type >> diameter >> density >> x >> y >> z) top = std::max(top, z + 0.5 * diameter);
  return top;
}

void check_bed(const PeerBed& bed) {
  const fs::path packed = fs::path(QUICKSAND_PEER_DATA) / (std::string(bed.name) + ".data.gz");
  if (!fs::exists(packed)) GTEST_SKIP() << packed << " is not here: the shared peer data sits beside the repository";
  TempDir dir("peer");
  ASSERT_EQ(run_shell("(gunzip -c '" + packed.string() + "' > bed.data)", dir.path()).exit_code, 0);
  const double d = 1e-3, top = bed_top(dir.path() / "bed.data");
  const json c = {
      {"run", {{"duration", 1e-6}, {"output", {{"every", 1.0}, {"progress", "none"}}}}},
      {"domain", {{"lower", {0, 0, 0}}, {"upper", {bed.footprint, bed.footprint, top + 2 * d}}, {"periodic", {true, true, false}}}},
      {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
      {"walls", {{{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "glass"}}}},
      {"sources", {{{"type", "lammps_data"}, {"file", "bed.data"}, {"material", "glass"}}}},
      {"contact", {{"type", "hertz_mindlin"}}},
      {"probes",
       {{{"type", "coordination"}, {"region", {{"lower", {-1, -1, 3 * d}}, {"upper", {1, 1, top - 3 * d}}}}},
        {{"type", "packing_fraction"}, {"lower", {0, 0, 3 * d}}, {"upper", {bed.footprint, bed.footprint, top - 3 * d}}}}}};
  const auto out = run_case(dir, "bed", c);
  const Csv z(out / "coordination.csv"), phi(out / "packing_fraction.csv");
  // The README quotes 3 digits. The data file rounds positions to 9 significant digits, which
  // can flip a contact at the edge of touching; each flip moves Z by 2/N: half a unit of the last
  // quoted digit plus 10 such flips.
  const double n = z.column("particles")[0], n_core = z.column("region_particles")[0];
  EXPECT_NEAR(phi.column("packing_fraction")[0], bed.phi_core, 0.0005);
  EXPECT_NEAR(z.column("Z")[0], bed.z_all, 0.005 + 20 / n);
  EXPECT_NEAR(z.column("region_Z")[0], bed.z_core, 0.005 + 20 / n_core);
}

TEST(PeerBeds, Settled10kFrictionlessDeposition) { check_bed({"settled_10k_mu0.0", 0.025, 0.642, 5.08, 5.44}); }
TEST(PeerBeds, Settled10kFrictionalDeposition) { check_bed({"settled_10k_mu0.5", 0.025, 0.588, 4.35, 4.52}); }
TEST(PeerBeds, Settled50kFrictionlessDeposition) { check_bed({"settled_50k_mu0.0", 0.05, 0.642, 5.19, 5.48}); }

}  // namespace
}  // namespace quicksand::test
