// kind = "flow": a geometry (app/flow_geometry.hpp), its lattice, the drive, the steady flow;
// result.json (+ profile.csv for channels and ducts, forces.csv for packings).
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <stdexcept>

#include "app/drivers.hpp"
#include "app/flow_geometry.hpp"
#include "app/guards.hpp"
#include "app/paraview.hpp"
#include "app/result_common.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/units.hpp"
#include "coupling/fields.hpp"
#include "coupling/fixed_bed.hpp"
#include "coupling/flow_reference.hpp"
#include "geometry/grid.hpp"
#include "io/json_out.hpp"
#include "io/spheres_csv.hpp"
#include "lbm/registry.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "scene/flow_scene.hpp"

namespace qs::app {
namespace {

// The memory the lattice needs, before it is allocated: refused beyond the limit; --dry-run prints
// the plan and the estimated steps (true: stop here).
bool plan_or_dry_run(const scene::FlowScene& sc, const FlowLattice& L, const FlowGeometryTraits& t, const Units& units,
                     const RunOptions& opt) {
  const auto& grid = L.grid;
  double solid_volume = 0, solid_area = 0;
  for (const auto& s : L.spheres) {
    solid_volume += 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    solid_area += 4 * M_PI * s.radius * s.radius;
  }
  const auto plan = plan_lattice(grid, solid_volume, solid_area, {L.fx == lbm::Face::wall, L.fy == lbm::Face::wall, false},
                                 sc.lattice.precision);
  const double limit = memory_limit_bytes(opt.max_memory_gib);
  if (!opt.dry_run) {
    refuse_oversize_lattice(sc.name, plan, limit, t.resolution_key, t.resolution);
    return false;
  }
  // Pressure faces: the drop diffuses along z through the pores (k: the plane channel's W^2/12, a
  // packing's Kozeny-Carman); a body force: momentum across the channel or the cell.
  const double nu = units.nu_lu(), porosity = plan.fluid_nodes / double(grid.cells());
  double len = t.mode_length_lu, D = nu;
  if (L.fz == lbm::Face::pressure) {
    const double k = t.conduit_permeability_lu.value_or(lbm::kozeny_carman_permeability(L.char_length / grid.dx, porosity));
    len = grid.nz;
    D = k / (3 * nu * porosity);
  }
  print_dry_run(sc.name, plan, limit, lbm::estimate_steady_steps(len, D, sc.run.tolerance), trial_sweep_rate(sc.lattice), {});
  return true;
}

// The solid map, refused where the spheres touch the pressure faces or leave no fluid path.
lbm::DomainSpec flow_domain(const scene::FlowScene& sc, const FlowLattice& L, const scene::Reader& reader) {
  const auto& grid = L.grid;
  const bool want_q = lbm::scheme_info("solid_boundary", sc.lattice.solid_boundary).needs_wall_distance;
  lbm::DomainSpec domain = L.pipe ? coupling::pipe_domain(*L.pipe, grid, want_q)
                                 : coupling::sphere_domain(L.spheres, grid, L.fx, L.fy, L.fz, want_q);
  if (L.fz == lbm::Face::pressure)
    for (std::size_t c = 0; c < domain.solid.size(); ++c) {
      const std::size_t k = c / (std::size_t(grid.nx) * grid.ny);
      if (domain.solid[c] >= 0 && (k == 0 || k + 1 == std::size_t(grid.nz)))
        reader.fail("geometry.box", "spheres reach the pressure faces z = 0 or z = lz: leave fluid layers above and below");
    }
  // A solid layer spanning the box leaves no path from inlet to outlet: refuse it before the run
  // (otherwise the solver would report a meaningless near-zero permeability after max_steps).
  refuse_no_fluid_path(sc.name, domain.solid, grid,
                       {L.fx == lbm::Face::periodic, L.fy == lbm::Face::periodic, L.fz == lbm::Face::periodic});
  return domain;
}

std::unique_ptr<lbm::Topology> flow_topology(const lbm::DomainSpec& domain, const geometry::Grid& grid, const scene::Reader& reader) {
  try {
    return std::make_unique<lbm::Topology>(domain);
  } catch (const std::invalid_argument& e) {
    reader.fail("geometry", fmt::format("{} ({} x {} x {} lattice): there is no fluid to solve for; lower the solid "
                                        "fraction or the grain sizes, or refine the lattice",
                                        e.what(), grid.nx, grid.ny, grid.nz));
  }
  return nullptr;
}

// The drive in lattice units, over the distance it acts on (a pipe's periodic layer stands for
// geometry.length of pipe).
DriveLu drive_lu(const scene::FlowScene& sc, const FlowLattice& L, const FlowGeometryTraits& t, const Units& units) {
  const auto& grid = L.grid;
  const double Lz = L.fz == lbm::Face::pressure ? grid.nz - 1 : t.drive_length_lu.value_or(grid.nz);
  DriveLu d;
  if (sc.drive.pressure_drop) {
    d.dp = units.pressure_to_lu(*sc.drive.pressure_drop);
    d.G = d.dp / Lz;
  } else {
    d.G = units.force_density_to_lu(*sc.drive.body_force);
    d.dp = d.G * Lz;
  }
  return d;
}

// The guards on the drive (zero, Mach, resolution), and the drive set on the solver.
void apply_drive(lbm::FlowSolver& solver, const scene::FlowScene& sc, const FlowLattice& L, const FlowGeometryTraits& t,
                 const lbm::Topology& topo, const Units& units, const DriveLu& d) {
  const bool pressure_driven = sc.drive.pressure_drop.has_value();
  refuse_zero_drive(sc.name, pressure_driven ? *sc.drive.pressure_drop : *sc.drive.body_force,
                    pressure_driven ? "drive.pressure_drop" : "drive.body_force");
  warn_if_high_mach(sc.name, lbm::PeakVelocityInput{std::abs(d.G), units.nu_lu(), L.char_length / L.grid.dx,
                                                    double(topo.size()) / double(topo.cells()), t.conduit});
  if (t.grain_nodes) warn_if_underresolved(sc.name, *t.grain_nodes, sc.lattice.solid_boundary, "lattice.nodes_per_d_min");
  if (L.fz == lbm::Face::pressure) {
    const double drho = 3 * d.dp;
    solver.set_pressure_densities(1 + drho / 2, 1 - drho / 2);
    solver.initialize(1 + drho / 2, 1 - drho / 2, {0, 0, 0});
  } else {
    solver.set_body_force({0, 0, d.G});  // a mean pressure gradient in a periodic cell is a body force
  }
}

lbm::SteadyReport solve_steady(lbm::FlowSolver& solver, const scene::FlowScene& sc, lbm::Face fz, Progress& progress) {
  lbm::SteadyOptions so;
  // a closed (all periodic or walled) domain keeps its mass only where the solid scheme does
  so.hold_mass = fz != lbm::Face::pressure && !lbm::scheme_info("solid_boundary", sc.lattice.solid_boundary).conserves_mass;
  so.max_steps = sc.run.max_steps;
  so.tolerance = sc.run.tolerance;
  so.check_every = sc.run.check_every;
  so.extrapolation_order = sc.run.extrapolation;
  return lbm::run_to_steady(solver, so, [&](long step, const lbm::SteadyOutlook& o, const lbm::Health& h) {
    progress.tick("lbm",
                  {step, o.fraction, o.steps_left, fmt::format("residual {:.1e}", o.target),
                   {{"residual", o.residual}, {"decay_per_window", o.decay_rate}, {"u_max_lu", h.u_max},
                    {"rho_min", h.rho_min}, {"rho_max", h.rho_max}}},
                  "  step {:>8}  residual {:.2e}  max|u| {:.2e} lu  rho [{:.6f}, {:.6f}]", step, o.residual, h.u_max,
                  h.rho_min, h.rho_max);
  });
}

// What every flow scene reports: porosity, velocities, permeability, force balance, the stop
// rule's estimates, Mach and Reynolds numbers, speed, lattice and units.
void add_common(io::Json& j, const scene::FlowScene& sc, const FlowLattice& L, const FlowGeometryTraits& t, const DriveLu& d,
                const Solved& s, const lbm::CollisionParams& cp, const lbm::SchemeChoice& schemes) {
  const auto& grid = L.grid;
  const auto& units = s.units;
  const double cells = double(s.topo.cells());
  const double U_lu = s.m.velocity_sum[2] / cells;
  std::array<double, 3> Fsum{};
  for (const auto& f : s.forces)
    for (int a = 0; a < 3; ++a) Fsum[a] += f.force[a];
  const double area_lu = double(grid.nx) * grid.ny;
  const double drive = L.fz == lbm::Face::pressure ? d.dp * area_lu : d.G * double(s.topo.size());
  const double porosity = double(s.topo.size()) / cells;
  j["porosity"] = porosity;
  j["solid_fraction"] = t.solid_fraction.value_or(1 - porosity);
  j["superficial_velocity"] = units.velocity_to_si(U_lu);
  j["interstitial_velocity"] = units.velocity_to_si(s.m.velocity_sum[2] / double(s.topo.size()));
  j["permeability"] = U_lu != 0 ? units.nu_lu() * U_lu / d.G * grid.dx * grid.dx : 0.0;
  j["total_force"] = {units.force_to_si(Fsum[0]), units.force_to_si(Fsum[1]), units.force_to_si(Fsum[2])};
  j["driving_force"] = units.force_to_si(drive);
  j["force_balance_error"] = drive != 0 ? std::abs(Fsum[2] - drive) / drive : 0.0;
  j["steps"] = s.rep.steps;
  j["converged"] = s.rep.converged;
  j["residual"] = s.rep.residual;
  // The extrapolated distance to the steady state (lbm/steady.hpp; the stop here is still the
  // window rule, residual < run.tolerance): relative, of the total force, the worst object's force
  // and the velocity sum, from the decay of the change per window.
  // null while no decay has been seen (a run stopped in its first windows).
  const auto finite = [](double x) { return std::isfinite(x) ? io::Json(x) : io::Json(nullptr); };
  j["error_estimate"] = finite(s.rep.error_estimate);
  j["steady_estimate"] = {{"total_force", finite(s.rep.total_force_error)}, {"object_force", finite(s.rep.object_force_error)},
                          {"velocity", finite(s.rep.velocity_error)}, {"decay_per_window", finite(s.rep.decay_rate)},
                          {"window", s.rep.window}, {"extrapolations", s.rep.extrapolations}};
  // What a leaking solid scheme lost per step in a closed domain and got back (SteadyOptions::
  // hold_mass); null where the mass is held by the scheme or by the pressure faces.
  j["mass_leak_per_step"] = s.rep.mass_leak_per_step != 0 ? io::Json(s.rep.mass_leak_per_step) : io::Json(nullptr);
  j["mach"] = s.solver.health().u_max / std::sqrt(1.0 / 3.0);
  j["reynolds"] = std::abs(units.velocity_to_si(U_lu)) * L.char_length / sc.fluid.kinematic_viscosity;
  j["pressure_drop_lu"] = d.dp;
  j["pressure_drop"] = units.pressure_to_si(d.dp);
  j["body_force_lu"] = L.fz == lbm::Face::pressure ? 0.0 : d.G;
  // Fluid-node updates per second: of the whole solve (monitor, extrapolation and set-up included),
  // and of the sweeps alone (the kernel's rate, what make bench compares).
  const double nodes = double(s.topo.size());
  j["mlups"] = nodes * double(s.rep.steps) / s.t_solve / 1e6;
  j["mlups_sweep"] = s.rep.sweep_seconds > 0 ? nodes * double(s.rep.steps_run) / s.rep.sweep_seconds / 1e6 : 0.0;
  j["fluid_nodes"] = s.topo.size();
  j["lattice"] = {{"accuracy", sc.lattice.accuracy.name}, {"collision", schemes.collision}, {"tau", cp.tau}, {"magic", cp.magic},
                  {"solid_boundary", schemes.solid}, {"pressure_boundary", schemes.pressure},
                  {"precision", schemes.precision}, {"nx", grid.nx}, {"ny", grid.ny}, {"nz", grid.nz}};
  j["units"] = units_json(units);
  j["geometry"] = {{"type", scene::geometry_type(sc.geometry)}};
}

void write_paraview(OutputDir& out, const FlowLattice& L, const lbm::DomainSpec& domain, const Solved& s, Progress& progress) {
  write_fields_vti(out, "fields.vti", coupling::field_snapshot(s.solver, domain.solid, L.grid, s.units), progress);
  if (L.spheres.empty()) return;
  std::vector<Vec3> centres, F;
  std::vector<double> d;
  for (std::size_t i = 0; i < L.spheres.size(); ++i) {
    centres.push_back(L.spheres[i].centre);
    d.push_back(2 * L.spheres[i].radius);
    const auto& f = s.forces[i].force;
    F.push_back(s.units.force_to_si(1.0) * Vec3(f[0], f[1], f[2]));
  }
  write_grains_vtp(out, "grains.vtp", centres, d, F, {}, progress);
}

}  // namespace

// Read the scene, the lattice of its geometry, refuse what cannot run, the drive, the steady
// solve, then what every scene reports and what its geometry adds.
RunOutput run_flow(const scene::Reader& reader, const RunOptions& opt) {
  Stopwatch total;
  const scene::SchemeNames names = registered_schemes();
  const auto sc = scene::read_flow_scene(reader, names);
  reader.finish();
  Progress progress(opt.quiet);
  StageLog stages;
  const double mu = sc.fluid.density * sc.fluid.kinematic_viscosity;

  // ---- geometry -> grid, faces, solids
  Stopwatch sw;
  const FlowLattice L = flow_lattice(sc.geometry, sc.drive.pressure_drop.has_value(), reader);
  const FlowGeometryTraits traits = flow_geometry_traits(sc.geometry, L);
  const auto& grid = L.grid;
  const Units units = Units::from_dx_tau(grid.dx, sc.lattice.tau, sc.fluid.kinematic_viscosity, sc.fluid.density);
  if (plan_or_dry_run(sc, L, traits, units, opt)) return {};
  OutputDir out = claim_output(reader, opt);
  const lbm::DomainSpec domain = flow_domain(sc, L, reader);
  const auto topo_ptr = flow_topology(domain, grid, reader);
  const lbm::Topology& topo = *topo_ptr;
  stages.add("geometry", sw.seconds());
  progress.line("{}: {} x {} x {} lattice, {} fluid nodes, dx = {:.4g} m, dt = {:.4g} s", sc.name, grid.nx, grid.ny,
                grid.nz, topo.size(), units.dx(), units.dt());

  // ---- solver, drive, steady state
  lbm::CollisionParams cp;
  cp.tau = sc.lattice.tau;
  cp.magic = sc.lattice.magic;
  cp.bulk_tau = sc.lattice.bulk_tau;
  const lbm::SchemeChoice schemes{sc.lattice.collision, sc.lattice.solid_boundary, sc.lattice.pressure_boundary,
                                  sc.lattice.precision};
  auto solver = lbm::make_solver(topo, schemes, cp);
  const DriveLu d = drive_lu(sc, L, traits, units);
  apply_drive(*solver, sc, L, traits, topo, units, d);
  sw = Stopwatch();
  const auto rep = solve_steady(*solver, sc, L.fz, progress);
  const double t_solve = sw.seconds();
  stages.add("lbm", t_solve);
  if (!rep.converged)
    Progress::warn("{}: not converged after {} steps (residual {:.2e} > run.tolerance {:.1e}); raise run.max_steps",
                   sc.name, rep.steps, rep.residual, sc.run.tolerance);
  progress.line("  {} after {} steps, {:.1f} s ({:.1f} MLUPS)", rep.converged ? "converged" : "stopped", rep.steps, t_solve,
                double(topo.size()) * double(rep.steps) / t_solve / 1e6);

  // ---- results
  const Solved s{*solver, topo, units, rep, t_solve, solver->object_forces({}), solver->moments()};
  std::vector<Table> tables;
  io::Json j = result_header("flow", sc.name, opt, sc.lattice.precision);
  add_common(j, sc, L, traits, d, s, cp, schemes);
  add_geometry(j, tables, out, sc.geometry, L, d, s, mu);
  if (sc.output.fields) write_paraview(out, L, domain, s, progress);
  stages.add("output", 0.0);
  j["stages"] = stages.json();
  j["wall_time_s"] = total.seconds();
  write_result(out, j);
  progress.line("  wrote {}", (opt.out_dir / "result.json").string());
  return {std::move(j), std::move(tables)};
}

std::vector<lbm::SchemeInfo> all_schemes() { return lbm::registered_schemes(); }

io::Json scheme_card(const lbm::SchemeInfo& s) {
  const auto str = [](std::string_view v) { return std::string(v); };
  return {{"kind", str(s.kind)},
          {"name", str(s.name)},
          {"summary", str(s.summary)},
          {"reference", str(s.reference)},
          {"order", str(s.order)},
          {"caveats", str(s.caveats)},
          {"claimed_order", s.claimed_order},
          {"needs_wall_distance", s.needs_wall_distance},
          {"needs_second_node", s.needs_second_node},
          {"tau_free_steady", s.tau_free_steady},
          {"validation_tau", s.validation_tau},
          {"conserves_mass", s.conserves_mass},
          {"extra", lbm::is_extra_scheme(s.kind, s.name)}};
}

void print_schemes(bool json) {
  if (json) {
    io::Json l = io::Json::array();
    for (const auto& s : all_schemes()) l.push_back(scheme_card(s));
    fmt::print("{}\n", l.dump(1));
    return;
  }
  for (const auto& s : all_schemes()) {
    fmt::print("{:<18} {:<22} order {}\n", s.kind, s.name, s.order);
    fmt::print("{:<18} {:<22} {}\n", "", "", s.summary);
    fmt::print("{:<18} {:<22} ref: {}\n", "", "", s.reference);
    fmt::print("{:<18} {:<22} caveats: {}\n\n", "", "", s.caveats);
  }
}

}  // namespace qs::app
