// Conservation and force balance that hold to round-off by construction of the scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "channel.hpp"

using namespace qs::lbm;
using namespace qs::lbm::testing;

// Fully periodic box with a random solid obstacle set and a body force: total mass is conserved
// to round-off (streaming and bounce-back move populations, collisions conserve rho).
TEST(Conservation, MassWithPeriodicBoundariesAndSolids) {
  DomainSpec d;
  d.nx = d.ny = d.nz = 12;
  d.solid.assign(d.nx * d.ny * d.nz, -1);
  std::mt19937 rng(3);
  for (auto& s : d.solid)
    if (rng() % 5 == 0) s = 0;
  d.n_objects = 1;
  Topology t(d);
  for (const char* coll : {"bgk", "trt"}) {
    auto s = make_solver(t, {coll, "halfway_bounce_back", "zou_he", "double"}, {});
    s->set_body_force({1e-5, 2e-5, 3e-5});
    const double m0 = s->moments().mass;
    s->step(500);
    // 1e-12 relative: 500 steps of sums over ~1400 nodes in double precision.
    EXPECT_NEAR(s->moments().mass / m0, 1.0, 1e-12) << coll;
  }
}

// Body-force-driven flow through fixed solids at steady state: the momentum-exchange force on
// the solids equals the body force on the fluid, F V_fluid (no other momentum sink).
TEST(Conservation, BodyForceBalancesMomentumExchange) {
  DomainSpec d;
  d.nx = d.ny = d.nz = 10;
  d.solid.assign(1000, -1);
  for (int k = 3; k < 7; ++k)
    for (int j = 2; j < 8; ++j)
      for (int i = 3; i < 6; ++i) d.solid[i + 10 * (j + 10 * k)] = 0;
  d.n_objects = 1;
  Topology t(d);
  auto s = make_solver(t, {"trt", "halfway_bounce_back", "zou_he", "double"}, {});
  const double G = 1e-6;
  s->set_body_force({0, 0, G});
  SteadyOptions o;
  o.tolerance = 1e-12;
  o.max_steps = 400000;
  ASSERT_TRUE(run_to_steady(*s, o).converged);
  const auto f = s->object_forces({});
  const double drive = G * double(t.size());
  // Steady to 1e-12; the balance is exact in the scheme, so 1e-9 relative is a loose round-off bound.
  EXPECT_NEAR(f[0].force[2] / drive, 1.0, 1e-9);
}
