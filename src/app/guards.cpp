#include "app/guards.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/progress.hpp"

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
        "0.1: the compressibility error grows as Ma^2, about {:.0f}% here (1% at Ma = 0.1), and above Ma ~ 0.3 the run "
        "may diverge; lower drive.pressure_drop / drive.body_force, or raise lattice.tau (same SI physics, smaller "
        "lattice velocity)",
        scene, ma, u, in.channel ? "Poiseuille" : "Kozeny-Carman", 100 * ma * ma);
  return ma;
}

void warn_if_underresolved(const std::string& scene, double n, const std::string& solid_boundary,
                           const std::string& key) {
  if (n >= 6) return;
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

}  // namespace qs::app
