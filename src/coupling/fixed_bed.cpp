#include "coupling/fixed_bed.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "core/error.hpp"
#include "lbm/registry.hpp"

namespace qs::coupling {

lbm::DomainSpec sphere_domain(const std::vector<geometry::Sphere>& spheres, const geometry::Grid& g,
                              lbm::Face x, lbm::Face y, lbm::Face z, bool wall_distances) {
  lbm::DomainSpec d;
  d.nx = g.nx;
  d.ny = g.ny;
  d.nz = g.nz;
  d.x = x;
  d.y = y;
  d.z = z;
  d.solid = geometry::voxelize(spheres, g);
  d.n_objects = int(spheres.size());
  if (wall_distances)
    d.wall_distance = [&spheres, g](int i, int j, int k, const int dir[3], int object) {
      return geometry::link_fraction(spheres[std::size_t(object)], g, i, j, k, dir);
    };
  return d;
}

lbm::DomainSpec pipe_domain(const geometry::Pipe& pipe, const geometry::Grid& g, bool wall_distances) {
  lbm::DomainSpec d;
  d.nx = g.nx;
  d.ny = g.ny;
  d.nz = g.nz;
  d.solid = geometry::voxelize(pipe, g);
  d.n_objects = 1;
  if (wall_distances)
    d.wall_distance = [pipe, g](int i, int j, int k, const int dir[3], int) {
      return geometry::link_fraction(pipe, g, i, j, k, dir);
    };
  return d;
}

FixedBed::FixedBed(FixedBedSpec spec)
    : spec_(std::move(spec)),
      units_(Units::from_dx_tau(spec_.grid.dx, spec_.params.tau, spec_.nu, spec_.rho)) {
  const auto& g = spec_.grid;
  auto d = sphere_domain(spec_.spheres, g, lbm::Face::periodic, lbm::Face::periodic, lbm::Face::pressure,
                         lbm::scheme_info("solid_boundary", spec_.schemes.solid).needs_wall_distance);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      for (int k : {0, g.nz - 1})
        if (d.solid[i + std::size_t(g.nx) * (j + std::size_t(g.ny) * k)] >= 0)
          throw InputError(fmt::format(
              "a grain reaches the pressure face at z = {:.4g} m: the flow domain needs fluid layers above and "
              "below the grains",
              g.node(i, j, k)[2]));
  solid_ = d.solid;
  topo_ = std::make_unique<lbm::Topology>(d);
  try {
    solver_ = lbm::make_solver(*topo_, spec_.schemes, spec_.params);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  for (const auto& s : spec_.spheres) centres_lu_.push_back(geometry::to_lattice(s.centre, g));
  volume_lu_.assign(spec_.spheres.size(), 0.0);
  for (int32_t id : solid_)
    if (id >= 0) volume_lu_[std::size_t(id)] += 1.0;
  solver_->set_body_force_layers(spec_.slab_lo, spec_.slab_hi);
  solver_->set_pressure_densities(1.0, 1.0);
}

double FixedBed::lattice_porosity(double z0, double z1) const {
  const auto& g = spec_.grid;
  double fluid = 0, all = 0;
  for (int k = 0; k < g.nz; ++k) {
    const double zc = g.node(0, 0, k)[2];
    const double w = std::max(0.0, std::min(z1, zc + 0.5 * g.dx) - std::max(z0, zc - 0.5 * g.dx)) / g.dx;
    if (w <= 0) continue;
    std::size_t f = 0;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) f += solid_[i + std::size_t(g.nx) * (j + std::size_t(g.ny) * k)] < 0;
    fluid += w * double(f);
    all += w * double(g.nx) * g.ny;
  }
  return all > 0 ? fluid / all : 1.0;
}

double FixedBed::set_gradient(double gradient) {
  const double g_lu = units_.force_density_to_lu(gradient);
  // Warm start: Stokes flow is linear in the drive, so the last solution scaled is nearly steady.
  if (warm_start(gradient)) solver_->scale_deviation(gradient / last_gradient_);
  last_gradient_ = gradient;
  gradient_lu_ = g_lu;
  solver_->set_body_force({0, 0, g_lu});
  return g_lu;
}

std::vector<std::array<double, 3>> FixedBed::grain_forces_lu() const {
  auto f = solver_->object_forces(centres_lu_);
  std::vector<std::array<double, 3>> out(spec_.spheres.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = f[i].force;
    out[i][2] += gradient_lu_ * volume_lu_[i];
  }
  return out;
}

FixedBedSolution FixedBed::solve(double gradient, Progress& progress, const lbm::SteadyHooks& hooks,
                                 std::string_view stage) {
  Stopwatch sw;
  const auto& g = spec_.grid;
  FixedBedSolution s;
  s.gradient = gradient;
  s.gradient_lu = units_.force_density_to_lu(gradient);
  s.sample_length = (spec_.slab_hi - spec_.slab_lo) * g.dx;
  s.pressure_drop = gradient * s.sample_length;
  const bool warm = warm_start(gradient);
  set_gradient(gradient);
  const long start = solver_->steps_done();
  // The stop rule measures the grain forces as reported, momentum exchange + G V_i.
  lbm::SteadyOptions so = spec_.steady;
  so.force_offset.assign(spec_.spheres.size(), {0, 0, 0});
  for (std::size_t i = 0; i < spec_.spheres.size(); ++i) so.force_offset[i][2] = s.gradient_lu * volume_lu_[i];
  // A warm start (the last solution scaled) judges its distance from its first window with the
  // decay measured by the earlier solve of this lattice.
  if (warm) so.known_decay = decay_;
  auto rep = lbm::run_to_steady(*solver_, so, [&](long step, const lbm::SteadyOutlook& o, const lbm::Health& h) {
    const bool extrapolated = so.rule == lbm::StopRule::extrapolated;
    progress.tick(stage,
                  {step - start, o.fraction, o.steps_left,
                   fmt::format("{} {:.1e}", extrapolated ? "distance to steady" : "residual", o.target),
                   {{"residual", o.residual}, {"measure", o.measure}, {"decay_per_window", o.decay_rate}, {"u_max_lu", h.u_max}}},
                  "    lbm step {:>7}  residual {:.2e}  {} {:.2e}  max|u| {:.2e} lu", step - start, o.residual,
                  extrapolated ? "distance" : "residual", o.measure, h.u_max);
  }, hooks);
  if (std::isfinite(rep.settled_decay)) decay_ = rep.settled_decay;
  s.steps = rep.steps - start;
  s.converged = rep.converged;
  s.residual = rep.residual;
  s.decay_rate = rep.decay_rate;
  s.error_estimate = rep.error_estimate;
  s.total_force_error = rep.total_force_error;
  s.grain_force_error = rep.object_force_error;
  s.velocity_error = rep.velocity_error;
  s.window = rep.window;
  s.extrapolations = rep.extrapolations;
  s.met_by_jump = rep.met_by_jump;
  s.steps_run = rep.steps_run;
  s.resumed_at = rep.resumed_at;
  const auto f = solver_->object_forces(centres_lu_);
  const double fu = units_.force_to_si(1.0), tu = units_.torque_to_si(1.0);
  for (std::size_t i = 0; i < spec_.spheres.size(); ++i) {
    Vec3 F(f[i].force[0], f[i].force[1], f[i].force[2]);
    F[2] += s.gradient_lu * volume_lu_[i];  // the mean-gradient part the lattice pressure lacks
    s.force.push_back(fu * F);
    s.torque.push_back(tu * Vec3(f[i].torque[0], f[i].torque[1], f[i].torque[2]));
    s.total += s.force.back();
  }
  const auto m = solver_->moments();
  s.superficial_velocity = units_.velocity_to_si(m.velocity_sum[2] / double(topo_->cells()));
  s.interstitial_velocity = units_.velocity_to_si(m.velocity_sum[2] / double(topo_->size()));
  const auto h = solver_->health();
  s.u_max_lu = h.u_max;
  s.rho_min = h.rho_min;
  s.rho_max = h.rho_max;
  s.wall_time_s = sw.seconds();
  return s;
}

FieldSnapshot FixedBed::fields() const {
  const double n_slab = spec_.slab_hi - spec_.slab_lo;
  const double lo = spec_.slab_lo, G = gradient_lu_;
  return field_snapshot(*solver_, solid_, spec_.grid, units_,
                        [&](int k) { return G * (n_slab - std::clamp(k + 0.5 - lo, 0.0, n_slab)); });
}

}  // namespace qs::coupling
