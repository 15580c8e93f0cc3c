// The pressure slice's section of a hand-made grid (docs/plugins/writer/pressure_slice.md).
#include <gtest/gtest.h>

#include "pressure_slice_kernel.hpp"

namespace quicksand::io {
namespace {

// A 3 x ny x 2 grid with p = 100 ix + 10 iz + q(iy) Pa: the section must be 100 ix + 10 iz plus
// the mean of q over the cells it takes.
FluidGrid grid(std::size_t ny, double (*q)(std::size_t)) {
  FluidGrid g;
  g.cells = {3, ny, 2};
  g.pressure.resize(g.count());
  for (std::size_t iz = 0; iz < 2; ++iz)
    for (std::size_t iy = 0; iy < ny; ++iy)
      for (std::size_t ix = 0; ix < 3; ++ix) g.pressure[g.index(ix, iy, iz)] = 100.0 * static_cast<double>(ix) + 10.0 * static_cast<double>(iz) + q(iy);
  return g;
}

double square(std::size_t iy) { return 7.0 * static_cast<double>(iy * iy); }

// The sums are of a few integers times 7 and one division: equal to 1e-12 Pa (rounding ~1e-14).
constexpr double rounding = 1e-12;

TEST(PressureSlice, TheMeanOverYOfAKnownField) {
  const FluidGrid g = grid(4, square);  // q = 0, 7, 28, 63: mean 24.5
  const auto s = pressure_slice(g, SliceKind::mean);
  ASSERT_EQ(s.size(), 6u);
  for (std::size_t iz = 0; iz < 2; ++iz)
    for (std::size_t ix = 0; ix < 3; ++ix) EXPECT_NEAR(s[ix + 3 * iz], 100.0 * static_cast<double>(ix) + 10.0 * static_cast<double>(iz) + 24.5, rounding);
}

TEST(PressureSlice, TheMiddleCellForOddAndTheMiddlePairForEvenNy) {
  const auto odd = pressure_slice(grid(5, square), SliceKind::middle);   // iy = 2: q = 28
  const auto even = pressure_slice(grid(4, square), SliceKind::middle);  // iy = 1, 2: (7 + 28) / 2
  for (std::size_t iz = 0; iz < 2; ++iz)
    for (std::size_t ix = 0; ix < 3; ++ix) {
      EXPECT_NEAR(odd[ix + 3 * iz], 100.0 * static_cast<double>(ix) + 10.0 * static_cast<double>(iz) + 28.0, rounding);
      EXPECT_NEAR(even[ix + 3 * iz], 100.0 * static_cast<double>(ix) + 10.0 * static_cast<double>(iz) + 17.5, rounding);
    }
  const auto one = pressure_slice(grid(1, square), SliceKind::middle);  // a single cell along y
  EXPECT_NEAR(one[2 + 3], 210.0, rounding);
}

}  // namespace
}  // namespace quicksand::io
