// Issue 7, stability at the extremes: a box with no fluid path must stop before the run with a
// diagnostic naming the problem, where it is and what to change (geometry::fluid_path and
// app::refuse_no_fluid_path); open boxes, touching grains and one-node throats must pass.
#include <gtest/gtest.h>

#include <string>

#include "app/guards.hpp"
#include "core/error.hpp"
#include "geometry/connectivity.hpp"
#include "geometry/grid.hpp"

using namespace qs;
using geometry::Grid;
using geometry::Sphere;

namespace {

Grid grid(int nx, int ny, int nz, double dx = 1e-4) {
  Grid g;
  g.dx = dx;
  g.nx = nx;
  g.ny = ny;
  g.nz = nz;
  return g;
}

std::size_t cell(const Grid& g, int i, int j, int k) { return i + std::size_t(g.nx) * (j + std::size_t(g.ny) * k); }

// A layer of spheres on a square lattice of pitch p at height z: they overlap (p < d) and close it.
std::vector<Sphere> sphere_layer(const Grid& g, double p, double d, double z) {
  std::vector<Sphere> s;
  const Vec3 L = g.lengths();
  for (double x = p / 2; x < L[0]; x += p)
    for (double y = p / 2; y < L[1]; y += p) s.push_back({Vec3(x, y, z), d / 2});
  return s;
}

constexpr std::array<bool, 3> kPressureZ{true, true, false};
constexpr std::array<bool, 3> kPeriodic{true, true, true};

}  // namespace

TEST(NoFluidPath, OpenBoxAndSparseGrainsPass) {
  const Grid g = grid(16, 16, 24);
  std::vector<int32_t> open(g.cells(), -1);
  EXPECT_TRUE(geometry::fluid_path(open, g.nx, g.ny, g.nz, kPressureZ, 2).connected);
  EXPECT_TRUE(geometry::fluid_path(open, g.nx, g.ny, g.nz, kPeriodic, 2).connected);
  // Pitch 0.8 mm, d = 0.6 mm: a layer with gaps.
  const auto solid = geometry::voxelize(sphere_layer(g, 0.8e-3, 0.6e-3, 1.2e-3), g);
  EXPECT_NO_THROW(app::refuse_no_fluid_path("open", solid, g, kPressureZ));
  EXPECT_NO_THROW(app::refuse_no_fluid_path("open", solid, g, kPeriodic));
}

TEST(NoFluidPath, SpanningLayerOfOverlappingGrainsIsRefusedWithWhereAndWhat) {
  const Grid g = grid(16, 16, 24);
  // Pitch 0.4 mm, d = 0.6 mm: overlapping grains close the layer at z = 1.2 mm (layer 11/12).
  const auto solid = geometry::voxelize(sphere_layer(g, 0.4e-3, 0.6e-3, 1.2e-3), g);
  const auto p = geometry::fluid_path(solid, g.nx, g.ny, g.nz, kPressureZ, 2);
  EXPECT_FALSE(p.connected);
  EXPECT_EQ(p.tightest_fluid, 0u);
  EXPECT_GE(p.first_closed_layer, 9);  // the fill from z = 0 stops at the layer, not earlier
  EXPECT_LE(p.first_closed_layer, 12);
  for (const auto& faces : {kPressureZ, kPeriodic}) {
    try {
      app::refuse_no_fluid_path("blocked", solid, g, faces);
      ADD_FAILURE() << "no InputError for a closed box";
    } catch (const InputError& e) {
      const std::string m = e.what();
      for (const char* w : {"blocked", "no fluid path along z", "m (layer", "0 of its 256 nodes fluid", "geometry.file",
                            "nodes_per_d_min"})
        EXPECT_NE(m.find(w), std::string::npos) << "missing '" << w << "' in: " << m;
    }
  }
}

TEST(NoFluidPath, OneNodeHoleAndEdgeLinksConnectCornersDoNot) {
  const Grid g = grid(6, 6, 10);
  auto plate = [&](auto open) {
    std::vector<int32_t> s(g.cells(), -1);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) s[cell(g, i, j, 5)] = open(i, j) ? -1 : 0;
    return s;
  };
  // A one-node throat is a path.
  auto hole = plate([](int i, int j) { return i == 2 && j == 3; });
  EXPECT_TRUE(geometry::fluid_path(hole, g.nx, g.ny, g.nz, kPressureZ, 2).connected);
  EXPECT_TRUE(geometry::fluid_path(hole, g.nx, g.ny, g.nz, kPeriodic, 2).connected);
  // Two plates whose holes meet only across an edge (a D3Q19 link, (1,0,1)): connected.
  auto two = plate([](int i, int j) { return i == 2 && j == 3; });
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) two[cell(g, i, j, 6)] = (i == 3 && j == 3) ? -1 : 0;
  EXPECT_TRUE(geometry::fluid_path(two, g.nx, g.ny, g.nz, kPressureZ, 2).connected);
  // Holes meeting only at a corner ((1,1,1) is no D3Q19 link): no population can pass.
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) two[cell(g, i, j, 6)] = (i == 3 && j == 4) ? -1 : 0;
  const auto p = geometry::fluid_path(two, g.nx, g.ny, g.nz, kPressureZ, 2);
  EXPECT_FALSE(p.connected);
  EXPECT_EQ(p.first_closed_layer, 6);
  EXPECT_THROW(app::refuse_no_fluid_path("corner", two, g, kPressureZ), InputError);
}

TEST(NoFluidPath, PeriodicAxisNeedsAWindingPath) {
  // A fluid pocket closed in z by solid layers above and below (periodic): fluid exists but no
  // path winds around z. Opening one node in each layer makes one.
  const Grid g = grid(5, 5, 8);
  std::vector<int32_t> s(g.cells(), -1);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) s[cell(g, i, j, 0)] = 0;
  EXPECT_FALSE(geometry::fluid_path(s, g.nx, g.ny, g.nz, kPeriodic, 2).connected);
  // Along x the same box is open (the plate is normal to z).
  EXPECT_TRUE(geometry::fluid_path(s, g.nx, g.ny, g.nz, kPeriodic, 0).connected);
  s[cell(g, 1, 1, 0)] = -1;
  EXPECT_TRUE(geometry::fluid_path(s, g.nx, g.ny, g.nz, kPeriodic, 2).connected);
  // With pressure faces, layer 0 fully solid: the fill cannot even start.
  s[cell(g, 1, 1, 0)] = 0;
  const auto p = geometry::fluid_path(s, g.nx, g.ny, g.nz, kPressureZ, 2);
  EXPECT_FALSE(p.connected);
  EXPECT_EQ(p.first_closed_layer, 0);
}

// The pending command-line case of run_stability.py (16 grains of 0.8 mm at pitch 0.5 mm spanning
// a 2 x 2 x 3 mm box at z = 1.5 mm, 8 nodes per d): refused with pressure faces and with a
// periodic body force alike, so the guard is ready for run_flow.cpp to call.
TEST(NoFluidPath, TheCommandLineBlockedBoxIsRefused) {
  const Grid g = grid(20, 20, 30, 1e-4);
  const auto solid = geometry::voxelize(sphere_layer(g, 0.5e-3, 0.8e-3, 1.5e-3), g);
  EXPECT_THROW(app::refuse_no_fluid_path("blocked", solid, g, kPressureZ), InputError);
  EXPECT_THROW(app::refuse_no_fluid_path("blocked", solid, g, kPeriodic), InputError);
  // Along x the layer is no obstacle.
  EXPECT_NO_THROW(app::refuse_no_fluid_path("blocked", solid, g, kPeriodic, 0));
}
