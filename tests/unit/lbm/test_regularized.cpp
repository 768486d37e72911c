// Regularized pressure faces (boundary/regularized.hpp) on the pressure-driven plane channel of
// test_poiseuille.cpp: the face density and the parabola, next to Zou-He.
#include <gtest/gtest.h>

#include <cmath>

#include "channel.hpp"

using namespace qs::lbm;
using namespace qs::lbm::testing;


// Measured (TRT, tau = 1, H = 12, drho = 3e-5): profile L2 error 6.9e-4, 3.5e-4, 1.9e-4, 9.3e-5 at
// nz = 5, 9, 17, 33, the same first-order offset of the effective pressure planes as Zou-He
// (test_poiseuille.cpp); at drho = 3e-3 (u_max 0.014-0.027) compressibility moves it by up to 30%.
// Bound: Zou-He's 0.01/(nz - 1) (the offset of about 0.003 dx with a factor 3 of margin), and
// the first-order scaling. The face density is exact by construction: 1e-14 is round-off.
TEST(Regularized, HoldsFaceDensityAndGivesParabola) {
  SteadyOptions o;
  o.tolerance = 1e-12;
  o.max_steps = 2000000;
  const auto err = check_pressure_channel("regularized", 0.01, o, /*check_ux=*/true);
  ASSERT_EQ(err.size(), 2u);
  EXPECT_NEAR(err[0] / err[1], 2.0, 0.3);  // first order in 1/(nz - 1), as Zou-He
}
