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
                            double magic = 3.0 / 16.0, const std::string& precision = "double") {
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

}  // namespace qs::lbm::testing
