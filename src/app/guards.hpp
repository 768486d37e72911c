#pragma once
// Checks before a flow solve that cannot refuse the run but change what its numbers are worth:
// the expected Mach number and the resolution of the smallest grain. Each warning (printed even
// with --quiet) says what it costs in accuracy and which key to change. tau <= 1/2 is refused
// by the scene reader (lattice.tau must be above 0.5).
#include <string>

namespace qs::app {

// Drive and geometry in lattice units. length_lu: the channel width (channel/duct) or the mean
// grain diameter (sphere arrays, packings); porosity: 1 for channels.
struct MachGuardInput {
  double gradient_lu = 0;  // |dp/dz| or body force density
  double nu_lu = 0;
  double length_lu = 0;
  double porosity = 1;
  bool channel = false;
};

// Peak velocity expected before running (lattice units):
//   channel:  u_peak = G W^2 / (8 nu)                       (plane Poiseuille, exact for a channel)
//   porous:   U = G d^2 eps^3 / (180 (1 - eps)^2 nu)        (Kozeny-Carman superficial velocity)
//             u_peak = 3 U / eps                             (pore peak ~ 3x the interstitial mean)
// For the sc array at c = 0.125 Kozeny-Carman overestimates U by about 2.3x against Zick & Homsy,
// so the warning comes early rather than late.
double expected_peak_velocity_lu(const MachGuardInput& in);

// Warns when the expected Mach number u_peak / c_s exceeds 0.1. Returns the estimate.
double warn_if_high_mach(const std::string& scene, const MachGuardInput& in);

// Warns when the smallest grain has fewer than 6 nodes per diameter; names the resolution key.
// solid_boundary selects which measured sc-drag errors are quoted.
void warn_if_underresolved(const std::string& scene, double nodes_per_d_min, const std::string& solid_boundary,
                           const std::string& key);

// Throws InputError (exit 2) for a zero drive: every flow result (permeability, drag K) is a ratio
// to the drive and would be 0/0. key: "drive.pressure_drop" or "drive.body_force".
void refuse_zero_drive(const std::string& scene, double drive_si, const std::string& key);

}  // namespace qs::app
