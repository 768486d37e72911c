// Regularized pressure faces (boundary/regularized.hpp) on the pressure-driven plane channel of
// test_poiseuille.cpp: the face density and the parabola, next to Zou-He.
#include <gtest/gtest.h>

#include <cmath>

#include "channel.hpp"

using namespace qs::lbm;
using namespace qs::lbm::testing;

namespace {
Channel reg_channel(int H, int nz, double tau) {
  DomainSpec d;
  d.nx = H;
  d.ny = 1;
  d.nz = nz;
  d.x = Face::wall;
  d.y = Face::periodic;
  d.z = Face::pressure;
  Channel c;
  c.topo = std::make_unique<Topology>(d);
  c.solver = make_solver(*c.topo, {"trt", "halfway_bounce_back", "regularized", "double"}, {tau, 3.0 / 16.0, 1.0});
  return c;
}
}  // namespace

// Measured (TRT, tau = 1, H = 12, drho = 3e-5): profile L2 error 6.9e-4, 3.5e-4, 1.9e-4, 9.3e-5 at
// nz = 5, 9, 17, 33, the same first-order offset of the effective pressure planes as Zou-He
// (test_poiseuille.cpp); at drho = 3e-3 (u_max 0.014-0.027) compressibility moves it by up to 30%.
// Bound: Zou-He's 0.01/(nz - 1) (the offset of about 0.003 dx with a factor 3 of margin), and
// the first-order scaling. The face density is exact by construction: 1e-14 is round-off.
TEST(Regularized, HoldsFaceDensityAndGivesParabola) {
  const int H = 12;
  const double tau = 1.0, nu = (tau - 0.5) / 3;
  std::vector<double> err;
  for (int nz : {9, 17}) {
    for (double drho : {3e-5, 3e-4}) {
      auto c = reg_channel(H, nz, tau);
      c.solver->set_pressure_densities(1 + drho / 2, 1 - drho / 2);
      c.solver->initialize(1 + drho / 2, 1 - drho / 2, {0, 0, 0});
      SteadyOptions o;
      o.tolerance = 1e-12;
      o.max_steps = 2000000;
      ASSERT_TRUE(run_to_steady(*c.solver, o).converged);
      const double G = drho / 3 / (nz - 1);
      const double e = l2_error(profile(c, nz / 2), G, nu);
      EXPECT_LT(e, 0.01 / (nz - 1)) << "nz " << nz << " drho " << drho;
      if (drho == 3e-5) err.push_back(e);
      std::vector<double> rho, u;
      c.solver->fields(rho, u);
      for (int i = 0; i < H; ++i) {
        EXPECT_NEAR(rho[std::size_t(c.topo->node_at(i, 0, 0))], 1 + drho / 2, 1e-14);
        EXPECT_NEAR(rho[std::size_t(c.topo->node_at(i, 0, nz - 1))], 1 - drho / 2, 1e-14);
        EXPECT_NEAR(u[3 * std::size_t(c.topo->node_at(i, 0, 0))], 0.0, 1e-15);  // u_x = 0 imposed
      }
    }
  }
  EXPECT_NEAR(err[0] / err[1], 2.0, 0.3);  // first order in 1/(nz - 1), as Zou-He
}
