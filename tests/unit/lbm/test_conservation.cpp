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

// Interpolated bounce-back (Bouzidi) does not conserve mass at a curved wall: in a closed domain
// the density drifts at a constant rate and there is no steady state. SteadyOptions::hold_mass
// puts the mean density back after every window; the state then converges, the mean density is
// 1 to round-off, and the force on the sphere still balances the body force on the fluid.
TEST(Conservation, LeakingSchemeHoldsItsMassInAClosedDomain) {
  const int n = 14;
  const double c = 7.0, r = 4.3;
  DomainSpec d;
  d.nx = d.ny = d.nz = n;
  d.solid.assign(std::size_t(n) * n * n, -1);
  const auto inside = [&](double x, double y, double z) { return (x - c) * (x - c) + (y - c) * (y - c) + (z - c) * (z - c) < r * r; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (inside(i + 0.5, j + 0.5, k + 0.5)) d.solid[i + std::size_t(n) * (j + std::size_t(n) * k)] = 0;
  d.n_objects = 1;
  // the root of |x + t dir - c| = r in (0, 1], x the fluid node's centre (outside), x + dir inside
  d.wall_distance = [&](int i, int j, int k, const int dir[3], int) {
    const double x[3] = {i + 0.5 - c, j + 0.5 - c, k + 0.5 - c};
    const double a = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
    const double b = 2 * (x[0] * dir[0] + x[1] * dir[1] + x[2] * dir[2]);
    const double cc = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] - r * r;
    return (-b - std::sqrt(b * b - 4 * a * cc)) / (2 * a);
  };
  Topology t(d);
  const double G = 2e-5;
  const auto solve = [&](bool hold) {
    auto s = make_solver(t, {"trt", "bouzidi", "zou_he", "double"}, {});
    s->set_body_force({0, 0, G});
    SteadyOptions o;
    o.tolerance = 1e-10;
    o.max_steps = 30000;
    o.hold_mass = hold;
    const auto rep = run_to_steady(*s, o);
    return std::make_tuple(rep, s->moments().mass / double(t.size()), s->object_forces({})[0].force[2]);
  };
  const auto [plain, rho_plain, f_plain] = solve(false);
  const auto [held, rho_held, f_held] = solve(true);
  std::printf("  plain: %ld steps, converged %d, mean rho - 1 = %.2e;  held: %ld steps, leak %.2e per step, F/(G V_f) - 1 = %.1e\n",
              plain.steps, int(plain.converged), rho_plain - 1, held.steps, held.mass_leak_per_step,
              f_held / (G * double(t.size())) - 1);
  // the leak is real (far above round-off) and keeps the plain run from a steady state
  EXPECT_FALSE(plain.converged);
  EXPECT_GT(std::abs(rho_plain - 1), 1e-6);
  EXPECT_GT(held.mass_leak_per_step, 0.0);
  ASSERT_TRUE(held.converged) << held.steps << " steps, residual " << held.residual;
  EXPECT_NEAR(rho_held, 1.0, 1e-13);
  // steady to a residual of 1e-10, so ~10 times that still to come (lbm/steady.hpp, window rule)
  EXPECT_NEAR(f_held / (G * double(t.size())), 1.0, 1e-9);
  (void)f_plain;
}
