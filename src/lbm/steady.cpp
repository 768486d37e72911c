#include "lbm/steady.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"

namespace qs::lbm {
namespace {
double norm3(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
double rel_change(const std::array<double, 3>& now, const std::array<double, 3>& before) {
  const std::array<double, 3> d{now[0] - before[0], now[1] - before[1], now[2] - before[2]};
  const double scale = std::max(norm3(now), norm3(before));
  if (scale == 0.0) return 0.0;  // nothing moves and nothing pushes: trivially steady
  return norm3(d) / scale;
}
std::array<double, 3> total_force(const FlowSolver& s) {
  std::array<double, 3> t{};
  for (const auto& f : s.object_forces({}))
    for (int a = 0; a < 3; ++a) t[a] += f.force[a];
  return t;
}
}  // namespace

SteadyReport run_to_steady(FlowSolver& s, const SteadyOptions& o, const SteadyProgress& progress) {
  const auto& t = s.topology();
  const long window = o.check_every > 0 ? o.check_every : std::max<long>(50, 2L * std::max({t.nx(), t.ny(), t.nz()}));
  SteadyReport r;
  std::array<double, 3> u_prev = s.moments().velocity_sum, f_prev = total_force(s);
  long done = 0;
  while (done < o.max_steps) {
    const long n = std::min(window, o.max_steps - done);
    s.step(n);
    done += n;
    const Health h = s.health();
    if (!h.ok) {
      const auto& x = t.coord(h.bad_node);
      throw DivergenceError(fmt::format(
          "at step {} the state left the valid range at cell ({}, {}, {}) (rho in [{:.4g}, {:.4g}], max |u| = {:.3g} "
          "lattice units); lower the pressure drop or body force (Mach), raise lattice.tau, or refine the lattice",
          s.steps_done(), x[0], x[1], x[2], h.rho_min, h.rho_max, h.u_max));
    }
    const auto u = s.moments().velocity_sum;
    const auto f = total_force(s);
    r.velocity_residual = rel_change(u, u_prev);
    r.force_residual = rel_change(f, f_prev);
    r.residual = std::max(r.velocity_residual, r.force_residual);
    u_prev = u;
    f_prev = f;
    if (progress) progress(s.steps_done(), r.residual, h);
    if (done >= o.min_steps && r.residual < o.tolerance) {
      r.converged = true;
      break;
    }
  }
  r.steps = s.steps_done();
  return r;
}

}  // namespace qs::lbm
