// Coordination numbers on small graphs whose answers are counted by hand.
#include "coordination_kernel.hpp"

#include <gtest/gtest.h>

namespace quicksand::probes {
namespace {

using Edges = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

TEST(Coordination, TriangleHasNoRattlers) {
  const Edges e = {{0, 1}, {1, 2}, {2, 0}};
  const auto c = coordination_iterative(3, e, 2);
  EXPECT_EQ(c.contacts, 3u);
  EXPECT_DOUBLE_EQ(c.z, 2.0);
  EXPECT_DOUBLE_EQ(c.z_mechanical, 2.0);
  EXPECT_EQ(c.rattlers, 0u);
  EXPECT_DOUBLE_EQ(coordination_thornton(3, e).z_mechanical, 2.0);
}

TEST(Coordination, PendantParticleIsARattler) {
  const Edges e = {{0, 1}, {1, 2}, {2, 0}, {2, 3}};  // triangle plus 3 hanging on 2
  const auto c = coordination_iterative(4, e, 2);
  EXPECT_DOUBLE_EQ(c.z, 2.0);                 // 2 * 4 / 4
  EXPECT_DOUBLE_EQ(c.z_mechanical, 2.0);      // triangle left: 2 * 3 / 3
  EXPECT_EQ(c.rattlers, 1u);
  EXPECT_DOUBLE_EQ(coordination_thornton(4, e).z_mechanical, 7.0 / 3.0);  // (8 - 1) / (4 - 1)
}

TEST(Coordination, RemovalIsRepeatedUntilStable) {
  const Edges e = {{0, 1}, {1, 2}, {2, 3}};  // a chain unravels from its ends
  const auto c = coordination_iterative(4, e, 2);
  EXPECT_DOUBLE_EQ(c.z, 1.5);
  EXPECT_EQ(c.rattlers, 4u);
  EXPECT_DOUBLE_EQ(c.z_mechanical, 0.0);
  const auto t = coordination_thornton(4, e);  // (2*3 - 2) / (4 - 0 - 2)
  EXPECT_DOUBLE_EQ(t.z_mechanical, 2.0);
  EXPECT_EQ(t.rattlers, 2u);
}

TEST(Coordination, IsolatedParticleCountsInZButNotInZm) {
  const Edges e = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};  // a square, and particle 4 alone
  const auto c = coordination_iterative(5, e, 2);
  EXPECT_DOUBLE_EQ(c.z, 1.6);
  EXPECT_DOUBLE_EQ(c.z_mechanical, 2.0);
  EXPECT_DOUBLE_EQ(coordination_thornton(5, e).z_mechanical, 2.0);
  // With a threshold of 3 the square itself is made of rattlers.
  EXPECT_EQ(coordination_iterative(5, e, 3).rattlers, 5u);
}

}  // namespace
}  // namespace quicksand::probes
