// Plane Poiseuille flow between halfway bounce-back walls: the exact solutions the scheme must
// reproduce (docs/reference/literature.md, section 4, [NUM]).
#include <gtest/gtest.h>

#include <cmath>

#include "channel.hpp"

using namespace qs::lbm;
using namespace qs::lbm::testing;

namespace {
constexpr double kG = 1e-6;  // body force, lattice units: creeping flow (u_max ~ 1e-4)
SteadyOptions tight() {
  SteadyOptions o;
  o.tolerance = 1e-12;  // round-off floor of the windowed residual is ~1e-13
  o.max_steps = 2000000;
  return o;
}
}  // namespace

// TRT with Lambda = 3/16 puts the wall exactly halfway for any tau: the steady profile is the
// parabola to round-off (the scheme's error terms cancel for a quadratic profile).
TEST(Poiseuille, TrtMagicIsExactForAnyTau) {
  for (double tau : {0.6, 1.0, 1.5, 3.0}) {
    auto c = make_channel(10, 1, Face::periodic, "trt", tau);
    c.solver->set_body_force({0, 0, kG});
    auto r = run_to_steady(*c.solver, tight());
    ASSERT_TRUE(r.converged) << "tau " << tau;
    const double nu = (tau - 0.5) / 3;
    // Round-off: the steady residual is 1e-13 relative; allow two orders more for the sum.
    constexpr double kRoundOff = 1e-10;
    EXPECT_LT(l2_error(profile(c, 0), kG, nu), kRoundOff) << "tau " << tau;
  }
}

// BGK: the profile is the parabola plus a uniform slip G (16 L - 3)/(24 nu), L = (tau - 1/2)^2.
TEST(Poiseuille, BgkSlipFollowsTauFormula) {
  for (double tau : {0.6, 0.8, 1.0, 1.5}) {
    const int H = 10;
    auto c = make_channel(H, 1, Face::periodic, "bgk", tau);
    c.solver->set_body_force({0, 0, kG});
    ASSERT_TRUE(run_to_steady(*c.solver, tight()).converged);
    const double nu = (tau - 0.5) / 3, L = (tau - 0.5) * (tau - 0.5);
    const double slip = kG * (16 * L - 3) / (24 * nu);
    const auto u = profile(c, 0);
    for (int i = 0; i < H; ++i) {
      const double x = i + 0.5;
      const double ex = kG / (2 * nu) * x * (H - x) + slip;
      // The slip formula is exact for this flow (a quadratic profile); 1e-9 relative to u_max
      // is round-off plus the 1e-12 steady residual amplified by the diffusion time.
      EXPECT_NEAR(u[i], ex, 1e-9 * kG * H * H / (8 * nu)) << "tau " << tau << " i " << i;
    }
  }
}

// BGK at fixed tau is second order: the L2 error falls as 1/H^2 (the slip over u_mean ~ 1/H^2).
TEST(Poiseuille, BgkConvergesAtSecondOrder) {
  const double tau = 0.8, nu = (tau - 0.5) / 3;
  std::vector<double> err;
  const int widths[] = {8, 16, 32};
  for (int H : widths) {
    auto c = make_channel(H, 1, Face::periodic, "bgk", tau);
    c.solver->set_body_force({0, 0, kG});
    ASSERT_TRUE(run_to_steady(*c.solver, tight()).converged);
    err.push_back(l2_error(profile(c, 0), kG, nu));
  }
  for (std::size_t k = 0; k + 1 < err.size(); ++k) {
    const double order = std::log(err[k] / err[k + 1]) / std::log(2.0);
    // A uniform slip over a parabola gives exactly 2 asymptotically; 1.9 admits the H = 8 term.
    EXPECT_GT(order, 1.9) << "widths " << widths[k] << "->" << widths[k + 1];
    EXPECT_LT(order, 2.1);
  }
}

// Pressure-driven (Zou-He faces): the same parabola with G = dp/(nz - 1). Measured: the profile
// error is independent of dRho and falls as 1/(nz - 1) (6.9e-4, 3.5e-4, 1.9e-4, 9.3e-5 at nz = 5,
// 9, 17, 33): Zou-He's non-equilibrium bounce-back shifts the effective pressure planes by about
// 0.003 dx in all. The bound 0.01/(nz - 1) is that offset with a factor 3 of margin; the scaling
// is asserted too.
TEST(Poiseuille, PressureDrivenMatchesParabola) {
  const auto err = check_pressure_channel("zou_he", 0.01, tight());
  ASSERT_EQ(err.size(), 2u);
  // First order in 1/(nz - 1): doubling the intervals halves the error (within 15%).
  EXPECT_NEAR(err[0] / err[1], 2.0, 0.3);
}
