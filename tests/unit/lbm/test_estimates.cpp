// lbm/estimates: the pre-run estimates against independent forms of the same laws.
#include <cmath>
#include <gtest/gtest.h>

#include "lbm/estimates.hpp"

namespace {

using namespace qs::lbm;

TEST(Estimates, KozenyCarmanInItsSpecificSurfaceForm) {
  // k = n^3 / (K S^2 (1 - n)^2) with Kozeny's constant K = 5 and S = 6/d the surface per solid
  // volume of spheres: the 180 of the diameter form.
  for (double n : {0.3, 0.4, 0.476}) {
    const double d = 1.7, S = 6 / d;
    EXPECT_NEAR(kozeny_carman_permeability(d, n) / (n * n * n / (5 * S * S * (1 - n) * (1 - n))), 1.0, 1e-14) << n;
  }
}

TEST(Estimates, PeakVelocityOfAChannelAndOfAPackedBed) {
  // Plane Poiseuille: u_max = G W^2 / (8 nu).
  EXPECT_NEAR(expected_peak_velocity({1e-6, 1.0 / 6, 20, 1, true}), 1e-6 * 400 * 6 / 8, 1e-18);
  // A packed bed: 3 x the interstitial mean of the Darcy flux k G / nu.
  const double G = 2e-6, nu = 0.1, d = 8, n = 0.4;
  EXPECT_NEAR(expected_peak_velocity({G, nu, d, n, false}), 3 * kozeny_carman_permeability(d, n) * G / nu / n, 1e-18);
  EXPECT_EQ(expected_peak_velocity({G, 0, d, n, false}), 0.0);  // no viscosity: no estimate
}

TEST(Estimates, SteadyStepsDecayTheSlowestModeToTheTolerance) {
  const double L = 64, D = 0.05, tol = 1e-4;
  const double t = estimate_steady_steps(L, D, tol);
  EXPECT_NEAR(std::exp(-M_PI * M_PI * D * t / (L * L)), tol, 1e-15);
}

}  // namespace
