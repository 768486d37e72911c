// The "spring" contact scheme (schemes/spring_dashpot_coulomb.hpp): static friction, sliding,
// the elastic law k_s s, momentum bookkeeping, and the contact history across Verlet rebuilds
// and periodic sides.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem/schemes/spring_dashpot_coulomb.hpp"
#include "dem/simulation.hpp"

using qs::Vec3;
using namespace qs::dem;

namespace {
constexpr double kRho = 2600.0, kKn = 1.0e4, kG = 9.81;

ContactLaw spring_law(double mu, double alpha = 0.5) {
  ContactLaw law{kKn, alpha, 1.0, mu};
  law.scheme = "spring";
  return law;
}
double ks_of(const ContactLaw& law) { return law.tangential_stiffness_ratio * law.normal_stiffness; }

// A block: a sphere whose rotation is locked (inertia 1e20 times a sphere's), so that a tangential
// load is carried by friction, not by rolling (the contact point's rotation, r w t, stays ~1e-24 m). Placed on the floor at its static overlap under
// the normal load m g cos(theta).
Grains block_on_floor(double d, double cos_theta) {
  Grains g;
  const double m = kRho * std::numbers::pi / 6.0 * d * d * d;
  g.add(Vec3(1e-3, 1e-3, 0.5 * d - m * kG * cos_theta / kKn), d, kRho);
  g.inertia[0] *= 1e20;
  return g;
}

// Body force of an incline at angle theta: gravity tilted about y.
std::vector<Vec3> incline(const Grains& g, double theta) {
  return {Vec3(g.m[0] * kG * std::sin(theta), 0.0, -g.m[0] * kG * std::cos(theta))};
}
}  // namespace

// The law itself, with a fixed overlap and no velocity: the elastic tangential force is k_s times
// the accumulated slip (any number of increments), the frame's rotation carries the spring without
// changing its length, and past mu N the spring is cut back to mu N / k_s.
TEST(SpringLaw, ElasticForceIsKsTimesDisplacementAndCappedAtMuN) {
  constexpr double kRoundOff = 1e-14;  // a few operations on doubles
  const ContactLaw law = spring_law(0.5);
  const double ks = ks_of(law), gap = -1e-6, normal = kKn * 1e-6;
  const Vec3 n(0, 0, 1), zero = Vec3::Zero();
  Vec3 s = Vec3::Zero();
  const Vec3 shear(1e-8, -2e-8, 0.0);  // |k_s s| = 6.4e-5 N << mu N = 5e-3 N
  ContactForce c{};
  for (int k = 0; k < 10; ++k) c = spring_dashpot_coulomb(law, gap, 0.0, n, zero, 0.1 * shear, 0.0, 1e-7, s);
  EXPECT_FALSE(c.sliding);
  EXPECT_NEAR(c.normal / normal - 1.0, 0.0, kRoundOff);
  EXPECT_LT((c.force - (normal * n - ks * shear)).norm(), kRoundOff * normal);
  // Turn the contact normal by 0.1 rad about y and spin it by 0.05 rad: same length, in the new plane.
  const Vec3 n2(std::sin(0.1), 0.0, std::cos(0.1));
  c = spring_dashpot_coulomb(law, gap, 0.0, n2, zero, zero, 0.05, 1e-7, s);
  EXPECT_NEAR(s.norm() / shear.norm() - 1.0, 0.0, kRoundOff);
  EXPECT_LT(std::abs(s.dot(n2)), kRoundOff * shear.norm());
  EXPECT_NEAR((c.force - c.normal * n2).norm() / (ks * shear.norm()) - 1.0, 0.0, kRoundOff);
  // A slip well past the cap: the force is mu N exactly and the spring holds mu N / k_s.
  c = spring_dashpot_coulomb(law, gap, 0.0, n, zero, Vec3(1e-5, 0, 0), 0.0, 1e-7, s);
  EXPECT_TRUE(c.sliding);
  EXPECT_NEAR((c.force - c.normal * n).norm() / (0.5 * normal) - 1.0, 0.0, kRoundOff);
  EXPECT_NEAR(ks * s.norm() / (0.5 * normal) - 1.0, 0.0, kRoundOff);
}

// A block on an incline with tan(theta) = 0.8 mu stays stuck: after the start-up oscillation has
// died out (alpha = 0.5: it decays by exp(-alpha omega_t t) ~ 1e-100 over 200 t_c), the block has
// moved by exactly m g sin(theta) / k_s down the slope (the spring's increments are its own
// displacements) and the contact force balances the body force to round-off. The paper's law on
// the same block creeps (no spring: a stuck state is impossible), which this test would catch.
TEST(SpringContact, BlockOnInclineBelowFrictionStaysStuck) {
  constexpr double kBalanceTol = 1e-10;      // round-off of positions ~1e-19 m times k_n over m g ~ 1e-13
  constexpr double kDisplacementTol = 1e-9;  // the same, on a displacement of ~6e-7 m
  const double mu = 0.5, theta = std::atan(0.8 * mu), d = 0.6e-3;
  const Grains g = block_on_floor(d, std::cos(theta));
  const double ft = g.m[0] * kG * std::sin(theta);
  SimulationOptions o;
  o.gravity = kG;
  Simulation sim(g, Box{4e-3, 4e-3}, spring_law(mu), o);
  sim.set_body_forces(incline(sim.grains(), theta));
  const long long steps = static_cast<long long>(200 * sim.contact_duration() / sim.dt());
  double max_disp = 0.0;
  sim.run(steps, [&](const Simulation& s) { max_disp = std::max(max_disp, s.displacement()[0].norm()); });
  const double expected = ft / ks_of(sim.law());
  const Vec3 disp = sim.displacement()[0];
  std::printf("stuck block: displacement %.6e m (F/k_s %.6e), max %.3e, unbalanced %.2e\n", disp.x(), expected,
              max_disp, sim.equilibrium().unbalanced_force_ratio);
  EXPECT_NEAR(disp.x() / expected - 1.0, 0.0, kDisplacementTol);
  EXPECT_LT(max_disp, 2.5 * expected);  // bounded: at most the undamped overshoot, 2 F / k_s
  ASSERT_EQ(sim.contacts().size(), 1u);
  const Vec3 f = sim.contacts()[0].force + sim.body_forces()[0];
  EXPECT_LT(f.norm(), kBalanceTol * g.m[0] * kG);
  EXPECT_LT(sim.equilibrium().unbalanced_force_ratio, kBalanceTol);

  ContactLaw paper{kKn, 0.5, 1.0, mu};
  Simulation creep(g, Box{4e-3, 4e-3}, paper, o);
  creep.set_body_forces(incline(creep.grains(), theta));
  creep.run(steps);
  EXPECT_GT(creep.displacement()[0].x(), 10.0 * expected) << "the paper's law was expected to creep";
}

// Above the friction angle (tan(theta) = 1.5 mu) the block slides with acceleration
// g (sin(theta) - mu cos(theta)); launched on a flat floor it decelerates at mu g. On the Coulomb
// branch the law gives mu N exactly and N = m g cos(theta) at the static overlap, so the fitted
// slope is exact up to the spring's loading in the first few steps, excluded from the fit.
TEST(SpringContact, BlockSlidesAtCoulombRate) {
  constexpr double kRelTol = 1e-8;
  const double mu = 0.5, d = 0.6e-3;
  for (const auto& [theta, v0] : {std::pair{std::atan(1.5 * mu), 0.0}, std::pair{0.0, 0.05}}) {
    Grains g = block_on_floor(d, std::cos(theta));
    g.v[0] = Vec3(v0, 0, 0);
    SimulationOptions o;
    o.gravity = kG;
    Simulation sim(g, Box{4e-3, 4e-3}, spring_law(mu), o);
    sim.set_body_forces(incline(sim.grains(), theta));
    const double expected = kG * (std::sin(theta) - mu * std::cos(theta));
    double st = 0, sv = 0, stt = 0, stv = 0;
    int n = 0;
    for (int s = 0; s < 20000; ++s) {
      sim.step();
      const double v = sim.grains().v[0].x();
      if (v0 > 0 && v < 0.1 * v0) break;  // before it stops
      if (s < 200) continue;              // the spring loads to mu N in ~10 steps
      const double t = sim.time();
      st += t; sv += v; stt += t * t; stv += t * v; ++n;
    }
    ASSERT_GT(n, 1000);
    const double slope = (n * stv - st * sv) / (n * stt - st * st);
    std::printf("theta %.4f: acceleration %.9f m/s^2, expected %.9f\n", theta, slope, expected);
    EXPECT_NEAR(slope / expected - 1.0, 0.0, kRelTol);
    EXPECT_TRUE(sim.contacts().at(0).normal > 0.0);
  }
}

// A free sphere launched along the floor: slides (mu g), then rolls. Angular momentum about the
// contact point is conserved by friction, so once the spring has relaxed v = 5/7 v0 (I = 0.1 m d^2).
// The spring's damped oscillation at the switch leaves a residue that has decayed (alpha_t = 0.5)
// by the end; 1e-3 is the fit's scatter from that ringing.
TEST(SpringContact, SlidingSphereEndsRollingAtFiveSevenths) {
  constexpr double kRelTol = 1e-3;
  const double d = 0.6e-3, v0 = 0.05;
  Grains g;
  const double m = kRho * std::numbers::pi / 6.0 * d * d * d;
  g.add(Vec3(1e-3, 1e-3, 0.5 * d - m * kG / kKn), d, kRho);
  g.v[0] = Vec3(v0, 0, 0);
  SimulationOptions o;
  o.gravity = kG;
  Simulation sim(g, Box{4e-3, 4e-3}, spring_law(0.3), o);
  sim.run(100000);
  std::printf("rolling: v %.7f, 5/7 v0 %.7f\n", sim.grains().v[0].x(), 5.0 / 7.0 * v0);
  EXPECT_NEAR(sim.grains().v[0].x() / (5.0 / 7.0 * v0) - 1.0, 0.0, kRelTol);
  const double slip = sim.grains().v[0].x() - 0.5 * d * sim.grains().w[0].y();
  EXPECT_LT(std::abs(slip), kRelTol * v0);
}

// Two grains (mass ratio 2.7) collide obliquely with spin, far from the floor, no gravity. Linear
// momentum is conserved to round-off (equal and opposite forces). Angular momentum about the
// origin changes only by the torque the Simulation's lever-arm convention (the radii, not the
// middle of the overlap) leaves, sum_steps dt gap n x F: the test recomputes that sum and checks
// the balance to round-off, which catches any error in the torques. The tangential force must have
// done something (spins changed), and the collision dissipates energy.
TEST(SpringContact, ObliqueCollisionConservesMomentum) {
  constexpr double kRoundOff = 1e-12;  // relative, over ~1e3 steps of ~1e-16 each
  const double d1 = 0.5e-3, d2 = 0.7e-3, z = 5e-3;
  Grains g;
  g.add(Vec3(1e-3, 2e-3, z), d1, kRho);
  g.add(Vec3(1e-3 + 0.65 * (d1 + d2), 2e-3 + 0.3 * (d1 + d2), z + 0.1e-3), d2, kRho);
  g.v[0] = Vec3(0.2, 0.0, 0.0);
  g.v[1] = Vec3(-0.05, 0.0, 0.02);
  g.w[0] = Vec3(0.0, 0.0, 300.0);
  g.w[1] = Vec3(100.0, 0.0, 0.0);
  SimulationOptions o;
  o.gravity = 0.0;
  Simulation sim(g, Box{10e-3, 10e-3}, spring_law(0.5), o);
  auto momentum = [&] {
    const auto& G = sim.grains();
    return Vec3(G.m[0] * G.v[0] + G.m[1] * G.v[1]);
  };
  // Unwrapped positions (the box is large: no side is crossed) from the displacements.
  const Vec3 x0[2] = {sim.grains().x[0], sim.grains().x[1]};
  auto angular = [&] {
    const auto& G = sim.grains();
    Vec3 l = Vec3::Zero();
    for (int i = 0; i < 2; ++i) l += (x0[i] + sim.displacement()[i]).cross(G.m[i] * G.v[i]) + G.inertia[i] * G.w[i];
    return l;
  };
  const Vec3 p0 = momentum(), l0 = angular(), w0 = sim.grains().w[0];
  auto energy = [&] {
    const auto& G = sim.grains();
    double e = 0;
    for (int i = 0; i < 2; ++i) e += 0.5 * G.m[i] * G.v[i].squaredNorm() + 0.5 * G.inertia[i] * G.w[i].squaredNorm();
    return e;
  };
  const double e0 = energy();
  // The step's position x(t) x m v changes by dt x(t) x F(t) exactly in leapfrog; with torques
  // -r n x F the pair's total changes by dt gap n x F.
  Vec3 lever = Vec3::Zero();
  bool touched = false, sliding_seen = false;
  double force_scale = 0.0;
  for (int s = 0; s < 200000; ++s) {
    const auto& cs = sim.contacts();
    for (const auto& c : cs) {
      const double gap = c.branch.norm() - 0.5 * (d1 + d2);
      lever += sim.dt() * gap * (c.branch / c.branch.norm()).cross(c.force);
      force_scale = std::max(force_scale, c.force.norm());
      const Vec3 ft = c.force - c.force.dot(c.branch.normalized()) * c.branch.normalized();
      sliding_seen = sliding_seen || ft.norm() > 0.499 * c.normal;
    }
    const bool in_contact = !cs.empty();
    if (touched && !in_contact) break;
    touched = touched || in_contact;
    sim.step();
  }
  ASSERT_TRUE(touched);
  const Vec3 p1 = momentum(), l1 = angular();
  std::printf("oblique: |dp|/|p| %.2e, |dL - sum dt gap n x F|/|L| %.2e, |sum|/|L| %.2e, spin change %.3g rad/s, "
              "energy ratio %.4f, sliding %d\n",
              (p1 - p0).norm() / p0.norm(), (l1 - l0 - lever).norm() / l0.norm(), lever.norm() / l0.norm(),
              (sim.grains().w[0] - w0).norm(), energy() / e0, int(sliding_seen));
  EXPECT_LT((p1 - p0).norm(), kRoundOff * p0.norm());
  EXPECT_LT((l1 - l0 - lever).norm(), kRoundOff * l0.norm());
  EXPECT_GT((sim.grains().w[0] - w0).norm(), 1.0);  // the tangential force acted
  EXPECT_TRUE(sliding_seen);
  EXPECT_LT(energy(), e0);
}

// A pair pressed together by opposite body forces along its (tilted) normal and loaded in shear
// below mu N, travelling diagonally through the periodic sides: many Verlet rebuilds, positions
// re-wrapped each time, and the two grains cross a side at different steps, so the pair's image
// shift changes. A stuck contact keeps its spring, so the relative position stays at its
// equilibrium (slip F / k_s along the tangent) to round-off. A history lost or mismatched at a
// rebuild would let the pair slip by up to F / k_s and ring; the test allows 1e-6 of that.
TEST(SpringContact, HistorySurvivesRebuildsAndPeriodicSides) {
  constexpr double kRelTol = 1e-6;
  const double d = 0.5e-3, lx = 1.2e-3, phi = std::numbers::pi / 6.0, overlap = 2e-6;
  const Vec3 n(std::sin(phi), 0.0, std::cos(phi)), t(std::cos(phi), 0.0, -std::sin(phi));
  Grains g;
  g.add(Vec3(0.3e-3, 0.3e-3, 3e-3), d, kRho);
  g.add(Vec3(0.3e-3, 0.3e-3, 3e-3) + (d - overlap) * n, d, kRho);
  for (int i = 0; i < 2; ++i) {
    g.inertia[i] *= 1e20;
    g.v[i] = Vec3(0.3, 0.17, 0.0);
  }
  SimulationOptions o;
  o.gravity = 0.0;
  Simulation sim(g, Box{lx, lx}, spring_law(0.5), o);
  const double fn = kKn * overlap, ft = 0.3 * 0.5 * fn;  // 0.3 of the friction limit
  sim.set_body_forces({Vec3(fn * n - ft * t), Vec3(-fn * n + ft * t)});  // pressed together, sheared
  const long long settle = static_cast<long long>(100 * sim.contact_duration() / sim.dt());
  sim.run(settle);
  auto relative = [&] { return Vec3(sim.displacement()[1] - sim.displacement()[0]); };
  const Vec3 r0 = relative();
  double worst = 0.0;
  const long long steps = static_cast<long long>(5 * lx / (0.3 * sim.dt()));  // five crossings in x
  sim.run(steps, [&](const Simulation&) { worst = std::max(worst, (relative() - r0).norm()); }, 10);
  const double slip = ft / ks_of(sim.law());
  std::printf("history: relative shear %.6e m (F/k_s %.6e), worst drift %.2e m over %lld steps\n", r0.dot(t), slip,
              worst, steps);
  // Loaded as intended: the branch turns by slip / d = 2e-3 under the shear, which changes the
  // equilibrium shear by that times fn / ft (1.4 %): 5 % bounds it.
  EXPECT_NEAR(r0.dot(t) / slip - 1.0, 0.0, 0.05);
  EXPECT_LT(worst, kRelTol * slip);
}
