// coupling::FixedBed::lattice_porosity: fluid cells over all cells between two heights, the layer
// a height cuts counted in proportion (the quick condition's dL falls between node layers).
#include <gtest/gtest.h>

#include "coupling/fixed_bed.hpp"

namespace {

qs::coupling::FixedBed bed() {
  qs::coupling::FixedBedSpec s;
  s.grid.dx = 1e-4;
  s.grid.nx = s.grid.ny = 8;
  s.grid.nz = 16;
  s.grid.origin = qs::Vec3(0, 0, -3e-4);  // three fluid layers below z = 0
  s.grid.periodic = {true, true, false};
  s.spheres = {{qs::Vec3(4e-4, 4e-4, 3.1e-4), 3e-4}, {qs::Vec3(1e-4, 6e-4, 7.3e-4), 2.6e-4}};
  s.slab_lo = 3;
  s.slab_hi = 13;
  return qs::coupling::FixedBed(std::move(s));
}

}  // namespace

// On layer boundaries the porosity is plain node counting, and additive over adjacent ranges.
TEST(FixedBedPorosity, LayerBoundariesCountNodes) {
  const auto b = bed();
  EXPECT_DOUBLE_EQ(b.lattice_porosity(-3e-4, 0.0), 1.0);  // the fluid layers below the grains
  const double lo = b.lattice_porosity(0.0, 4e-4), hi = b.lattice_porosity(4e-4, 1e-3);
  EXPECT_LT(lo, 1.0);
  EXPECT_NEAR(b.lattice_porosity(0.0, 1e-3), (4 * lo + 6 * hi) / 10, 1e-12);
}

// A height inside a layer counts that layer by the fraction of its thickness below the height:
// [0, 5.25 dx) = five whole layers and a quarter of the sixth.
TEST(FixedBedPorosity, ACutLayerCountsInProportion) {
  const auto b = bed();
  const double five = b.lattice_porosity(0.0, 5e-4), sixth = b.lattice_porosity(5e-4, 6e-4);
  EXPECT_NE(five, sixth);  // the test would not see the weighting otherwise
  EXPECT_NEAR(b.lattice_porosity(0.0, 5.25e-4), (5 * five + 0.25 * sixth) / 5.25, 1e-12);
}
