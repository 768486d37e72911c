#include "app/guards.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "geometry/connectivity.hpp"
#include "lbm/registry.hpp"

namespace qs::app {

double warn_if_high_mach(const std::string& scene, const lbm::PeakVelocityInput& in) {
  const double u = lbm::expected_peak_velocity(in);
  const double ma = u / std::sqrt(1.0 / 3.0);
  if (ma > 0.1)
    Progress::warn(
        "{}: expected Mach number {:.2f} (peak velocity {:.3g} lattice units, from the {} scale of the drive) exceeds "
        "0.1: the compressibility error grows as Ma^2, up to about {:.0f}% here (measured at Ma = 0.1: 0.65% in the "
        "profile of a pressure-driven channel 4 widths long, 0.12% in the sc-array drag), and above Ma ~ 0.3 the run "
        "may diverge; lower drive.pressure_drop / drive.body_force, or raise lattice.tau (same SI physics, smaller "
        "lattice velocity)",
        scene, ma, u, in.channel ? "Poiseuille" : "Kozeny-Carman", 100 * ma * ma);
  return ma;
}

void warn_if_underresolved(const std::string& scene, double n, const std::string& solid_boundary,
                           const std::string& key) {
  if (n >= 6) return;
  if (n < 3)
    throw InputError(fmt::format(
        "{}: the smallest grain has {:.2g} nodes per diameter: under 3 a grain is 1 to 8 lattice nodes and a sphere "
        "array's drag is off by tens of percent (docs/measurement-log.md, stability); give {} >= 3, 6 or more for "
        "the errors validation measures (its sc_drag cases)",
        scene, n, key));
  // The measured errors per scheme and resolution are validation's (sc_drag_* cases, docs/measured-results.md).
  const double order = lbm::scheme_info("solid_boundary", solid_boundary).claimed_order;
  Progress::warn(
      "{}: the smallest grain has {:.1f} nodes per diameter (fewer than 6): {}'s drag error falls like 1/N^{:g} only "
      "once a grain spans many nodes; below 6 expect errors of several percent (validation's sc_drag cases, "
      "docs/measured-results.md) and a staircase surface that can close pore throats; raise {}",
      scene, n, solid_boundary, order, key);
}

void refuse_zero_drive(const std::string& scene, double drive_si, const std::string& key) {
  if (drive_si == 0.0)
    throw InputError(fmt::format("{}: {} = 0: with no drive the fluid stays at rest and permeability and drag are 0/0; "
                                 "give {} > 0",
                                 scene, key, key));
}

void refuse_no_fluid_path(const std::string& scene, const std::vector<int32_t>& solid, const geometry::Grid& g,
                          const std::array<bool, 3>& periodic, int axis) {
  const auto p = geometry::fluid_path(solid, g.nx, g.ny, g.nz, periodic, axis);
  if (p.connected) return;
  const char ax = "xyz"[axis];
  const double pos = g.origin[axis] + (p.tightest_layer + 0.5) * g.dx;
  const std::string where =
      periodic[std::size_t(axis)]
          ? fmt::format("no fluid path winds around the periodic {} axis", ax)
          : fmt::format("the fluid reached from the {} = 0 face stops before layer {} of {}", ax, p.first_closed_layer,
                        axis == 0 ? g.nx : axis == 1 ? g.ny : g.nz);
  throw InputError(fmt::format(
      "{}: no fluid path along {} between the driven faces: {}; the tightest layer is {} = {:.4g} m (layer {}), "
      "{} of its {} nodes fluid. The flow would be zero, the permeability 0 and the drag 0/0. Open the pores there "
      "(move or shrink the grains in geometry.file, or enlarge geometry.box), or, if grains only touch there, raise "
      "the resolution (geometry.nodes_per_d_min / nodes_per_diameter): a staircase surface closes throats narrower "
      "than about one node",
      scene, ax, where, ax, pos, p.tightest_layer, p.tightest_fluid, p.layer_cells));
}

void refuse_implausible_grain_size(const scene::Reader& scene, double d_min, double d_max, const std::string& key_min,
                                   const std::string& key_max) {
  constexpr double kFinest = 1e-6, kCoarsest = 0.1;  // m
  if (d_min >= kFinest && d_max <= kCoarsest) return;
  const bool coarse = d_max > kCoarsest;
  const double d = coarse ? d_max : d_min;
  scene.fail(coarse ? key_max : key_min, fmt::format("a grain of {:g} m is outside the {:g}-{:g} m that this model of sand takes (clay is "
                              "finer, boulders coarser): are the lengths in metres? (a 0.5 mm grain is 0.0005, and "
                              "box sizes in metres too)",
                              d, kFinest, kCoarsest));
}

LatticePlan plan_lattice(const geometry::Grid& g, double solid_volume, double solid_area, const std::array<bool, 3>& walls,
                         const std::string& precision) {
  LatticePlan p;
  p.grid = g;
  const double dx = g.dx, cells = double(g.cells());
  p.fluid_nodes = std::max(0.0, cells - solid_volume / (dx * dx * dx));
  // A face-aligned wall is crossed by 5 directions per node (the axis and 4 diagonals).
  const double nx = g.nx, ny = g.ny, nz = g.nz;
  const double wall_area = 2 * (walls[0] * ny * nz + walls[1] * nx * nz + walls[2] * nx * ny);
  p.links = lbm::kLinksPerArea * solid_area / (dx * dx) + 5 * wall_area;
  p.bytes = lbm::estimate_solver_bytes(g.cells(), std::size_t(p.fluid_nodes), std::size_t(p.links),
                                       precision == "float" ? 4 : 8);
  return p;
}

double memory_limit_bytes(double max_memory_gib) {
  if (max_memory_gib > 0) return max_memory_gib * 1024 * 1024 * 1024;
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024;
  return 0;
}

void refuse_oversize_lattice(const std::string& scene, const LatticePlan& p, double limit_bytes, const std::string& key,
                             double resolution) {
  if (!(limit_bytes > 0) || double(p.bytes) <= limit_bytes) return;
  const double gib = 1024.0 * 1024 * 1024;
  const double fits = resolution * std::cbrt(limit_bytes / double(p.bytes));
  throw InputError(fmt::format(
      "{}: the lattice {} x {} x {} ({:.3g} fluid nodes) needs about {:.1f} GiB, more than the {:.1f} GiB this run may "
      "use (the memory available, or --max-memory): lower {} = {:g} to at most {:.3g} (memory grows as its cube)",
      scene, p.grid.nx, p.grid.ny, p.grid.nz, p.fluid_nodes, double(p.bytes) / gib, limit_bytes / gib, key, resolution,
      std::floor(fits * 10) / 10));
}

double trial_sweep_rate(const scene::LatticeSpec& lattice) {
  lbm::DomainSpec d;
  d.nx = d.ny = d.nz = 48;
  d.n_objects = 1;
  d.solid.assign(d.nx * d.ny * d.nz, -1);
  for (int k = 0; k < d.nz; ++k)
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i) {
        const double x = i + 0.5 - 24, y = j + 0.5 - 24, z = k + 0.5 - 24;
        if (x * x + y * y + z * z < 16 * 16) d.solid[i + 48 * (j + 48 * k)] = 0;
      }
  const lbm::Topology topo(d);
  const lbm::SchemeChoice sc{lattice.collision, lattice.solid_boundary, "zou_he", lattice.precision};
  const auto solver = lbm::make_solver(topo, sc, {lattice.tau, lattice.magic, lattice.bulk_tau});
  solver->set_body_force({0, 0, 1e-6});
  solver->step(3);  // first touch
  // the median of five 10-step sweeps: a machine shared with other work slows some of them
  std::vector<double> rate;
  for (int r = 0; r < 5; ++r) {
    Stopwatch sw;
    solver->step(10);
    rate.push_back(double(topo.size()) * 10 / std::max(1e-9, sw.seconds()));
  }
  std::nth_element(rate.begin(), rate.begin() + 2, rate.end());
  return rate[2];
}

void print_dry_run(const std::string& scene, const LatticePlan& p, double limit_bytes, double steps, double rate,
                   const std::vector<std::string>& extra) {
  const double gib = 1024.0 * 1024 * 1024;
  fmt::print("{}: dry run (nothing is run)\n", scene);
  fmt::print("  lattice {} x {} x {}, dx = {:.4g} m: {:.4g} cells, about {:.4g} fluid nodes, {:.3g} links\n", p.grid.nx,
             p.grid.ny, p.grid.nz, p.grid.dx, double(p.grid.cells()), p.fluid_nodes, p.links);
  fmt::print("  memory about {:.3g} GiB (lattice); limit {}\n", double(p.bytes) / gib,
             limit_bytes > 0 ? fmt::format("{:.3g} GiB", limit_bytes / gib) : std::string("unknown"));
  fmt::print("  LBM steps to the steady state about {:.3g} (the slowest diffusive mode)\n", steps);
  fmt::print("  time about {:.3g} s at {:.3g} M fluid-node updates/s (a 48^3 trial sweep of this build)\n",
             steps * p.fluid_nodes / rate, rate / 1e6);
  for (const auto& e : extra) fmt::print("  {}\n", e);
}

}  // namespace qs::app
