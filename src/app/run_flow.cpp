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
#include "geometry/grid.hpp"
#include "io/json_out.hpp"
#include "io/spheres_csv.hpp"
#include "lbm/registry.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "scene/flow_scene.hpp"

namespace qs::app {
namespace {

// Flow rate of a square duct of side s under gradient G (Pa/m): the classical series,
// Q = (4 G a^4 / 3 mu) [1 - (192 / pi^5) sum_{n odd} tanh(n pi / 2) / n^5], a = s/2.
double duct_flow_rate(double G, double mu, double s) {
  const double a = s / 2;
  double sum = 0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * M_PI / 2) / std::pow(n, 5);
  return 4 * G * std::pow(a, 4) / (3 * mu) * (1 - 192 / std::pow(M_PI, 5) * sum);
}

}  // namespace

RunOutput run_flow(const scene::Reader& reader, const RunOptions& opt) {
  Stopwatch total;
  const scene::SchemeNames names = registered_schemes();
  const auto sc = scene::read_flow_scene(reader, names);
  reader.finish();
  Progress progress(opt.quiet);
  StageLog stages;
  const auto& geo = sc.geometry;
  const double mu = sc.fluid.density * sc.fluid.kinematic_viscosity;

  // ---- geometry -> grid, faces, spheres
  Stopwatch sw;
  geometry::Grid grid;
  std::vector<geometry::Sphere> spheres;
  geometry::Pipe pipe;
  lbm::Face fx = lbm::Face::periodic, fy = lbm::Face::periodic, fz = lbm::Face::periodic;
  const bool pressure_driven = sc.drive.pressure_drop.has_value();
  double char_length = 0;  // for the Reynolds number
  int n_per_cell = 0;
  if (geo.type == "channel" || geo.type == "duct") {
    const bool duct = geo.type == "duct";
    const double w = duct ? geo.side : geo.width;
    const int n = duct ? geo.nodes_per_side : geo.nodes_per_width;
    grid.dx = w / n;
    grid.nx = n;
    grid.ny = duct ? n : 1;
    fx = lbm::Face::wall;
    if (duct) fy = lbm::Face::wall;
    if (pressure_driven) {
      fz = lbm::Face::pressure;
      grid.nz = std::max(3, int(std::lround(geo.length / grid.dx)));
    } else {
      grid.nz = 1;
    }
    char_length = w;
  } else if (geo.type == "pipe") {
    grid.dx = geo.diameter / geo.nodes_per_diameter;
    grid.nx = grid.ny = int(std::ceil(geo.nodes_per_diameter)) + 2;  // at least one solid layer around
    grid.nz = 1;
    pipe.radius = geo.diameter / 2;
    pipe.axis = {grid.dx * (grid.nx / 2.0 + geo.offset[0]), grid.dx * (grid.ny / 2.0 + geo.offset[1])};
    char_length = geo.diameter;
  } else if (geo.type == "sphere_array") {
    n_per_cell = geometry::spheres_per_cell(geo.arrangement);
    const double L = geo.diameter * std::cbrt(n_per_cell * M_PI / (6 * geo.solid_fraction));
    const int n = std::max(3, int(std::lround(geo.nodes_per_diameter * L / geo.diameter)));
    grid.dx = L / n;
    grid.nx = grid.ny = grid.nz = n;
    const Vec3 off = grid.dx * Vec3(geo.offset[0], geo.offset[1], geo.offset[2]);
    for (const auto& c : geometry::array_centres(geo.arrangement, L, off)) spheres.push_back({c, geo.diameter / 2});
    char_length = geo.diameter;
  } else {  // packing
    const auto rows = io::read_spheres_csv(geo.file);
    double dmin = 1e300, dsum = 0;
    for (const auto& r : rows) {
      dmin = std::min(dmin, r.d);
      dsum += r.d;
    }
    const auto& b = geo.box;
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
      spheres.push_back({Vec3(r.x, r.y, r.z), r.d / 2});
    }
    if (pressure_driven) fz = lbm::Face::pressure;
    char_length = dsum / double(rows.size());
  }
  const Units units = Units::from_dx_tau(grid.dx, sc.lattice.tau, sc.fluid.kinematic_viscosity, sc.fluid.density);

  // ---- memory, before the domain is allocated; --dry-run stops here
  double solid_volume = 0, solid_area = 0;
  for (const auto& s : spheres) {
    solid_volume += 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    solid_area += 4 * M_PI * s.radius * s.radius;
  }
  const auto plan = plan_lattice(grid, solid_volume, solid_area, {fx == lbm::Face::wall, fy == lbm::Face::wall, false},
                                 sc.lattice.precision);
  const double limit = memory_limit_bytes(opt.max_memory_gib);
  const bool channel = geo.type == "channel" || geo.type == "duct";
  const std::string res_key = geo.type == "channel" ? "geometry.nodes_per_width"
                              : geo.type == "duct"  ? "geometry.nodes_per_side"
                              : geo.type == "pipe"  ? "geometry.nodes_per_diameter"
                                                    : "lattice.nodes_per_d_min";
  const double resolution = geo.type == "channel"        ? geo.nodes_per_width
                            : geo.type == "duct"         ? geo.nodes_per_side
                            : geo.type == "sphere_array" || geo.type == "pipe" ? geo.nodes_per_diameter
                                                         : geo.nodes_per_d_min;
  if (opt.dry_run) {
    // Pressure faces: the drop diffuses along z through the pores (k: the plane channel's W^2/12, a
    // packing's Kozeny-Carman); a body force: momentum across the channel or the cell.
    const double nu = units.nu_lu(), porosity = plan.fluid_nodes / double(grid.cells());
    // (a duct's slowest mode decays twice as fast as a channel's: confined across x and y)
    double L = geo.type == "packing" ? char_length / grid.dx : geo.type == "duct" ? grid.nx / std::sqrt(2.0) : grid.nx;
    double D = nu;
    if (fz == lbm::Face::pressure) {
      const double d = char_length / grid.dx;
      const double k = channel ? double(grid.nx * grid.nx) / 12
                               : d * d * std::pow(porosity, 3) / (180 * (1 - porosity) * (1 - porosity));
      L = grid.nz;
      D = k / (3 * nu * porosity);
    }
    print_dry_run(sc.name, plan, limit, estimate_steady_steps(L, D, sc.run.tolerance),
                  trial_sweep_rate(sc.lattice),
                  {});
    return {};
  }
  refuse_oversize_lattice(sc.name, plan, limit, res_key, resolution);
  OutputDir out = claim_output(reader, opt);
  const bool want_q = lbm::scheme_info("solid_boundary", sc.lattice.solid_boundary).needs_wall_distance;
  lbm::DomainSpec domain = geo.type == "pipe" ? coupling::pipe_domain(pipe, grid, want_q)
                                              : coupling::sphere_domain(spheres, grid, fx, fy, fz, want_q);
  if (fz == lbm::Face::pressure)
    for (std::size_t c = 0; c < domain.solid.size(); ++c) {
      const std::size_t k = c / (std::size_t(grid.nx) * grid.ny);
      if (domain.solid[c] >= 0 && (k == 0 || k + 1 == std::size_t(grid.nz)))
        reader.fail("geometry.box", "spheres reach the pressure faces z = 0 or z = lz: leave fluid layers above and below");
    }
  // A solid layer spanning the box leaves no path from inlet to outlet: refuse it before the run
  // (otherwise the solver would report a meaningless near-zero permeability after max_steps).
  refuse_no_fluid_path(sc.name, domain.solid, grid,
                       {fx == lbm::Face::periodic, fy == lbm::Face::periodic, fz == lbm::Face::periodic});
  std::unique_ptr<lbm::Topology> topo_ptr;
  try {
    topo_ptr = std::make_unique<lbm::Topology>(domain);
  } catch (const std::invalid_argument& e) {
    reader.fail("geometry", fmt::format("{} ({} x {} x {} lattice): there is no fluid to solve for; lower the solid "
                                        "fraction or the grain sizes, or refine the lattice",
                                        e.what(), grid.nx, grid.ny, grid.nz));
  }
  const lbm::Topology& topo = *topo_ptr;
  stages.add("geometry", sw.seconds());
  progress.line("{}: {} x {} x {} lattice, {} fluid nodes, dx = {:.4g} m, dt = {:.4g} s", sc.name, grid.nx, grid.ny,
                grid.nz, topo.size(), units.dx(), units.dt());

  // ---- solver and drive
  lbm::CollisionParams cp;
  cp.tau = sc.lattice.tau;
  cp.magic = sc.lattice.magic;
  cp.bulk_tau = sc.lattice.bulk_tau;
  lbm::SchemeChoice schemes{sc.lattice.collision, sc.lattice.solid_boundary, sc.lattice.pressure_boundary,
                            sc.lattice.precision};
  auto solver = lbm::make_solver(topo, schemes, cp);
  double G_lu = 0;  // driving gradient, lattice units (force density or pressure gradient)
  double dp_lu = 0;
  // distance over which dp acts (a pipe's periodic layer stands for geometry.length of pipe)
  const double Lz_lu = fz == lbm::Face::pressure ? grid.nz - 1 : geo.type == "pipe" ? geo.length / grid.dx : grid.nz;
  if (pressure_driven) {
    dp_lu = units.pressure_to_lu(*sc.drive.pressure_drop);
    G_lu = dp_lu / Lz_lu;
  } else {
    G_lu = units.force_density_to_lu(*sc.drive.body_force);
    dp_lu = G_lu * Lz_lu;
  }
  refuse_zero_drive(sc.name, pressure_driven ? *sc.drive.pressure_drop : *sc.drive.body_force,
                    pressure_driven ? "drive.pressure_drop" : "drive.body_force");
  warn_if_high_mach(sc.name, {std::abs(G_lu), units.nu_lu(), char_length / grid.dx, double(topo.size()) / double(topo.cells()),
                              geo.type == "channel" || geo.type == "duct" || geo.type == "pipe"});
  if (geo.type == "sphere_array")
    warn_if_underresolved(sc.name, geo.diameter / grid.dx, sc.lattice.solid_boundary, "lattice.nodes_per_d_min");
  else if (geo.type == "packing")
    warn_if_underresolved(sc.name, geo.nodes_per_d_min, sc.lattice.solid_boundary, "lattice.nodes_per_d_min");
  if (fz == lbm::Face::pressure) {
    const double drho = 3 * dp_lu;
    solver->set_pressure_densities(1 + drho / 2, 1 - drho / 2);
    solver->initialize(1 + drho / 2, 1 - drho / 2, {0, 0, 0});
  } else {
    solver->set_body_force({0, 0, G_lu});  // a mean pressure gradient in a periodic cell is a body force
  }

  // ---- steady state
  sw = Stopwatch();
  lbm::SteadyOptions so;
  so.max_steps = sc.run.max_steps;
  so.tolerance = sc.run.tolerance;
  so.check_every = sc.run.check_every;
  so.extrapolation_order = sc.run.extrapolation;
  const auto rep = lbm::run_to_steady(*solver, so, [&](long step, const lbm::SteadyOutlook& o, const lbm::Health& h) {
    progress.tick("lbm",
                  {step, o.fraction, o.steps_left, fmt::format("residual {:.1e}", o.target),
                   {{"residual", o.residual}, {"decay_per_window", o.decay_rate}, {"u_max_lu", h.u_max},
                    {"rho_min", h.rho_min}, {"rho_max", h.rho_max}}},
                  "  step {:>8}  residual {:.2e}  max|u| {:.2e} lu  rho [{:.6f}, {:.6f}]", step, o.residual, h.u_max,
                  h.rho_min, h.rho_max);
  });
  const double t_solve = sw.seconds();
  stages.add("lbm", t_solve);
  if (!rep.converged)
    Progress::warn("{}: not converged after {} steps (residual {:.2e} > run.tolerance {:.1e}); raise run.max_steps",
                   sc.name, rep.steps, rep.residual, sc.run.tolerance);
  progress.line("  {} after {} steps, {:.1f} s ({:.1f} MLUPS)", rep.converged ? "converged" : "stopped", rep.steps, t_solve,
                double(topo.size()) * double(rep.steps) / t_solve / 1e6);

  // ---- results
  const auto m = solver->moments();
  const auto forces = solver->object_forces({});
  const double cells = double(topo.cells());
  const double U_lu = m.velocity_sum[2] / cells;
  const double nu_lu = units.nu_lu();
  std::array<double, 3> Fsum{};
  for (const auto& f : forces)
    for (int a = 0; a < 3; ++a) Fsum[a] += f.force[a];
  const double area_lu = double(grid.nx) * grid.ny;
  const double drive_lu = fz == lbm::Face::pressure ? dp_lu * area_lu : G_lu * double(topo.size());
  const double porosity = double(topo.size()) / cells;

  std::vector<Table> tables;
  io::Json j = result_header("flow", sc.name, opt, sc.lattice.precision);
  j["porosity"] = porosity;
  j["solid_fraction"] = geo.type == "sphere_array" ? geo.solid_fraction : 1 - porosity;
  j["superficial_velocity"] = units.velocity_to_si(U_lu);
  j["interstitial_velocity"] = units.velocity_to_si(m.velocity_sum[2] / double(topo.size()));
  j["permeability"] = U_lu != 0 ? nu_lu * U_lu / G_lu * grid.dx * grid.dx : 0.0;
  j["total_force"] = {units.force_to_si(Fsum[0]), units.force_to_si(Fsum[1]), units.force_to_si(Fsum[2])};
  j["driving_force"] = units.force_to_si(drive_lu);
  j["force_balance_error"] = drive_lu != 0 ? std::abs(Fsum[2] - drive_lu) / drive_lu : 0.0;
  j["steps"] = rep.steps;
  j["converged"] = rep.converged;
  j["residual"] = rep.residual;
  // The extrapolated distance to the steady state (lbm/steady.hpp; the stop here is still the
  // window rule, residual < run.tolerance): relative, of the total force, the worst object's force
  // and the velocity sum, from the decay of the change per window.
  // null while no decay has been seen (a run stopped in its first windows).
  const auto finite = [](double x) { return std::isfinite(x) ? io::Json(x) : io::Json(nullptr); };
  j["error_estimate"] = finite(rep.error_estimate);
  j["steady_estimate"] = {{"total_force", finite(rep.total_force_error)}, {"object_force", finite(rep.object_force_error)},
                          {"velocity", finite(rep.velocity_error)}, {"decay_per_window", finite(rep.decay_rate)},
                          {"window", rep.window}, {"extrapolations", rep.extrapolations}};
  const double umax = solver->health().u_max;
  j["mach"] = umax / std::sqrt(1.0 / 3.0);
  j["reynolds"] = std::abs(units.velocity_to_si(U_lu)) * char_length / sc.fluid.kinematic_viscosity;
  j["pressure_drop_lu"] = dp_lu;
  j["pressure_drop"] = units.pressure_to_si(dp_lu);
  j["body_force_lu"] = fz == lbm::Face::pressure ? 0.0 : G_lu;
  // Fluid-node updates per second: of the whole solve (monitor, extrapolation and set-up included),
  // and of the sweeps alone (the kernel's rate, what make bench compares).
  j["mlups"] = double(topo.size()) * double(rep.steps) / t_solve / 1e6;
  j["mlups_sweep"] = rep.sweep_seconds > 0 ? double(topo.size()) * double(rep.steps_run) / rep.sweep_seconds / 1e6 : 0.0;
  j["fluid_nodes"] = topo.size();
  j["lattice"] = {{"accuracy", sc.lattice.accuracy.name}, {"collision", schemes.collision}, {"tau", cp.tau}, {"magic", cp.magic},
                  {"solid_boundary", schemes.solid}, {"pressure_boundary", schemes.pressure},
                  {"precision", schemes.precision}, {"nx", grid.nx}, {"ny", grid.ny}, {"nz", grid.nz}};
  j["units"] = units_json(units);
  j["geometry"] = {{"type", geo.type}};
  if (geo.type == "sphere_array") {
    // The whole force per sphere of the pressure-driven problem: momentum exchange (G V_fluid in
    // total) plus the mean-pressure part G V_solid, i.e. G V_cell / n at steady state.
    double Fs = 0;
    for (std::size_t i = 0; i < spheres.size(); ++i) Fs += forces[i].force[2];
    const double v_solid = cells - double(topo.size());
    const double F_sphere = units.force_to_si((Fs + G_lu * v_solid) / double(n_per_cell));
    const double U = units.velocity_to_si(U_lu);
    j["drag_K"] = F_sphere / (6 * M_PI * mu * (geo.diameter / 2) * U);
    j["force_per_sphere"] = F_sphere;
    j["geometry"]["arrangement"] = geo.arrangement;
    j["geometry"]["solid_fraction"] = geo.solid_fraction;
    j["geometry"]["diameter"] = geo.diameter;
    j["geometry"]["nodes_per_diameter"] = geo.diameter / grid.dx;
    j["geometry"]["cell_nodes"] = grid.nx;
    j["geometry"]["lattice_solid_fraction"] = 1 - porosity;
    j["geometry"]["offset"] = geo.offset;
  }
  if (geo.type == "channel" || geo.type == "duct") {
    const bool duct = geo.type == "duct";
    const int k = grid.nz / 2;
    std::vector<double> rho, u;
    solver->fields(rho, u);
    const double G_si = units.force_density_to_si(G_lu);  // Pa/m, equal for both drives
    double q_lu = 0;
    for (int jj = 0; jj < grid.ny; ++jj)
      for (int i = 0; i < grid.nx; ++i) q_lu += u[3 * std::size_t(topo.node_at(i, jj, k)) + 2];
    const double w = duct ? geo.side : geo.width;
    const double Q = units.velocity_to_si(q_lu) * grid.dx * (duct ? grid.dx : 1.0);
    const double Qex = duct ? duct_flow_rate(G_si, mu, w) : G_si * w * w * w / (12 * mu);
    j["flow_rate"] = Q;
    j["flow_rate_exact"] = Qex;
    j["flow_rate_error"] = (Q - Qex) / Qex;
    Table prof{"profile", {"x", "u", "u_exact"}, {}};
    double e2 = 0, n2 = 0;
    const int jmid = grid.ny / 2;
    for (int i = 0; i < grid.nx; ++i) {
      const double x = (i + 0.5) * grid.dx;
      const double uu = units.velocity_to_si(u[3 * std::size_t(topo.node_at(i, jmid, k)) + 2]);
      double ue = G_si / (2 * mu) * x * (w - x);
      if (duct) {  // series solution on the mid-line y = s/2
        const double a = w / 2, X = x - a;
        double sum = 0;
        for (int n = 1; n < 200; n += 2)
          sum += std::pow(-1.0, (n - 1) / 2) * (1 - 1 / std::cosh(n * M_PI / 2)) * std::cos(n * M_PI * X / (2 * a)) /
                 std::pow(n, 3);
        ue = 16 * G_si * a * a / (mu * std::pow(M_PI, 3)) * sum;
      }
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
  if (geo.type == "pipe") {
    // Hagen-Poiseuille: Q = pi G R^4 / (8 mu); the lattice flux through the one periodic layer.
    std::vector<double> rho, u;
    solver->fields(rho, u);
    double q_lu = 0;
    for (std::size_t n = 0; n < topo.size(); ++n) q_lu += u[3 * n + 2];
    const double G_si = units.force_density_to_si(G_lu), R = geo.diameter / 2;
    const double Q = units.velocity_to_si(q_lu) * grid.dx * grid.dx;
    const double Qex = M_PI * G_si * R * R * R * R / (8 * mu);
    j["flow_rate"] = Q;
    j["flow_rate_exact"] = Qex;
    j["flow_rate_error"] = (Q - Qex) / Qex;
    j["geometry"]["diameter"] = geo.diameter;
    j["geometry"]["nodes_per_diameter"] = geo.nodes_per_diameter;
    j["geometry"]["offset"] = geo.offset;
  }
  if (geo.type == "packing") {
    Table fc{"forces", {"id", "d", "x", "y", "z", "fx", "fy", "fz"}, {}};
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const auto& s = spheres[i];
      const auto& f = forces[i].force;
      fc.rows.push_back({double(i), 2 * s.radius, s.centre[0], s.centre[1], s.centre[2], units.force_to_si(f[0]),
                         units.force_to_si(f[1]), units.force_to_si(f[2])});
    }
    out.write("forces.csv", [&](const std::filesystem::path& p) { write_csv(p, fc); });
    tables.push_back(std::move(fc));
    j["geometry"]["file"] = geo.file.string();
    j["geometry"]["spheres"] = spheres.size();
    j["geometry"]["nodes_per_d_min"] = geo.nodes_per_d_min;
    j["geometry"]["box"] = geo.box;
  }
  if (sc.output.fields) {
    write_fields_vti(out, "fields.vti", coupling::field_snapshot(*solver, domain.solid, grid, units), progress);
    if (!spheres.empty()) {
      std::vector<Vec3> centres, F;
      std::vector<double> d;
      for (std::size_t i = 0; i < spheres.size(); ++i) {
        centres.push_back(spheres[i].centre);
        d.push_back(2 * spheres[i].radius);
        const auto& f = forces[i].force;
        F.push_back(units.force_to_si(1.0) * Vec3(f[0], f[1], f[2]));
      }
      write_grains_vtp(out, "grains.vtp", centres, d, F, {}, progress);
    }
  }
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
