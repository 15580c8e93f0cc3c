// centre_inside with a periodic box: a particle just past a periodic face (positions are wrapped
// only at a neighbour-list build) counts where its image inside the box lies.
#include "quicksand/state/particle_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace quicksand {
namespace {

ParticleArrays particle_at(double x, double y, double z) {
  ParticleArrays p;
  ParticleSeed s;
  s.position[0] = x, s.position[1] = y, s.position[2] = z;
  s.radius = 0.5e-3;
  p.add(s, 2500.0);
  return p;
}

Box unit_box(bool periodic_x) {
  Box b;
  b.lower = {0, 0, 0};
  b.upper = {1, 1, 1};
  b.periodic = {periodic_x, false, false};
  return b;
}

TEST(CentreInside, AParticlePastAPeriodicFaceCountsAtItsImage) {
  // x = 1.05 is x = 0.05 inside the box along the periodic x: in a slab [0, 0.1] of x.
  const ParticleArrays p = particle_at(1.05, 0.5, 0.5);
  EXPECT_TRUE(centre_inside(p, 0, unit_box(true), {0, 0, 0}, {0.1, 1, 1}));
  EXPECT_FALSE(centre_inside(p, 0, unit_box(true), {0.9, 0, 0}, {1, 1, 1}));
  // Without the periodic axis the centre is where it is: outside the box and the slab.
  EXPECT_FALSE(centre_inside(p, 0, unit_box(false), {0, 0, 0}, {0.1, 1, 1}));
  // Just below the lower face (x = -0.02) is x = 0.98 of the box.
  EXPECT_TRUE(centre_inside(particle_at(-0.02, 0.5, 0.5), 0, unit_box(true), {0.9, 0, 0}, {1, 1, 1}));
}

TEST(CentreInside, BoundsAreIncludedAndANonFiniteCentreIsNowhere) {
  EXPECT_TRUE(centre_inside(particle_at(0.1, 0.5, 0.5), 0, unit_box(false), {0, 0, 0}, {0.1, 1, 1}));
  EXPECT_FALSE(centre_inside(particle_at(std::nan(""), 0.5, 0.5), 0, unit_box(true), {0, 0, 0}, {1, 1, 1}));
}

}  // namespace
}  // namespace quicksand
