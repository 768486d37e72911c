// Issue 7, stability at the extremes: a one-node pore throat. A solid plate spans the box normal
// to the flow with a single fluid node open through it, so all the flow squeezes through one node
// (the narrowest throat a lattice can hold). It must finish, conserve mass and balance forces.
#include <gtest/gtest.h>

#include <cmath>

#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

using namespace qs::lbm;

namespace {

// nx x ny x nz box, plate at layers [k0, k0 + thick) with the one fluid node column at (hx, hy).
DomainSpec plate_with_hole(Face z, int thick) {
  DomainSpec d;
  d.nx = d.ny = 7;
  d.nz = 12;
  d.z = z;
  d.solid.assign(std::size_t(d.nx) * d.ny * d.nz, -1);
  const int k0 = 5, hx = 3, hy = 3;
  for (int k = k0; k < k0 + thick; ++k)
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i)
        if (i != hx || j != hy) d.solid[i + std::size_t(d.nx) * (j + std::size_t(d.ny) * k)] = 0;
  d.n_objects = 1;
  return d;
}

}  // namespace

// Body force, periodic. Mass: systematic round-off of at most one ulp of 1 per node per step
// (measured 3e-14 per step over the ~540 nodes, 1.2e-12 relative per 20 000 steps), so the bound
// is steps x 2.2e-16. Force: the plate leaves an odd number of fluid layers (11) in the periodic
// column, and the steady state carries an undamped period-2 mode (measured: the single-step force
// on the plate alternates by +-1/11^2 = +-0.83 % closed, +-0.79 % with the one-node hole, with
// any collision and tau; an even layer count gives 1e-12). The steady monitor compares states an
// even number of steps apart and cannot see it. The mean over two consecutive steps is the
// time-averaged force and must equal F V_fluid: bound 1e-6 (steady tolerance 1e-9 per window
// times the ~1e3-step relaxation through the throat; measured ~1e-9). A lost or doubled throat
// link would miss by ~1/(number of links) ~ 1e-3. The single-step error is bounded by the mode's
// measured amplitude plus a quarter (1.25/11^2): growth would fail.
TEST(OneNodeThroat, BodyForceMassAndForceBalance) {
  for (int thick : {1, 3}) {
    Topology t(plate_with_hole(Face::periodic, thick));
    auto s = make_solver(t, {"trt", "halfway_bounce_back", "zou_he", "double"}, {});
    const double G = 1e-5;
    s->set_body_force({0, 0, G});
    const double m0 = s->moments().mass;
    SteadyOptions so;
    so.tolerance = 1e-9;
    so.max_steps = 100000;
    const auto rep = run_to_steady(*s, so);
    ASSERT_TRUE(rep.converged) << "thickness " << thick;
    EXPECT_TRUE(s->health().ok);
    EXPECT_NEAR(s->moments().mass / m0, 1.0, double(rep.steps) * 2.2e-16) << "thickness " << thick;
    auto plate_force = [&] {
      double Fz = 0;
      for (const auto& f : s->object_forces({})) Fz += f.force[2];
      return Fz;
    };
    const double drive = G * double(t.size());
    const double f0 = plate_force();
    s->step(1);
    const double f1 = plate_force();
    EXPECT_NEAR((f0 + f1) / 2 / drive, 1.0, 1e-6) << "thickness " << thick;
    const int layers = t.nz() - thick;
    EXPECT_LE(std::abs(f0 / drive - 1), 1.25 / (layers * layers)) << "thickness " << thick;
    // The whole flux passes the throat node: positive and finite there.
    std::vector<double> rho, u;
    s->fields(rho, u);
    const double uz = u[3 * std::size_t(t.node_at(3, 3, 5)) + 2];
    EXPECT_TRUE(std::isfinite(uz) && uz > 0) << uz;
  }
}

// Pressure faces (Zou-He): at steady state the mass flux through every z layer is the same (mass
// conservation, layer by layer), to 1e-6 of the flux (steady tolerance 1e-10 per window amplified
// by the throat's slow relaxation; measured below 1e-8). Every layer's flux passes the one node.
TEST(OneNodeThroat, PressureDrivenFluxIsTheSameInEveryLayer) {
  Topology t(plate_with_hole(Face::pressure, 1));
  auto s = make_solver(t, {"trt", "halfway_bounce_back", "zou_he", "double"}, {});
  const double drho = 3e-4;
  s->set_pressure_densities(1 + drho / 2, 1 - drho / 2);
  s->initialize(1 + drho / 2, 1 - drho / 2, {0, 0, 0});
  SteadyOptions so;
  so.tolerance = 1e-10;
  so.max_steps = 200000;
  ASSERT_TRUE(run_to_steady(*s, so).converged);
  std::vector<double> rho, u;
  s->fields(rho, u);
  std::vector<double> flux(std::size_t(t.nz()), 0.0);
  for (std::size_t n = 0; n < t.size(); ++n) flux[std::size_t(t.coord(n)[2])] += rho[n] * u[3 * n + 2];
  const double ref = flux[5];  // the throat layer: one node
  ASSERT_GT(ref, 0);
  for (int k = 0; k < t.nz(); ++k) EXPECT_NEAR(flux[std::size_t(k)] / ref, 1.0, 1e-6) << "layer " << k;
}
