// A 1 mm water channel driven by a body force, solved through the installed library's API in SI
// through core/units, against the exact parabola. Exit 0 when the profile matches.
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/units.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

int main() {
  const double width = 1e-3, nu = 1e-6, rho = 1000, G = 10;  // m, m^2/s, kg/m^3, Pa/m
  const int n = 12;                                           // nodes across the channel
  const auto units = qs::Units::from_dx_tau(width / n, 1.0, nu, rho);

  qs::lbm::DomainSpec d;
  d.nx = n;
  d.ny = 1;
  d.nz = 1;
  d.x = qs::lbm::Face::wall;
  d.y = qs::lbm::Face::periodic;
  d.z = qs::lbm::Face::periodic;
  qs::lbm::Topology topo(d);
  qs::lbm::SchemeChoice s;
  s.collision = "trt";
  qs::lbm::CollisionParams p;
  p.tau = units.tau();
  auto solver = qs::lbm::make_solver(topo, s, p);
  solver->set_body_force({0, 0, units.force_density_to_lu(G)});
  qs::lbm::SteadyOptions o;
  o.tolerance = 1e-12;
  o.max_steps = 1000000;
  if (!qs::lbm::run_to_steady(*solver, o).converged) {
    std::fprintf(stderr, "channel did not converge\n");
    return 1;
  }
  std::vector<double> r, u;
  solver->fields(r, u);
  double e2 = 0, n2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = (i + 0.5) * units.dx();
    const double exact = G / (2 * rho * nu) * x * (width - x);
    const double got = units.velocity_to_si(u[3 * std::size_t(topo.node_at(i, 0, 0)) + 2]);
    e2 += (got - exact) * (got - exact);
    n2 += exact * exact;
  }
  const double err = std::sqrt(e2 / n2);
  std::printf("installed quicksand: channel L2 error %.3g (TRT, walls exactly midway)\n", err);
  // TRT with the magic parameter 3/16 reproduces the parabola to round-off; 1e-9 leaves room
  // for the 1e-12 steady residual amplified over the diffusion time.
  return err < 1e-9 ? 0 : 1;
}
