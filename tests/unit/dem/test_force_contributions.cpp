// dem::Simulation's non-contact forces are named contributions that add up: gravity from the
// start, replaced or joined by others (the coupling's submerged weight and seepage forces).
#include <gtest/gtest.h>

#include "dem/simulation.hpp"

using qs::Vec3;
using namespace qs::dem;

namespace {

Simulation two_grains() {
  Grains g;
  g.add(Vec3(0.5e-3, 0.5e-3, 1e-3), 0.4e-3, 2600.0);
  g.add(Vec3(1.5e-3, 1.5e-3, 2e-3), 0.6e-3, 2600.0);
  return Simulation(std::move(g), Box{2e-3, 2e-3}, ContactLaw{});
}

TEST(ForceContributions, GravityFromTheStartThenTheyAddUp) {
  Simulation sim = two_grains();
  const auto& m = sim.grains().m;
  EXPECT_DOUBLE_EQ(sim.body_forces()[1].z(), -m[1] * sim.gravity());
  const std::vector<Vec3> push{Vec3(1e-6, 0, 2e-6), Vec3(0, -3e-6, 4e-6)};
  sim.set_force_contribution("seepage", push, 0.5);
  for (int i = 0; i < 2; ++i)
    EXPECT_EQ(sim.body_forces()[i], Vec3(0, 0, -m[i] * sim.gravity()) + 0.5 * push[i]) << i;
  sim.set_force_contribution("seepage", push, 2.0);  // replaced, not added again
  EXPECT_EQ(sim.body_forces()[0], Vec3(0, 0, -m[0] * sim.gravity()) + 2.0 * push[0]);
  sim.remove_force_contribution("gravity");
  EXPECT_EQ(sim.body_forces()[1], Vec3(2.0 * push[1]));
  sim.remove_force_contribution("seepage");
  EXPECT_EQ(sim.body_forces()[1], Vec3::Zero());
  sim.use_gravity();
  EXPECT_DOUBLE_EQ(sim.body_forces()[0].z(), -m[0] * sim.gravity());
}

TEST(ForceContributions, OneForcePerGrain) {
  Simulation sim = two_grains();
  EXPECT_THROW(sim.set_force_contribution("seepage", {Vec3::Zero()}), std::invalid_argument);
}

}  // namespace
