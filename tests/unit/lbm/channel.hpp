#pragma once
// A plane channel between halfway bounce-back walls normal to x, periodic in y, flow along z.
#include <cmath>
#include <memory>
#include <vector>

#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

namespace qs::lbm::testing {

struct Channel {
  std::unique_ptr<Topology> topo;
  std::unique_ptr<FlowSolver> solver;
};

inline Channel make_channel(int H, int nz, Face zface, const std::string& coll, double tau,
                            double magic = 3.0 / 16.0, const std::string& precision = "double",
                            const std::string& pressure = "zou_he") {
  DomainSpec d;
  d.nx = H;
  d.ny = 1;
  d.nz = nz;
  d.x = Face::wall;
  d.y = Face::periodic;
  d.z = zface;
  Channel c;
  c.topo = std::make_unique<Topology>(d);
  CollisionParams p;
  p.tau = tau;
  p.magic = magic;
  SchemeChoice s;
  s.collision = coll;
  s.precision = precision;
  s.pressure = pressure;
  c.solver = make_solver(*c.topo, s, p);
  return c;
}

// u_z across the channel at layer k.
inline std::vector<double> profile(const Channel& c, int k) {
  std::vector<double> rho, u;
  c.solver->fields(rho, u);
  std::vector<double> out;
  for (int i = 0; i < c.topo->nx(); ++i) out.push_back(u[3 * std::size_t(c.topo->node_at(i, 0, k)) + 2]);
  return out;
}

inline double l2_error(const std::vector<double>& u, double G, double nu) {
  const double H = double(u.size());
  double e = 0, n = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double x = double(i) + 0.5;
    const double ex = G / (2 * nu) * x * (H - x);
    e += (u[i] - ex) * (u[i] - ex);
    n += ex * ex;
  }
  return std::sqrt(e / n);
}

// The pressure-driven channel (TRT, tau 1, H = 12) between faces of `pressure`: at nz = 9 and 17
// and dRho = 3e-5 and 3e-4, the mid-channel profile against the parabola with G = dRho/3/(nz - 1)
// within `bound_times_intervals`/(nz - 1), the face densities to round-off (and u_x = 0 on the
// inlet face when asked). Returns the errors at dRho = 3e-5 for nz = 9, 17 (for the order check).
inline std::vector<double> check_pressure_channel(const std::string& pressure, double bound_times_intervals,
                                                  const SteadyOptions& steady, bool check_ux = false) {
  const int H = 12;
  const double tau = 1.0, nu = (tau - 0.5) / 3;
  std::vector<double> err;
  for (int nz : {9, 17}) {
    for (double drho : {3e-5, 3e-4}) {
      auto c = make_channel(H, nz, Face::pressure, "trt", tau, 3.0 / 16.0, "double", pressure);
      c.solver->set_pressure_densities(1 + drho / 2, 1 - drho / 2);
      c.solver->initialize(1 + drho / 2, 1 - drho / 2, {0, 0, 0});
      EXPECT_TRUE(run_to_steady(*c.solver, steady).converged) << pressure << " nz " << nz << " drho " << drho;
      const double G = drho / 3 / (nz - 1);
      const double e = l2_error(profile(c, nz / 2), G, nu);
      EXPECT_LT(e, bound_times_intervals / (nz - 1)) << pressure << " nz " << nz << " drho " << drho;
      if (drho == 3e-5) err.push_back(e);
      // The faces hold the imposed density to round-off.
      std::vector<double> rho, u;
      c.solver->fields(rho, u);
      for (int i = 0; i < H; ++i) {
        EXPECT_NEAR(rho[std::size_t(c.topo->node_at(i, 0, 0))], 1 + drho / 2, 1e-14);
        EXPECT_NEAR(rho[std::size_t(c.topo->node_at(i, 0, nz - 1))], 1 - drho / 2, 1e-14);
        if (check_ux) {
          EXPECT_NEAR(u[3 * std::size_t(c.topo->node_at(i, 0, 0))], 0.0, 1e-15);  // u_x = 0 imposed
        }
      }
    }
  }
  return err;
}

}  // namespace qs::lbm::testing
