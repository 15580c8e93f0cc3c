// The neighbour list against a brute-force search, and the survival of contact history through
// rebuilds, reorderings and periodic wraps.
#include "quicksand/dem/neighbour_list.hpp"

#include "quicksand/errors.hpp"

#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <random>
#include <set>

namespace quicksand::dem {
namespace {

using TagPair = std::pair<std::uint64_t, std::uint64_t>;

Domain periodic_box(double size, std::array<bool, 3> periodic) {
  Domain d;
  d.box.lower = {0, 0, 0};
  d.box.upper = {size, size, size};
  d.box.periodic = periodic;
  return d;
}

// Random polydisperse spheres (d from 0.8 to 1.2 mm) in the box, overlapping or not.
ParticleArrays random_spheres(std::size_t n, double size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0, size), radius(0.4e-3, 0.6e-3);
  ParticleArrays p;
  for (std::size_t k = 0; k < n; ++k) {
    ParticleSeed s;
    for (double& c : s.position) c = pos(rng);
    s.radius = radius(rng);
    p.add(s, 2500);
  }
  return p;
}

// Every pair of local particles within r_i + r_j + skin under the minimum-image convention.
std::set<TagPair> brute_force(const ParticleArrays& p, const Domain& d, double skin) {
  std::set<TagPair> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      double r2 = 0;
      const double delta[3] = {p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
      for (int k = 0; k < 3; ++k) {
        double v = delta[k];
        if (d.box.periodic[k]) v -= d.box.length(k) * std::round(v / d.box.length(k));
        r2 += v * v;
      }
      const double reach = p.radius[i] + p.radius[j] + skin;
      if (r2 < reach * reach) out.insert({std::min(p.tag[i], p.tag[j]), std::max(p.tag[i], p.tag[j])});
    }
  return out;
}

std::set<TagPair> listed(const ParticleArrays& p, const PairList& pairs) {
  std::set<TagPair> out;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto a = p.tag[pairs.i[k]], b = p.tag[pairs.j[k]];
    EXPECT_TRUE(out.insert({std::min(a, b), std::max(a, b)}).second) << "pair listed twice: " << a << " " << b;
    EXPECT_LT(pairs.i[k], p.size()) << "the first of a pair is always local";
  }
  return out;
}

TEST(NeighbourList, EqualsBruteForceOnRandomPeriodicConfigurations) {
  const std::array<std::array<bool, 3>, 3> cases = {{{true, true, false}, {true, true, true}, {false, false, false}}};
  unsigned seed = 1;
  for (const auto& periodic : cases) {
    for (int repeat = 0; repeat < 3; ++repeat) {
      const double size = 8e-3, skin = 0.2e-3;
      ParticleArrays p = random_spheres(400, size, seed++);
      const Domain d = periodic_box(size, periodic);
      NeighbourList list({skin, 0, 1});
      list.build(p, d);
      EXPECT_EQ(listed(p, list.pairs()), brute_force(p, d, skin)) << "seed " << seed - 1;
      EXPECT_GT(list.pairs().size(), 100u);
    }
  }
}

TEST(NeighbourList, RebuildsOnlyAfterHalfTheSkin) {
  ParticleArrays p = random_spheres(50, 8e-3, 3);
  const Domain d = periodic_box(8e-3, {true, true, true});
  NeighbourList list({0.2e-3, 0, 0});
  EXPECT_TRUE(list.needs_rebuild(p, d));
  list.build(p, d);
  EXPECT_FALSE(list.needs_rebuild(p, d));
  p.x[7] += 0.099e-3;
  EXPECT_FALSE(list.needs_rebuild(p, d));
  p.x[7] += 0.002e-3;  // now 0.101 mm > skin / 2
  EXPECT_TRUE(list.needs_rebuild(p, d));
}

TEST(NeighbourList, HistorySurvivesRebuildsReorderingAndPeriodicWraps) {
  const double size = 8e-3, skin = 0.3e-3;
  ParticleArrays p = random_spheres(300, size, 11);
  const Domain d = periodic_box(size, {true, true, true});
  NeighbourList list({skin, 2, 1});  // two doubles of history, reorder at every build
  list.build(p, d);
  auto stamp = [](TagPair t) { return 1000.0 * static_cast<double>(t.first) + static_cast<double>(t.second); };
  auto& pairs = list.pairs();
  // History is a vector of i relative to j: a pair listed the other way round after the rebuild
  // carries it negated.
  std::map<TagPair, double> orientation;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto a = p.tag[pairs.i[k]], b = p.tag[pairs.j[k]];
    pairs.history[2 * k] = stamp({std::min(a, b), std::max(a, b)});
    pairs.history[2 * k + 1] = -1;
    orientation[{std::min(a, b), std::max(a, b)}] = a < b ? 1.0 : -1.0;
  }
  const auto before = listed(p, pairs);
  // Shift everything by a third of the box along x and y (every particle wraps or moves), plus a
  // small jitter below the skin: the same pairs, other indices, other images.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.05e-3, 0.05e-3);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] += size / 3 + jitter(rng);
    p.y[i] -= size / 3 + jitter(rng);
  }
  list.build(p, d);
  std::size_t carried = 0, flipped = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto a = p.tag[pairs.i[k]], b = p.tag[pairs.j[k]];
    const TagPair t{std::min(a, b), std::max(a, b)};
    if (!before.count(t)) continue;
    const double sign = orientation.at(t) * (a < b ? 1.0 : -1.0);
    EXPECT_EQ(pairs.history[2 * k], sign * stamp(t));
    EXPECT_EQ(pairs.history[2 * k + 1], -sign);
    flipped += sign < 0;
    ++carried;
  }
  EXPECT_GT(carried, before.size() * 9 / 10);  // nearly all pairs are still within reach
  EXPECT_GT(flipped, carried / 10);  // the reordering swapped many pairs: the sign was tested
  // Every local particle is back inside the box after the build.
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GE(p.x[i], 0);
    EXPECT_LT(p.x[i], size);
  }
}

TEST(NeighbourList, RefusesAPeriodicBoxSmallerThanTwoInteractionDistances) {
  ParticleArrays p = random_spheres(5, 2e-3, 1);
  const Domain d = periodic_box(2e-3, {true, false, false});
  NeighbourList list({0.2e-3, 0, 0});
  EXPECT_THROW(list.build(p, d), std::invalid_argument);
}

// Non-finite or huge positions: before, a NaN made the binning loop forever (its cell count never
// fitted) and a span beyond the largest double made it loop with an infinite count.
TEST(NeighbourList, RefusesNonFinitePositionsAndRadii) {
  const Domain d = periodic_box(8e-3, {true, true, false});
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    ParticleArrays p = random_spheres(20, 8e-3, 2);
    p.z[11] = bad;
    NeighbourList list({0.2e-3, 0, 0});
    EXPECT_THROW(list.build(p, d), RunDiverged) << bad;
  }
  ParticleArrays p = random_spheres(20, 8e-3, 2);
  p.radius[3] = std::nan("");
  NeighbourList list({0.2e-3, 0, 0});
  try {
    list.build(p, d);
    ADD_FAILURE() << "a NaN radius was accepted";
  } catch (const RunDiverged& e) {
    EXPECT_NE(std::string(e.what()).find("particle 3 (tag 3) is at ("), std::string::npos) << e.what();
  }
}

TEST(NeighbourList, NaNDisplacementAsksForARebuild) {
  ParticleArrays p = random_spheres(20, 8e-3, 2);
  const Domain d = periodic_box(8e-3, {true, true, true});
  NeighbourList list({0.2e-3, 0, 0});
  list.build(p, d);
  p.x[4] = std::nan("");  // NaN > limit is false: the old check never rebuilt, so never refused
  EXPECT_TRUE(list.needs_rebuild(p, d));
  EXPECT_THROW(list.build(p, d), RunDiverged);
}

TEST(NeighbourList, HugeFinitePositionsEndInTheBoxOrAreRefused) {
  const Domain d = periodic_box(8e-3, {true, true, false});
  ParticleArrays p = random_spheres(20, 8e-3, 2);
  p.x[5] = 1e300;   // floor((x - lo) / len) * len loses every digit: wrapped with fmod instead
  p.y[6] = -3e200;
  p.z[7] = 1e300;   // a non-periodic axis: the cells grow (x1.5 each round) until they fit
  NeighbourList list({0.2e-3, 0, 0});
  list.build(p, d);
  EXPECT_GE(p.x[5], 0);
  EXPECT_LT(p.x[5], 8e-3);
  EXPECT_GE(p.y[6], 0);
  EXPECT_LT(p.y[6], 8e-3);
  p.z[7] = 1.7e308, p.z[8] = -1.7e308;  // their difference overflows to inf
  EXPECT_THROW(list.build(p, d), RunDiverged);
}

TEST(ParticleArrays, GhostsFollowTheirOwnersAndReturnTheirForces) {
  ParticleArrays p = random_spheres(3, 8e-3, 2);
  p.add_ghost(1, {8e-3, 0, 0});
  ASSERT_EQ(p.total(), 4u);
  p.x[1] += 1e-4;
  p.vx[1] = 2.0;
  p.update_ghosts();
  EXPECT_DOUBLE_EQ(p.x[3], p.x[1] + 8e-3);
  EXPECT_EQ(p.vx[3], 2.0);
  p.clear_forces();
  p.fz[3] = 5.0;
  p.fold_ghost_forces();
  EXPECT_EQ(p.fz[1], 5.0);
}

}  // namespace
}  // namespace quicksand::dem
