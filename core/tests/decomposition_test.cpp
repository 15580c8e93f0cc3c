// The decomposition's stateless parts (brick choice, balanced cuts) and, on one process, its
// exchange: a single brick along a periodic axis sends to itself, which must give the serial
// code's periodic images, pairs and folded forces. The exchange between real ranks is tested
// through the CLI under mpirun (tests/analytic/ranks_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <random>
#include <set>

#include "quicksand/dem/neighbour_list.hpp"
#include "quicksand/parallel/decomposition.hpp"

namespace quicksand::parallel {
namespace {

Box box(double lx, double ly, double lz, bool periodic_z) {
  Box b;
  b.upper = {lx, ly, lz};
  b.periodic = {true, true, periodic_z};
  return b;
}

TEST(Decomposition, BricksAreTheMostNearlySquareSplitOfTheLayer) {
  const Box layer = box(0.05, 0.05, 0.04, false);
  EXPECT_EQ(choose_bricks(1, layer, false, 0.038), (std::array<int, 3>{1, 1, 1}));
  EXPECT_EQ(choose_bricks(4, layer, false, 0.038), (std::array<int, 3>{2, 2, 1}));
  EXPECT_EQ(choose_bricks(16, layer, false, 0.038), (std::array<int, 3>{4, 4, 1}));
  EXPECT_EQ(choose_bricks(7, layer, false, 0.038), (std::array<int, 3>{7, 1, 1}));  // a prime: slabs
  const auto six = choose_bricks(6, layer, false, 0.038);
  EXPECT_EQ(six[0] * six[1], 6);
  EXPECT_EQ(six[2], 1);
  EXPECT_LE(std::abs(six[0] - six[1]), 1);
  // A long box is cut across its length; z only when allowed (64 ranks: 4 x 4 x 4 has the least
  // surface for a near cube).
  EXPECT_EQ(choose_bricks(4, box(0.2, 0.05, 0.04, false), false, 0.04), (std::array<int, 3>{4, 1, 1}));
  EXPECT_EQ(choose_bricks(64, box(0.05, 0.05, 0.05, false), true, 0.05), (std::array<int, 3>{4, 4, 4}));
}

TEST(Decomposition, BalancedCutsGiveEqualCountsAndRespectTheNarrowestBrick) {
  const Communicator one;  // a single process: the histogram is this one's
  std::vector<double> uniform, crowded;
  for (int k = 0; k < 10000; ++k) uniform.push_back((k + 0.5) * 1e-4);                    // 0 .. 1 m
  for (int k = 0; k < 10000; ++k) crowded.push_back(k < 7500 ? 0.25 * k / 7500.0 : 0.25 + 0.75 * (k - 7500) / 2500.0);
  const auto u = balanced_cuts(one, uniform, 4, 0.0, 1.0, 0.0);
  ASSERT_EQ(u.size(), 5u);
  for (int j = 0; j <= 4; ++j) EXPECT_NEAR(u[static_cast<std::size_t>(j)], 0.25 * j, 1e-3) << j;  // bins of 1/4096
  // Three quarters of the particles in the first quarter: the first three cuts fall inside it.
  const auto c = balanced_cuts(one, crowded, 4, 0.0, 1.0, 0.0);
  EXPECT_NEAR(c[1], 0.25 / 3, 1e-3);
  EXPECT_NEAR(c[2], 0.5 / 3, 1e-3);
  EXPECT_NEAR(c[3], 0.25, 1e-3);
  // No brick narrower than 0.1 m: the crowded cuts are pushed apart.
  const auto n = balanced_cuts(one, crowded, 4, 0.0, 1.0, 0.1);
  for (std::size_t j = 1; j < n.size(); ++j) EXPECT_GE(n[j] - n[j - 1], 0.1 - 1e-12) << j;
}

ParticleArrays random_spheres(std::size_t n, double size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, size), radius(0.4e-3, 0.6e-3), speed(-0.1, 0.1);
  ParticleArrays p;
  for (std::size_t k = 0; k < n; ++k) {
    ParticleSeed s;
    for (double& c : s.position) c = pos(rng);
    for (double& v : s.velocity) v = speed(rng);
    s.radius = radius(rng);
    p.add(s, 2500);
  }
  return p;
}

// The ghosts' (tag, position) set, rounded to 1e-15 m.
std::set<std::tuple<std::uint64_t, long long, long long, long long>> images(const ParticleArrays& p) {
  std::set<std::tuple<std::uint64_t, long long, long long, long long>> out;
  for (std::size_t g = p.size(); g < p.total(); ++g)
    out.emplace(p.tag[g], std::llround(p.x[g] * 1e15), std::llround(p.y[g] * 1e15), std::llround(p.z[g] * 1e15));
  return out;
}

TEST(Decomposition, OneBrickPerPeriodicAxisMakesTheSerialImagesAndReturnsTheirForces) {
  const double size = 8e-3, reach = 1.2e-3 + 0.2e-3;
  Domain d;
  d.box = box(size, size, size, true);
  ParticleArrays serial = random_spheres(400, size, 7);
  ParticleArrays split = serial;
  dem::NeighbourList list({0.2e-3, 0, 0});
  list.build(serial, d);  // the serial images
  Decomposition one(Communicator(), d.box, {1, 1, 1}, {0, size}, 1.2);
  EXPECT_EQ(one.owner_of(0.5 * size, -0.25 * size, 1.75 * size), 0);
  one.make_ghosts(split, reach);
  ASSERT_EQ(split.total() - split.size(), serial.total() - serial.size());
  EXPECT_EQ(images(split), images(serial));
  // Refreshed after the owners move, and each ghost's force returned to its owner.
  for (std::size_t i = 0; i < split.size(); ++i) split.x[i] += 1e-5, split.vz[i] = 2.0;
  one.update_ghosts(split);
  split.clear_forces();
  for (std::size_t g = split.size(); g < split.total(); ++g) split.fx[g] = 1.0;
  one.fold_ghost_forces(split);
  double folded = 0;
  for (std::size_t i = 0; i < split.size(); ++i) folded += split.fx[i];
  EXPECT_DOUBLE_EQ(folded, static_cast<double>(split.total() - split.size()));
  for (std::size_t g = split.size(); g < split.total(); ++g) EXPECT_EQ(split.vz[g], 2.0);
  // A box shorter than twice the reach is refused, as in one process.
  ParticleArrays small = random_spheres(20, 2e-3, 3);
  Decomposition tight(Communicator(), box(2e-3, 2e-3, 2e-3, true), {1, 1, 1}, {0, 2e-3}, 1.2);
  EXPECT_THROW(tight.make_ghosts(small, reach), std::invalid_argument);
}

TEST(Decomposition, ARecordCarriesEveryArrayBitForBit) {
  ParticleArrays p = random_spheres(3, 8e-3, 1);
  p.body[1] = 4, p.material[1] = 2, p.motion[1] = ParticleMotion::rigid_body, p.turned[1] = 0.125;
  std::vector<double> record;
  p.pack(1, record);
  ASSERT_EQ(record.size(), ParticleArrays::record_size());
  EXPECT_EQ(static_cast<std::uint64_t>(std::bit_cast<std::uint64_t>(record[ParticleArrays::record_tag])), p.tag[1]);
  ParticleArrays q = p;
  q.keep_locals({0, 0, 0});
  q.append_local(record.data());
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q.tag[0], p.tag[1]);
  EXPECT_EQ(q.body[0], 4);
  EXPECT_EQ(q.material[0], 2);
  EXPECT_EQ(q.motion[0], ParticleMotion::rigid_body);
  EXPECT_EQ(q.x[0], p.x[1]);
  EXPECT_EQ(q.turned[0], 0.125);
  EXPECT_EQ(q.next_tag(), p.next_tag());
}

}  // namespace
}  // namespace quicksand::parallel
