// The extrapolated stop rule (lbm/steady.hpp, issue 14): when it stops, the true distance to the
// steady state (a reference solved to a window residual of 1e-12) of the total force, of every
// object's force and of the velocity sum is below the tolerance; on a synthetic two-mode decay
// and on two lattice cases with the slow modes of the real ones (the pressure mode of a column
// between Zou-He faces, the Darcy mode of a periodic sphere array).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

using namespace qs::lbm;
using V3 = std::array<double, 3>;

namespace {

double norm(const V3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

struct Truth {
  std::vector<V3> f;
  V3 u{};
};

// Relative distances as SteadyMonitor measures them: total force, worst object over the mean |F|
// of the objects, velocity sum.
std::array<double, 3> distance(const std::vector<ObjectForce>& f, const V3& u, const Truth& t) {
  V3 tot{}, tot_t{};
  double mean = 0, worst = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.f.size(); ++k) {
    V3 d{};
    for (int a = 0; a < 3; ++a) {
      d[a] = f[k].force[a] - t.f[k][a];
      tot[a] += f[k].force[a];
      tot_t[a] += t.f[k][a];
    }
    worst = std::max(worst, norm(d));
    if (norm(t.f[k]) > 0) {
      mean += norm(t.f[k]);
      ++n;
    }
  }
  mean /= n;
  const V3 dt{tot[0] - tot_t[0], tot[1] - tot_t[1], tot[2] - tot_t[2]};
  const V3 du{u[0] - t.u[0], u[1] - t.u[1], u[2] - t.u[2]};
  return {norm(dt) / norm(tot_t), worst / mean, norm(du) / norm(t.u)};
}

// Synthetic: two objects and a velocity sum relaxing as x_inf + a r1^n + b r2^n, the slow mode
// small at first (it takes over only later, when a rule trusting the first ratios would stop early).
TEST(SteadyMonitor, SyntheticTwoModeDecayIsBounded) {
  for (double tol : {1e-3, 1e-4, 1e-6}) {
    SteadyOptions o;
    o.rule = StopRule::extrapolated;
    o.tolerance = tol;
    SteadyMonitor m(o);
    const double r1 = 0.3, r2 = 0.85;
    const std::vector<V3> inf{{0, 0, 1.0}, {0.1, 0, 2.0}};
    const V3 u_inf{0, 0, 5.0};
    auto state = [&](int n, std::vector<ObjectForce>& f, V3& u) {
      f.assign(2, {});
      const double fast = std::pow(r1, n), slow = 0.05 * std::pow(r2, n);
      f[0].force = {0, 0, inf[0][2] * (1 - fast - slow)};
      f[1].force = {0.1 * (1 - fast), 0, inf[1][2] * (1 - 0.5 * fast + 2 * slow)};
      u = {0, 0, u_inf[2] * (1 - fast - 0.5 * slow)};
    };
    std::vector<ObjectForce> f;
    V3 u;
    state(0, f, u);
    m.start(u, f);
    Truth t{inf, u_inf};
    int n = 1;
    for (; n < 400; ++n) {
      state(n, f, u);
      if (m.update(u, f)) break;
    }
    ASSERT_LT(n, 400);
    const auto d = distance(f, u, t);
    EXPECT_LT(std::max({d[0], d[1], d[2]}), tol) << "tol " << tol << " stopped after " << n << " windows";
    EXPECT_GE(m.report().error_estimate, 0.5 * std::max({d[0], d[1], d[2]})) << "tol " << tol;
    EXPECT_NEAR(m.report().decay_rate, r2, 0.05) << "tol " << tol;
  }
}

// A warm start (FixedBed: the last solution scaled) given the decay of an earlier solve of the
// same lattice (known_decay): it stops from its first windows, with the true distance still below
// the tolerance; without the known decay the same run waits for three agreeing ratios. A
// known_decay below the true one (a wrong bound: the planted defect) lets it stop too early.
TEST(SteadyMonitor, KnownDecayJudgesAWarmStartFromItsFirstWindow) {
  const double r = 0.9, tol = 1e-4;
  const std::vector<V3> inf{{0, 0, 1.0}, {0, 0, 2.0}};
  const V3 u_inf{0, 0, 5.0};
  double e0 = 0;  // the start's distance: the nonlinear correction a scaled state lacks
  auto state = [&](int n, std::vector<ObjectForce>& f, V3& u) {
    f.assign(2, {});
    const double e = e0 * std::pow(r, n);
    f[0].force = {0, 0, inf[0][2] * (1 + e)};
    f[1].force = {0, 0, inf[1][2] * (1 - e)};
    u = {0, 0, u_inf[2] * (1 + e)};
  };
  auto run = [&](double known, double& true_distance) {
    SteadyOptions o;
    o.rule = StopRule::extrapolated;
    o.tolerance = tol;
    o.known_decay = known;
    SteadyMonitor m(o);
    std::vector<ObjectForce> f;
    V3 u;
    state(0, f, u);
    m.start(u, f);
    int n = 1;
    for (; n < 400; ++n) {
      state(n, f, u);
      if (m.update(u, f)) break;
    }
    const auto d = distance(f, u, Truth{inf, u_inf});
    true_distance = std::max({d[0], d[1], d[2]});
    return n;
  };
  double d_known = 0, d_plain = 0, d_wrong = 0;
  e0 = 0.3 * tol;  // a warm start already near the tolerance
  const int n_known = run(r, d_known), n_plain = run(std::nan(""), d_plain);
  e0 = 1.5 * tol;
  const int n_wrong = run(0.3, d_wrong);
  EXPECT_LT(d_known, tol);
  EXPECT_LT(d_plain, tol);
  EXPECT_EQ(n_known, 1);
  EXPECT_GE(n_plain, 4) << "three ratios need four windows";
  EXPECT_GT(d_wrong, 0.5 * tol) << "a known_decay below the true decay should stop too early (" << n_wrong << " windows)";
}

// A column of four spheres (cubes of voxels) in a 10 x 10 x 40 box between Zou-He faces, or one
// sphere in a periodic 14^3 cell under a body force.
std::unique_ptr<Topology> column(bool periodic) {
  DomainSpec d;
  d.nx = d.ny = periodic ? 14 : 10;
  d.nz = periodic ? 14 : 40;
  d.z = periodic ? Face::periodic : Face::pressure;
  d.solid.assign(std::size_t(d.nx) * d.ny * d.nz, -1);
  d.n_objects = periodic ? 1 : 4;
  for (int o = 0; o < d.n_objects; ++o) {
    const double cx = periodic ? 7.0 : 5.0 + 0.7 * o, cy = periodic ? 7.0 : 5.0 - 0.4 * o;
    const double cz = periodic ? 7.0 : 8.0 + 8.0 * o, r = periodic ? 4.2 : 3.3 + 0.3 * o;
    for (int k = 0; k < d.nz; ++k)
      for (int j = 0; j < d.ny; ++j)
        for (int i = 0; i < d.nx; ++i)
          if (std::pow(i + 0.5 - cx, 2) + std::pow(j + 0.5 - cy, 2) + std::pow(k + 0.5 - cz, 2) < r * r)
            d.solid[i + std::size_t(d.nx) * (j + std::size_t(d.ny) * k)] = o;
  }
  return std::make_unique<Topology>(d);
}

std::unique_ptr<FlowSolver> start(const Topology& t, bool periodic, double tau) {
  CollisionParams p;
  p.tau = tau;
  auto s = make_solver(t, SchemeChoice{}, p);
  if (periodic) {
    s->set_body_force({0, 0, 1e-5});
  } else {
    s->set_pressure_densities(1.001, 0.999);
    s->initialize(1.001, 0.999, {0, 0, 0});
  }
  return s;
}

void check_lattice_case(bool periodic, double tau, int extrapolation = 0) {
  const auto topo = column(periodic);
  Truth t;
  {
    auto s = start(*topo, periodic, tau);
    SteadyOptions o;
    o.tolerance = 1e-12;
    o.max_steps = 400000;
    ASSERT_TRUE(run_to_steady(*s, o).converged);
    for (const auto& f : s->object_forces({})) t.f.push_back(f.force);
    t.u = s->moments().velocity_sum;
  }
  for (double tol : {1e-3, 1e-4, 1e-6}) {
    auto s = start(*topo, periodic, tau);
    SteadyOptions o;
    o.rule = StopRule::extrapolated;
    o.tolerance = tol;
    o.extrapolation_order = extrapolation;
    const auto rep = run_to_steady(*s, o);
    ASSERT_TRUE(rep.converged);
    if (extrapolation > 0) {
      EXPECT_GT(rep.extrapolations, 0);
    }
    const auto d = distance(s->object_forces({}), s->moments().velocity_sum, t);
    const double worst = std::max({d[0], d[1], d[2]});
    EXPECT_LT(worst, tol) << (periodic ? "periodic" : "column") << " tau " << tau << " tol " << tol << ": stopped at "
                          << rep.steps << " (decay " << rep.decay_rate << " per window, estimate "
                          << rep.error_estimate << "), true distance " << d[0] << " " << d[1] << " " << d[2];
    EXPECT_TRUE(rep.error_estimate < tol || rep.residual < 1e-3 * tol);
    // and the estimate it stopped on bounds the true distance (to a factor for the second mode's tail)
    // (after a jump the modes left are mixed and the estimate less sharp: there to the rule's own
    // margin, kSafety = 2, which is what keeps the stop within the tolerance)
    if (rep.geometric && !rep.met_by_jump) {
      EXPECT_LE(worst, (extrapolation > 0 ? 2.0 : 1.5) * rep.error_estimate) << "estimate " << rep.error_estimate << " true " << worst;
    }
    std::printf("  %s tau %g tol %g extrapolation %d: %ld steps (%d jumps%s), r %.4f, estimate %.3e, true %.3e\n",
                periodic ? "periodic" : "column", tau, tol, extrapolation, rep.steps, rep.extrapolations,
                rep.met_by_jump ? ", met by the last" : "", rep.decay_rate, rep.error_estimate, worst);
  }
}

TEST(SteadyMonitor, ColumnBetweenPressureFacesIsBounded) {
  check_lattice_case(false, 1.0);
  check_lattice_case(false, 0.6);
}

TEST(SteadyMonitor, PeriodicArrayIsBounded) {
  check_lattice_case(true, 1.0);
  check_lattice_case(true, 5.0);
}

// The same bound with the state extrapolation of the quick condition (order 3): whether the rule
// is met by the decay estimate or by a jump, the state it stops on is within the tolerance.
TEST(SteadyMonitor, ExtrapolatedSolvesAreBounded) {
  check_lattice_case(false, 1.0, 3);
  check_lattice_case(false, 0.6, 3);
  check_lattice_case(true, 1.0, 3);
  check_lattice_case(true, 5.0, 3);
}

TEST(SteadyMonitor, WindowRuleUnchanged) {
  // The default rule is the residual per window, as before issue 14, and reports the estimate too.
  const auto topo = column(true);
  auto s = start(*topo, true, 1.0);
  SteadyOptions o;
  o.tolerance = 1e-6;
  const auto rep = run_to_steady(*s, o);
  EXPECT_TRUE(rep.converged);
  EXPECT_LT(rep.residual, 1e-6);
  EXPECT_TRUE(std::isfinite(rep.error_estimate));
  EXPECT_GT(rep.decay_rate, 0.0);
  EXPECT_LT(rep.decay_rate, 1.0);
  EXPECT_EQ(rep.window, 50);
}

}  // namespace
