// kind = "flow": channel, duct, sphere array or packing; steady flow; result.json (+ profile.csv
// for channels and ducts, forces.csv for packings).
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <stdexcept>

#include "app/drivers.hpp"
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

// The lattice of a flow scene: grid, faces, the solids (spheres, or a pipe's wall) and the length
// the Reynolds number is read on. One builder per geometry type.
struct FlowLattice {
  geometry::Grid grid;
  std::vector<geometry::Sphere> spheres;
  geometry::Pipe pipe;
  lbm::Face fx = lbm::Face::periodic, fy = lbm::Face::periodic, fz = lbm::Face::periodic;
  double char_length = 0;  // m
  int n_per_cell = 0;      // spheres per periodic cell (sphere arrays)
};

bool is_channel(const scene::GeometrySpec& g) { return g.type == "channel" || g.type == "duct"; }

FlowLattice channel_lattice(const scene::GeometrySpec& geo, bool pressure_driven) {
  FlowLattice L;
  const bool duct = geo.type == "duct";
  const double w = duct ? geo.side : geo.width;
  const int n = duct ? geo.nodes_per_side : geo.nodes_per_width;
  L.grid.dx = w / n;
  L.grid.nx = n;
  L.grid.ny = duct ? n : 1;
  L.fx = lbm::Face::wall;
  if (duct) L.fy = lbm::Face::wall;
  if (pressure_driven) {
    L.fz = lbm::Face::pressure;
    L.grid.nz = std::max(3, int(std::lround(geo.length / L.grid.dx)));
  } else {
    L.grid.nz = 1;
  }
  L.char_length = w;
  return L;
}

FlowLattice pipe_lattice(const scene::GeometrySpec& geo) {
  FlowLattice L;
  L.grid.dx = geo.diameter / geo.nodes_per_diameter;
  L.grid.nx = L.grid.ny = int(std::ceil(geo.nodes_per_diameter)) + 2;  // at least one solid layer around
  L.grid.nz = 1;
  L.pipe.radius = geo.diameter / 2;
  L.pipe.axis = {L.grid.dx * (L.grid.nx / 2.0 + geo.offset[0]), L.grid.dx * (L.grid.ny / 2.0 + geo.offset[1])};
  L.char_length = geo.diameter;
  return L;
}

FlowLattice array_lattice(const scene::GeometrySpec& geo) {
  FlowLattice L;
  L.n_per_cell = geometry::spheres_per_cell(geo.arrangement);
  const double cell = geo.diameter * std::cbrt(L.n_per_cell * M_PI / (6 * geo.solid_fraction));
  const int n = std::max(3, int(std::lround(geo.nodes_per_diameter * cell / geo.diameter)));
  L.grid.dx = cell / n;
  L.grid.nx = L.grid.ny = L.grid.nz = n;
  const Vec3 off = L.grid.dx * Vec3(geo.offset[0], geo.offset[1], geo.offset[2]);
  for (const auto& c : geometry::array_centres(geo.arrangement, cell, off)) L.spheres.push_back({c, geo.diameter / 2});
  L.char_length = geo.diameter;
  return L;
}

FlowLattice packing_lattice(const scene::GeometrySpec& geo, bool pressure_driven, const scene::Reader& reader) {
  FlowLattice L;
  const auto rows = io::read_spheres_csv(geo.file);
  double dmin = 1e300, dsum = 0;
  for (const auto& r : rows) {
    dmin = std::min(dmin, r.d);
    dsum += r.d;
  }
  const auto& b = geo.box;
  auto& grid = L.grid;
  grid.nx = std::max(1, int(std::lround(b[0] * geo.nodes_per_d_min / dmin)));
  grid.dx = b[0] / grid.nx;
  grid.ny = std::max(1, int(std::lround(b[1] / grid.dx)));
  grid.nz = std::max(3, int(std::lround(b[2] / grid.dx)));
  if (std::abs(grid.ny * grid.dx - b[1]) > 1e-6 * b[1])
    reader.fail("geometry.box", fmt::format("ly = {:g} m is not a whole number of lattice spacings dx = lx/nx = {:g} m", b[1], grid.dx));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const bool z_out = !pressure_driven ? (r.z < 0 || r.z > b[2]) : (r.z - r.d / 2 < 0 || r.z + r.d / 2 > b[2]);
    if (r.x < 0 || r.x > b[0] || r.y < 0 || r.y > b[1] || z_out)
      throw InputError(fmt::format("{}:{}: sphere at ({:g}, {:g}, {:g}) m, d = {:g} m lies outside the box "
                                   "[0, {:g}] x [0, {:g}] x [0, {:g}] (geometry.box; with a pressure drop z is not periodic)",
                                   geo.file.string(), i + 2, r.x, r.y, r.z, r.d, b[0], b[1], b[2]));
    L.spheres.push_back({Vec3(r.x, r.y, r.z), r.d / 2});
  }
  if (pressure_driven) L.fz = lbm::Face::pressure;
  L.char_length = dsum / double(rows.size());
  return L;
}

FlowLattice flow_lattice(const scene::FlowScene& sc, const scene::Reader& reader) {
  const auto& geo = sc.geometry;
  const bool pressure_driven = sc.drive.pressure_drop.has_value();
  if (is_channel(geo)) return channel_lattice(geo, pressure_driven);
  if (geo.type == "pipe") return pipe_lattice(geo);
  if (geo.type == "sphere_array") return array_lattice(geo);
  return packing_lattice(geo, pressure_driven, reader);
}

// The key that sets the resolution of this geometry, and its value (for the memory refusal).
std::pair<std::string, double> resolution_key(const scene::GeometrySpec& geo) {
  if (geo.type == "channel") return {"geometry.nodes_per_width", geo.nodes_per_width};
  if (geo.type == "duct") return {"geometry.nodes_per_side", geo.nodes_per_side};
  if (geo.type == "pipe") return {"geometry.nodes_per_diameter", geo.nodes_per_diameter};
  if (geo.type == "sphere_array") return {"lattice.nodes_per_d_min", geo.nodes_per_diameter};
  return {"lattice.nodes_per_d_min", geo.nodes_per_d_min};
}

// The memory the lattice needs, before it is allocated: refused beyond the limit; --dry-run prints
// the plan and the estimated steps (true: stop here).
bool plan_or_dry_run(const scene::FlowScene& sc, const FlowLattice& L, const Units& units, const RunOptions& opt) {
  const auto& geo = sc.geometry;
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
    const auto [key, resolution] = resolution_key(geo);
    refuse_oversize_lattice(sc.name, plan, limit, key, resolution);
    return false;
  }
  // Pressure faces: the drop diffuses along z through the pores (k: the plane channel's W^2/12, a
  // packing's Kozeny-Carman); a body force: momentum across the channel or the cell.
  const double nu = units.nu_lu(), porosity = plan.fluid_nodes / double(grid.cells());
  // (a duct's slowest mode decays twice as fast as a channel's: confined across x and y)
  double len = geo.type == "packing" ? L.char_length / grid.dx : geo.type == "duct" ? grid.nx / std::sqrt(2.0) : grid.nx;
  double D = nu;
  if (L.fz == lbm::Face::pressure) {
    const double d = L.char_length / grid.dx;
    const double k = is_channel(geo) ? double(grid.nx * grid.nx) / 12 : lbm::kozeny_carman_permeability(d, porosity);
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
  lbm::DomainSpec domain = sc.geometry.type == "pipe" ? coupling::pipe_domain(L.pipe, grid, want_q)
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

// The drive in lattice units: the gradient G (a force density or a pressure gradient) and the drop
// dp over the distance it acts on (a pipe's periodic layer stands for geometry.length of pipe).
struct DriveLu {
  double G = 0, dp = 0;
};

DriveLu drive_lu(const scene::FlowScene& sc, const FlowLattice& L, const Units& units) {
  const auto& grid = L.grid;
  const double Lz = L.fz == lbm::Face::pressure ? grid.nz - 1 : sc.geometry.type == "pipe" ? sc.geometry.length / grid.dx : grid.nz;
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
void apply_drive(lbm::FlowSolver& solver, const scene::FlowScene& sc, const FlowLattice& L, const lbm::Topology& topo,
                 const Units& units, const DriveLu& d) {
  const auto& geo = sc.geometry;
  const bool pressure_driven = sc.drive.pressure_drop.has_value();
  refuse_zero_drive(sc.name, pressure_driven ? *sc.drive.pressure_drop : *sc.drive.body_force,
                    pressure_driven ? "drive.pressure_drop" : "drive.body_force");
  warn_if_high_mach(sc.name, lbm::PeakVelocityInput{std::abs(d.G), units.nu_lu(), L.char_length / L.grid.dx,
                                                    double(topo.size()) / double(topo.cells()), is_channel(geo) || geo.type == "pipe"});
  if (geo.type == "sphere_array")
    warn_if_underresolved(sc.name, geo.diameter / L.grid.dx, sc.lattice.solid_boundary, "lattice.nodes_per_d_min");
  else if (geo.type == "packing")
    warn_if_underresolved(sc.name, geo.nodes_per_d_min, sc.lattice.solid_boundary, "lattice.nodes_per_d_min");
  if (L.fz == lbm::Face::pressure) {
    const double drho = 3 * d.dp;
    solver.set_pressure_densities(1 + drho / 2, 1 - drho / 2);
    solver.initialize(1 + drho / 2, 1 - drho / 2, {0, 0, 0});
  } else {
    solver.set_body_force({0, 0, d.G});  // a mean pressure gradient in a periodic cell is a body force
  }
}

lbm::SteadyReport solve_steady(lbm::FlowSolver& solver, const scene::FlowScene& sc, Progress& progress) {
  lbm::SteadyOptions so;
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
struct Solved {
  const lbm::FlowSolver& solver;
  const lbm::Topology& topo;
  const Units& units;
  const lbm::SteadyReport& rep;
  double t_solve;
  std::vector<lbm::ObjectForce> forces;
  lbm::Moments m;
};

void add_common(io::Json& j, const scene::FlowScene& sc, const FlowLattice& L, const DriveLu& d, const Solved& s,
                const lbm::CollisionParams& cp, const lbm::SchemeChoice& schemes) {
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
  j["solid_fraction"] = sc.geometry.type == "sphere_array" ? sc.geometry.solid_fraction : 1 - porosity;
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
  j["geometry"] = {{"type", sc.geometry.type}};
}

// The sphere array: the whole force per sphere of the pressure-driven problem, momentum exchange
// (G V_fluid in total) plus the mean-pressure part G V_solid, i.e. G V_cell / n at steady state.
void add_sphere_array(io::Json& j, const scene::GeometrySpec& geo, const FlowLattice& L, const DriveLu& d, const Solved& s,
                      double mu) {
  const double cells = double(s.topo.cells());
  double Fs = 0;
  for (std::size_t i = 0; i < L.spheres.size(); ++i) Fs += s.forces[i].force[2];
  const double v_solid = cells - double(s.topo.size());
  const double F_sphere = s.units.force_to_si((Fs + d.G * v_solid) / double(L.n_per_cell));
  const double U = s.units.velocity_to_si(s.m.velocity_sum[2] / cells);
  j["drag_K"] = coupling::drag_coefficient_K(F_sphere, mu, geo.diameter / 2, U);
  j["force_per_sphere"] = F_sphere;
  j["geometry"]["arrangement"] = geo.arrangement;
  j["geometry"]["solid_fraction"] = geo.solid_fraction;
  j["geometry"]["diameter"] = geo.diameter;
  j["geometry"]["nodes_per_diameter"] = geo.diameter / L.grid.dx;
  j["geometry"]["cell_nodes"] = L.grid.nx;
  j["geometry"]["lattice_solid_fraction"] = 1 - double(s.topo.size()) / cells;
  j["geometry"]["offset"] = geo.offset;
}

// Channels and ducts: the flow rate through the mid-layer and the mid-line profile against the
// closed forms (profile.csv).
void add_channel(io::Json& j, std::vector<Table>& tables, OutputDir& out, const scene::GeometrySpec& geo, const FlowLattice& L,
                 const DriveLu& d, const Solved& s, double mu) {
  const auto& grid = L.grid;
  const auto& units = s.units;
  const bool duct = geo.type == "duct";
  const int k = grid.nz / 2;
  std::vector<double> rho, u;
  s.solver.fields(rho, u);
  const double G_si = units.force_density_to_si(d.G);  // Pa/m, equal for both drives
  double q_lu = 0;
  for (int jj = 0; jj < grid.ny; ++jj)
    for (int i = 0; i < grid.nx; ++i) q_lu += u[3 * std::size_t(s.topo.node_at(i, jj, k)) + 2];
  const double w = duct ? geo.side : geo.width;
  const double Q = units.velocity_to_si(q_lu) * grid.dx * (duct ? grid.dx : 1.0);
  const double Qex = duct ? coupling::duct_flow_rate(G_si, mu, w) : coupling::channel_flow_rate(G_si, mu, w);
  j["flow_rate"] = Q;
  j["flow_rate_exact"] = Qex;
  j["flow_rate_error"] = (Q - Qex) / Qex;
  Table prof{"profile", {"x", "u", "u_exact"}, {}};
  double e2 = 0, n2 = 0;
  const int jmid = grid.ny / 2;
  for (int i = 0; i < grid.nx; ++i) {
    const double x = (i + 0.5) * grid.dx;
    const double uu = units.velocity_to_si(u[3 * std::size_t(s.topo.node_at(i, jmid, k)) + 2]);
    const double ue = duct ? coupling::duct_midline_velocity(G_si, mu, w, x) : coupling::channel_velocity(G_si, mu, w, x);
    prof.rows.push_back({x, uu, ue});
    e2 += (uu - ue) * (uu - ue);
    n2 += ue * ue;
  }
  j["profile_l2_error"] = std::sqrt(e2 / n2);
  out.write("profile.csv", [&](const std::filesystem::path& p) { write_csv(p, prof); });
  tables.push_back(std::move(prof));
  j["geometry"]["width"] = w;
  j["geometry"]["nodes"] = duct ? geo.nodes_per_side : geo.nodes_per_width;
}

// The pipe: the lattice flux through the one periodic layer against Hagen-Poiseuille.
void add_pipe(io::Json& j, const scene::GeometrySpec& geo, const FlowLattice& L, const DriveLu& d, const Solved& s, double mu) {
  std::vector<double> rho, u;
  s.solver.fields(rho, u);
  double q_lu = 0;
  for (std::size_t n = 0; n < s.topo.size(); ++n) q_lu += u[3 * n + 2];
  const double G_si = s.units.force_density_to_si(d.G);
  const double Q = s.units.velocity_to_si(q_lu) * L.grid.dx * L.grid.dx;
  const double Qex = coupling::pipe_flow_rate(G_si, mu, geo.diameter / 2);
  j["flow_rate"] = Q;
  j["flow_rate_exact"] = Qex;
  j["flow_rate_error"] = (Q - Qex) / Qex;
  j["geometry"]["diameter"] = geo.diameter;
  j["geometry"]["nodes_per_diameter"] = geo.nodes_per_diameter;
  j["geometry"]["offset"] = geo.offset;
}

// A packing: the force on every grain (forces.csv).
void add_packing(io::Json& j, std::vector<Table>& tables, OutputDir& out, const scene::GeometrySpec& geo, const FlowLattice& L,
                 const Solved& s) {
  Table fc{"forces", {"id", "d", "x", "y", "z", "fx", "fy", "fz"}, {}};
  for (std::size_t i = 0; i < L.spheres.size(); ++i) {
    const auto& sp = L.spheres[i];
    const auto& f = s.forces[i].force;
    fc.rows.push_back({double(i), 2 * sp.radius, sp.centre[0], sp.centre[1], sp.centre[2], s.units.force_to_si(f[0]),
                       s.units.force_to_si(f[1]), s.units.force_to_si(f[2])});
  }
  out.write("forces.csv", [&](const std::filesystem::path& p) { write_csv(p, fc); });
  tables.push_back(std::move(fc));
  j["geometry"]["file"] = geo.file.string();
  j["geometry"]["spheres"] = L.spheres.size();
  j["geometry"]["nodes_per_d_min"] = geo.nodes_per_d_min;
  j["geometry"]["box"] = geo.box;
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
  const auto& geo = sc.geometry;
  const double mu = sc.fluid.density * sc.fluid.kinematic_viscosity;

  // ---- geometry -> grid, faces, solids
  Stopwatch sw;
  const FlowLattice L = flow_lattice(sc, reader);
  const auto& grid = L.grid;
  const Units units = Units::from_dx_tau(grid.dx, sc.lattice.tau, sc.fluid.kinematic_viscosity, sc.fluid.density);
  if (plan_or_dry_run(sc, L, units, opt)) return {};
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
  const DriveLu d = drive_lu(sc, L, units);
  apply_drive(*solver, sc, L, topo, units, d);
  sw = Stopwatch();
  const auto rep = solve_steady(*solver, sc, progress);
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
  add_common(j, sc, L, d, s, cp, schemes);
  if (geo.type == "sphere_array") add_sphere_array(j, geo, L, d, s, mu);
  if (is_channel(geo)) add_channel(j, tables, out, geo, L, d, s, mu);
  if (geo.type == "pipe") add_pipe(j, geo, L, d, s, mu);
  if (geo.type == "packing") add_packing(j, tables, out, geo, L, s);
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
