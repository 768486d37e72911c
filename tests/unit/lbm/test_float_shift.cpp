// Float with population shifting (equilibrium.hpp: the arrays hold f - w): a small simple cubic
// array of spheres reaches the steady tolerance of double and the same flow. Stored absolute, a
// float f ~ w_q resolves 6e-8 w_q while the creeping-flow non-equilibrium is ~1e-6 of w_q.
// Measured with the populations absolute (this test against the solver before the shift): every
// case below stalled at residual 4e-5 to 4e-4 after 40 000 steps, flow off by up to 0.9 %.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

using namespace qs::lbm;

namespace {

// One sphere of diameter D nodes centred in an n^3 periodic cell (solid fraction pi D^3 / 6 n^3),
// or between pressure faces on z.
DomainSpec sc_cell(int n, double D, Face z) {
  DomainSpec d;
  d.nx = d.ny = d.nz = n;
  d.z = z;
  d.solid.assign(std::size_t(n) * n * n, -1);
  const double c = 0.5 * n, r2 = 0.25 * D * D;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = i + 0.5 - c, y = j + 0.5 - c, zz = k + 0.5 - c;
        if (x * x + y * y + zz * zz < r2) d.solid[i + std::size_t(n) * (j + std::size_t(n) * k)] = 0;
      }
  d.n_objects = 1;
  return d;
}

struct Flow {
  SteadyReport rep;
  double u_mean = 0, force_z = 0;
};

Flow run(const Topology& t, const SchemeChoice& sc, bool pressure, double tol) {
  auto s = make_solver(t, sc, {});
  if (pressure) {
    const double dr = 3e-5;  // rho drop across the cell: u ~ 1e-5, creeping (Re ~ 1e-3)
    s->set_pressure_densities(1 + dr / 2, 1 - dr / 2);
    s->initialize(1 + dr / 2, 1 - dr / 2, {0, 0, 0});
  } else {
    s->set_body_force({0, 0, 1e-6});
  }
  SteadyOptions o;
  o.tolerance = tol;
  o.max_steps = 10000;  // 4x what double needs (~2400 steps)
  Flow f;
  f.rep = run_to_steady(*s, o);
  f.u_mean = s->moments().velocity_sum[2] / double(t.size());
  f.force_z = s->object_forces({})[0].force[2];
  return f;
}

}  // namespace

// The steady tolerance 1e-8 (sc-0125's) in both precisions; float within 1e-4 of double on the
// mean velocity (the drag coefficient's signal: K ~ F / U) and on the sphere's force. The float
// state carries a rounding error of ~6e-8 of g per step, damped over the ~n^2/nu relaxation, so
// its steady flow differs from double's by ~1e-6 relative (measured 5e-8 to 3.2e-6 here); 1e-4
// is the bound asked of K, and the unshifted float missed it by up to 90x.
TEST(FloatShift, ScArrayFloatConvergesLikeDouble) {
  struct Case {
    std::string coll, pres;
    bool pressure;
  };
  for (const Case& c : {Case{"trt", "zou_he", false}, Case{"mrt", "zou_he", false}, Case{"bgk", "zou_he", true},
                        Case{"trt", "regularized", true}}) {
    Topology t(sc_cell(16, 8.0, c.pressure ? Face::pressure : Face::periodic));
    const std::string what = c.coll + (c.pressure ? " " + c.pres + " pressure faces" : " body force");
    const Flow d = run(t, {c.coll, "halfway_bounce_back", c.pres, "double"}, c.pressure, 1e-8);
    const Flow f = run(t, {c.coll, "halfway_bounce_back", c.pres, "float"}, c.pressure, 1e-8);
    ASSERT_TRUE(d.rep.converged) << what;
    EXPECT_TRUE(f.rep.converged) << what << ": float residual " << f.rep.residual << " after " << f.rep.steps;
    EXPECT_NEAR(f.u_mean / d.u_mean, 1.0, 1e-4) << what;
    EXPECT_NEAR(f.force_z / d.force_z, 1.0, 1e-4) << what;
    std::printf("%-36s steps double %ld float %ld, residual float %.2e, u float/double - 1 = %.2e, F %.2e\n",
                what.c_str(), d.rep.steps, f.rep.steps, f.rep.residual, f.u_mean / d.u_mean - 1,
                f.force_z / d.force_z - 1);
  }
}
