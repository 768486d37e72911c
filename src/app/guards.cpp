#include "app/guards.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "geometry/connectivity.hpp"

namespace qs::app {

double expected_peak_velocity_lu(const MachGuardInput& in) {
  const double G = std::abs(in.gradient_lu), L = in.length_lu;
  if (in.nu_lu <= 0 || L <= 0) return 0;
  if (in.channel || in.porosity >= 1) return G * L * L / (8 * in.nu_lu);
  const double e = in.porosity;
  const double U = G * L * L * e * e * e / (180 * (1 - e) * (1 - e) * in.nu_lu);
  return 3 * U / e;
}

double warn_if_high_mach(const std::string& scene, const MachGuardInput& in) {
  const double u = expected_peak_velocity_lu(in);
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
        "{}: the smallest grain has {:.2g} nodes per diameter: under 3 a grain is 1 to 8 lattice nodes and the "
        "measured sc-array drag is off by -29% (2.5 nodes) to -84% (1.9 nodes); give {} >= 3 (6 or more for errors "
        "under ~7%)",
        scene, n, key));
  // Measured sc-array drag errors against Zick & Homsy at c = 0.125 (validation/, sc_drag_c0125).
  const char* measured = solid_boundary == "bouzidi"
                             ? "bouzidi gives -6.7% at 8, -2.4% at 12, -0.6% at 16 nodes"
                             : "halfway bounce-back (TRT) gives -5.1% at 10, +5.9% at 16, +2.6% at 24 nodes";
  Progress::warn(
      "{}: the smallest grain has {:.1f} nodes per diameter (fewer than 6): measured sc-array drag errors are {}, so "
      "expect errors above 7% and a staircase surface that can close pore throats; raise {}",
      scene, n, measured, key);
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

}  // namespace qs::app
