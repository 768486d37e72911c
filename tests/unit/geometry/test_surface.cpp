// The mean surface height of a packing against closed forms.
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

#include "geometry/surface.hpp"

using qs::Vec3;
using qs::geometry::Sphere;
using qs::geometry::surface_profile;

// One sphere of radius r on the floor in a square of side 2r: its cap covers pi r^2 of the 4 r^2,
// where the column height is r + sqrt(r^2 - rho^2); the integral is (5/3) pi r^3, so the mean is
// 5 pi r / 12. Sampling the disk on a grid of spacing h errs by O(h / r) at its rim (the column
// jumps from 0 to r there); 1e-3 at h = r/400.
TEST(SurfaceProfile, OneSphereOnTheFloorMatchesTheClosedForm) {
  const double r = 1e-3;
  const auto p = surface_profile({Sphere{Vec3(r, r, r), r}}, 2 * r, 2 * r, r / 400);
  EXPECT_NEAR(p.mean / (5 * M_PI * r / 12), 1.0, 1e-3);
  EXPECT_NEAR(p.max, 2 * r, 1e-5 * r);
  EXPECT_EQ(p.min, 0.0);  // the corners of the square are empty down to the floor
  EXPECT_GT(p.rms, 0.0);
}

// Periodic images: the same sphere centred on the box corner covers the same area, in four pieces.
TEST(SurfaceProfile, PeriodicImagesCountOnceEach) {
  const double r = 1e-3;
  const auto a = surface_profile({Sphere{Vec3(r, r, r), r}}, 2 * r, 2 * r, r / 200);
  const auto b = surface_profile({Sphere{Vec3(0, 0, r), r}}, 2 * r, 2 * r, r / 200);
  EXPECT_NEAR(b.mean / a.mean, 1.0, 1e-3);
}

// A flat layer: spheres of radius r on a square lattice of spacing 2r, and a second sphere stack
// on top of one of them; the higher of two overlapping columns wins.
TEST(SurfaceProfile, TheHighestSolidPointWins) {
  const double r = 1e-3;
  const auto one = surface_profile({Sphere{Vec3(r, r, r), r}}, 2 * r, 2 * r, r / 200);
  const auto two = surface_profile({Sphere{Vec3(r, r, r), r}, Sphere{Vec3(r, r, 3 * r), r}}, 2 * r, 2 * r, r / 200);
  // The upper sphere lifts every covered column by 2r: mean + 2r * (pi/4).
  EXPECT_NEAR((two.mean - one.mean) / (2 * r * M_PI / 4), 1.0, 2e-3);
  EXPECT_NEAR(two.max, 4 * r, 1e-5 * r);
}

TEST(SurfaceProfile, RejectsAnEmptyPackingOrBadSizes) {
  EXPECT_THROW(surface_profile({}, 1, 1, 0.1), std::invalid_argument);
  EXPECT_THROW(surface_profile({Sphere{Vec3(0, 0, 1), 1}}, 0, 1, 0.1), std::invalid_argument);
  EXPECT_THROW(surface_profile({Sphere{Vec3(0, 0, 1), 1}}, 1, 1, 0), std::invalid_argument);
}
