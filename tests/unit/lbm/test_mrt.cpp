// d'Humieres' D3Q19 MRT (collision/mrt.hpp): conservation, viscosity and wall location in plane
// Poiseuille flow, and stability at tau close to 1/2 against BGK.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "channel.hpp"
#include "lbm/collision/mrt.hpp"

using namespace qs::lbm;
using namespace qs::lbm::testing;

namespace {
// A random non-equilibrium state near rest, stored shifted (f - w, as the solver does), its
// density deviation, force-shifted velocity and a body force.
struct NodeState {
  double f[19], drho = 0, u[3] = {0, 0, 0}, F[3] = {2e-4, -1e-4, 3e-4};
};
NodeState random_node(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-0.02, 0.02);
  NodeState s;
  double j[3] = {0, 0, 0};
  for (int q = 0; q < 19; ++q) {
    s.f[q] = d3q19::w[q] * d(rng);
    s.drho += s.f[q];
    for (int a = 0; a < 3; ++a) j[a] += s.f[q] * d3q19::c[q][a];
  }
  for (int a = 0; a < 3; ++a) s.u[a] = (j[a] + 0.5 * s.F[a]) / (1 + s.drho);
  return s;
}
SteadyOptions tight() {
  SteadyOptions o;
  o.tolerance = 1e-12;
  o.max_steps = 2000000;
  return o;
}
}  // namespace

// One collision keeps rho and adds exactly F to the momentum (Guo: j_post = rho u + F/2).
TEST(Mrt, CollisionConservesMassAndMomentum) {
  for (double tau : {0.51, 0.8, 2.0}) {
    collision::Mrt m({tau, 3.0 / 16.0, 0.7});
    auto s = random_node(7);
    const double rho0 = 1 + s.drho, u0[3] = {s.u[0], s.u[1], s.u[2]};
    m.collide<double, true>(s.f, s.drho, s.u, s.F);
    double drho = 0, j[3] = {0, 0, 0};
    for (int q = 0; q < 19; ++q) {
      drho += s.f[q];
      for (int a = 0; a < 3; ++a) j[a] += s.f[q] * d3q19::c[q][a];
    }
    // Round-off of a 19 x 19 transform of O(1) numbers in double: 1e-15 absolute.
    EXPECT_NEAR(drho, s.drho, 1e-15) << tau;
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j[a], rho0 * u0[a] + 0.5 * s.F[a], 1e-15) << tau << " a " << a;
  }
}

// The written-out transforms (mrt_detail::to_moments, add_from_moments) are d'Humieres' dense
// matrix M (built from its defining polynomials in kBasis) and its transpose, on random vectors
// of O(1) entries: integer weights, so the bound is round-off of ~20-term sums in double.
TEST(Mrt, SparseTransformsAreTheDenseMatrix) {
  const auto& B = collision::mrt_detail::kBasis;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    double f[19], m[19], back[19] = {};
    for (double& x : f) x = d(rng);
    collision::mrt_detail::to_moments(f, m);
    for (int k = 0; k < 19; ++k) {
      double ref = 0;
      for (int q = 0; q < 19; ++q) ref += B.m[k][q] * f[q];
      EXPECT_NEAR(m[k], ref, 1e-12) << "moment " << k;
    }
    collision::mrt_detail::add_from_moments(f, back);
    for (int q = 0; q < 19; ++q) {
      double ref = 0;
      for (int k = 0; k < 19; ++k) ref += B.m[k][q] * f[k];
      EXPECT_NEAR(back[q], ref, 1e-12) << "direction " << q;
    }
  }
  // Orthogonality, on which M^-1 = M^T D^-1 rests.
  for (int k = 0; k < 19; ++k)
    for (int l = 0; l < 19; ++l) {
      int dot = 0;
      for (int q = 0; q < 19; ++q) dot += B.m[k][q] * B.m[l][q];
      if (k != l) {
        EXPECT_EQ(dot, 0) << k << " " << l;
      }
    }
}

// Whole-solver conservation: a periodic box with solids keeps its mass; without solids the
// momentum grows by exactly F per node per step.
TEST(Mrt, SolverConservesMassAndMomentum) {
  DomainSpec d;
  d.nx = d.ny = d.nz = 10;
  d.solid.assign(1000, -1);
  std::mt19937 rng(3);
  for (auto& c : d.solid)
    if (rng() % 5 == 0) c = 0;
  d.n_objects = 1;
  Topology t(d);
  auto s = make_solver(t, {"mrt", "halfway_bounce_back", "zou_he", "double"}, {0.6, 3.0 / 16.0, 1.0});
  s->set_body_force({1e-5, 2e-5, 3e-5});
  const double m0 = s->moments().mass;
  s->step(300);
  EXPECT_NEAR(s->moments().mass / m0, 1.0, 1e-12);  // 300 steps of ~800-node sums in double

  DomainSpec open;
  open.nx = open.ny = open.nz = 6;
  Topology to(open);
  auto so = make_solver(to, {"mrt", "halfway_bounce_back", "zou_he", "double"}, {0.6, 3.0 / 16.0, 1.0});
  const double G = 1e-5;
  so->set_body_force({0, 0, G});
  const long n = 200;
  so->step(n);
  // Reported momentum is sum f c - F/2 per node: (n - 1/2) G N. 1e-10 relative is round-off.
  EXPECT_NEAR(so->moments().momentum[2] / (G * double(to.size())), double(n) - 0.5, 1e-10 * n);
  EXPECT_NEAR(so->moments().momentum[0], 0.0, 1e-12);
}

// A make_channel (channel.hpp) for MRT with its bulk rate given.
Channel mrt_channel(int H, double tau, double bulk_tau) {
  DomainSpec d;
  d.nx = H;
  d.ny = 1;
  d.nz = 1;
  d.x = Face::wall;
  d.y = Face::periodic;
  d.z = Face::periodic;
  Channel c;
  c.topo = std::make_unique<Topology>(d);
  c.solver = make_solver(*c.topo, {"mrt", "halfway_bounce_back", "zou_he", "double"}, {tau, 3.0 / 16.0, bulk_tau});
  return c;
}

// Plane Poiseuille with a body force and bulk_tau = tau: the profile is the parabola of
// nu = (tau - 1/2)/3 plus TRT's uniform slip G (16 Lambda - 3)/(24 nu) with the MRT wall number
// Lambda = (tau - 1/2)[(1/s_q - 1/2)/4 + 3 (1/s_m - 1/2)/4] (Mrt::lambda): exact for a
// quadratic profile, so the bound is round-off. With bulk_tau != tau the energy moment (its
// equilibrium and the Guo source both carry u.u) adds an O(Ma^2) term; bound u_max^2, relative.
TEST(Mrt, PoiseuilleViscosityAndWallSlip) {
  constexpr double kG = 1e-6;
  const int H = 10;
  for (double tau : {0.51, 0.6, 1.0, 1.5}) {
    const double nu = (tau - 0.5) / 3, L = collision::Mrt::lambda(tau);
    const double slip = kG * (16 * L - 3) / (24 * nu), umax = kG * H * H / (8 * nu);
    for (double bulk : {tau, 1.0}) {
      auto c = mrt_channel(H, tau, bulk);
      c.solver->set_body_force({0, 0, kG});
      ASSERT_TRUE(run_to_steady(*c.solver, tight()).converged) << "tau " << tau;
      const auto u = profile(c, 0);
      double e2 = 0, n2 = 0;
      for (int i = 0; i < H; ++i) {
        const double x = i + 0.5, ex = kG / (2 * nu) * x * (H - x) + slip;
        e2 += (u[i] - ex) * (u[i] - ex);
        n2 += ex * ex;
      }
      const double e = std::sqrt(e2 / n2);
      // bulk = tau: round-off as in test_poiseuille.cpp (steady residual 1e-12, amplified).
      EXPECT_LT(e, bulk == tau ? 1e-9 : umax * umax) << "tau " << tau << " bulk " << bulk;
    }
  }
}

// tau = 0.51 in a periodic box with a blunt obstacle, driven to u_max ~ 0.25 (Ma ~ 0.45): BGK,
// the reference, stays bounded for 3000 steps (TRT with Lambda = 3/16 diverges here); MRT must
// too, and its mean flux must match BGK's within 5% (same hydrodynamic moments; they differ in
// the ghost rates and the wall slip O(Lambda), Lambda = 1e-4 and 3e-3: measured 2.5%).
TEST(Mrt, StableAtTau051LikeBgk) {
  DomainSpec d;
  d.nx = d.ny = d.nz = 12;
  d.solid.assign(12 * 12 * 12, -1);
  for (int k = 4; k < 8; ++k)
    for (int j = 3; j < 9; ++j)
      for (int i = 4; i < 8; ++i) d.solid[i + 12 * (j + 12 * k)] = 0;
  d.n_objects = 1;
  Topology t(d);
  double flux[2];
  int idx = 0;
  for (const char* cn : {"bgk", "mrt"}) {
    auto s = make_solver(t, {cn, "halfway_bounce_back", "zou_he", "double"}, {0.51, 3.0 / 16.0, 1.0});
    s->set_body_force({0, 0, 1e-4});
    for (int n = 0; n < 30; ++n) {
      s->step(100);
      ASSERT_TRUE(s->health().ok) << cn << " at step " << s->steps_done();
    }
    EXPECT_GT(s->health().u_max, 0.2) << cn;  // the test is only worth something at high Mach
    flux[idx++] = s->moments().velocity_sum[2] / double(t.size());
  }
  EXPECT_NEAR(flux[1] / flux[0], 1.0, 0.05);
}
