// The closed-form flows the flow scenes are checked against (coupling/flow_reference.hpp), held to
// independent statements of the same solutions.
#include <cmath>
#include <gtest/gtest.h>

#include "coupling/flow_reference.hpp"

namespace {

using namespace qs::coupling;

TEST(FlowReference, ChannelProfileIntegratesToItsFlowRate) {
  // Simpson's rule is exact on the parabola.
  const double G = 3.0, mu = 2e-3, w = 1e-3;
  const int n = 10;
  double q = 0;
  for (int i = 0; i <= n; ++i) {
    const double x = w * i / n, c = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    q += c * channel_velocity(G, mu, w, x);
  }
  q *= w / (3 * n);
  EXPECT_NEAR(q / channel_flow_rate(G, mu, w), 1.0, 1e-13);
  EXPECT_NEAR(channel_velocity(G, mu, w, w / 2), G * w * w / (8 * mu), 1e-15);
}

TEST(FlowReference, SquareDuctMatchesItsFrictionFactor) {
  // Shah & London (1978): a square duct's Darcy friction factor times the Reynolds number on the
  // hydraulic diameter (= the side) is 56.908, so the mean velocity is 2 G s^2 / (56.908 mu).
  const double G = 1.0, mu = 1.0, s = 1.0;
  EXPECT_NEAR(duct_flow_rate(G, mu, s) / (2 * G * s * s * s * s / (56.908 * mu)), 1.0, 2e-5);
  // The velocity vanishes on the walls and is symmetric about the mid-line.
  EXPECT_NEAR(duct_midline_velocity(G, mu, s, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(duct_midline_velocity(G, mu, s, 0.3 * s), duct_midline_velocity(G, mu, s, 0.7 * s), 1e-14);
  // Its centre lies below the plane channel's (the side walls slow it).
  EXPECT_LT(duct_midline_velocity(G, mu, s, s / 2), channel_velocity(G, mu, s, s / 2));
}

TEST(FlowReference, PipeIsHagenPoiseuille) {
  // Q = the integral of G (R^2 - r^2) / (4 mu) over the disc.
  const double G = 2.0, mu = 1e-3, R = 5e-4;
  EXPECT_NEAR(pipe_flow_rate(G, mu, R) / (2 * M_PI * G / (4 * mu) * (R * R * R * R / 2 - R * R * R * R / 4)), 1.0, 1e-14);
}

TEST(FlowReference, StokesDragOfAnIsolatedSphereIsKOne) {
  const double mu = 1e-3, a = 1e-4, U = 2e-3;
  EXPECT_NEAR(drag_coefficient_K(6 * M_PI * mu * a * U, mu, a, U), 1.0, 1e-14);
}

}  // namespace
