#pragma once
// Checks before a flow solve. Warnings (printed even with --quiet) for what changes what the
// numbers are worth: the expected Mach number and the resolution of the smallest grain; each says
// what it costs in accuracy and which key to change. Refusals (InputError, exit 2) for what would
// give a meaningless number: a zero drive, grains under 3 nodes, a box with no fluid path along
// the drive. tau <= 1/2 is refused by the scene reader (lattice.tau must be above 0.5).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/grid.hpp"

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
// solid_boundary selects which measured sc-drag errors are quoted. Below 3 nodes it refuses
// (InputError): a grain is then 1 to 8 voxels and the sc drag is off by -29% (2.5 nodes) to -84%
// (1.9 nodes, one voxel), against +6% at 3 (tests/integration/stability).
void warn_if_underresolved(const std::string& scene, double nodes_per_d_min, const std::string& solid_boundary,
                           const std::string& key);

// Throws InputError (exit 2) for a zero drive: every flow result (permeability, drag K) is a ratio
// to the drive and would be 0/0. key: "drive.pressure_drop" or "drive.body_force".
void refuse_zero_drive(const std::string& scene, double drive_si, const std::string& key);

// Throws InputError (exit 2) when no fluid path joins the two pressure faces (or winds around the
// periodic drive axis for a body force): the flow would be 0 and the permeability 0, drag 0/0.
// solid: voxelize's map; periodic: per axis whether it wraps; axis: the drive (2 = z).
// The message names the closed layer, its position in m, and the keys to change.
void refuse_no_fluid_path(const std::string& scene, const std::vector<int32_t>& solid, const geometry::Grid& g,
                          const std::array<bool, 3>& periodic, int axis = 2);

}  // namespace qs::app
