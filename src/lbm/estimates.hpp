#pragma once
// Estimates made before a solve, in lattice units: the peak velocity a drive will give (the Mach
// guard), the Kozeny-Carman permeability of a packing, and the steps to a steady state (the dry
// run's plan).
namespace qs::lbm {

// Kozeny-Carman: k = d^2 n^3 / (180 (1 - n)^2) for spheres of diameter d at porosity n.
double kozeny_carman_permeability(double d, double porosity);

// Drive and geometry. length: the channel width (channel/duct) or the mean grain diameter
// (sphere arrays, packings); porosity: 1 for channels.
struct PeakVelocityInput {
  double gradient = 0;  // |dp/dz| or body force density
  double nu = 0;
  double length = 0;
  double porosity = 1;
  bool channel = false;
};

// Peak velocity expected before running:
//   channel:  u_peak = G W^2 / (8 nu)                       (plane Poiseuille, exact for a channel)
//   porous:   U = G d^2 eps^3 / (180 (1 - eps)^2 nu)        (Kozeny-Carman superficial velocity)
//             u_peak = 3 U / eps                             (pore peak ~ 3x the interstitial mean)
// On the sc array at c = 0.125 Kozeny-Carman overestimates U against Zick & Homsy, so a warning
// built on it comes early rather than late.
double expected_peak_velocity(const PeakVelocityInput& in);

// Steps until the slowest mode of a diffusion over `length` with `diffusivity` has decayed to
// `tol`: L^2 / (pi^2 D) ln(1/tol) (the pressure diffuses through a porous slab like c_s^2 k / nu).
double estimate_steady_steps(double length, double diffusivity, double tol);

}  // namespace qs::lbm
