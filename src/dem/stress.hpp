#pragma once
// Stress from contact forces, the paper's Eq. (1): sigma_rs = (1/V) sum_c f_r^c l_s^c, with f the
// contact force on i (normal plus tangential: the tangential part is needed for the static
// balance to hold exactly) and l the branch vector from j to i; compression is positive.
// Floor contacts are included, their branch vector running from the contact point (z = 0) to the
// grain centre.
//
// Slices: each contact's branch vector is split between the slices its z-extent crosses, in
// proportion to the length inside each (a horizontal branch goes to the slice holding it), so
// that the volume-weighted slices add up to the whole band. In static equilibrium the slice
// sigma_zz then equals the slice-averaged weight of the grains above exactly:
//   sigma_zz(slice) = (1 / (A dz)) * integral over the slice of W(z) dz,
//   W(z) = sum over grains with centre above z of their downward non-contact force,
// which is what `weight_above` reports (from the body forces applied, so it stays meaningful
// under upward seepage, where it can become negative).
#include <cstddef>
#include <vector>

#include "core/types.hpp"

namespace qs::dem {

struct ContactRecord {
  int i = 0;
  int j = -1;           // -1: the floor
  Vec3 branch;          // from j (its periodic image) or the floor contact point to i, m
  Vec3 force;           // on i, N
  double normal = 0.0;  // signed normal force magnitude, N
};

struct SliceStress {
  double z_min = 0.0, z_max = 0.0;  // m
  Mat3 sigma = Mat3::Zero();        // Pa, compression positive
  double sigma_zz = 0.0;            // Pa
  double weight_above = 0.0;        // Pa, slice-averaged downward non-contact force above per area
};

// K slices of [z_min, z_max] over the horizontal area `area`. centres and body_force are per grain.
std::vector<SliceStress> slice_stress(const std::vector<ContactRecord>& contacts, const std::vector<Vec3>& centres,
                                      const std::vector<Vec3>& body_force, double area, int slices, double z_min,
                                      double z_max);
// The whole band [z_min, z_max] as one slice: its sigma.
Mat3 band_stress(const std::vector<ContactRecord>& contacts, const std::vector<Vec3>& centres, double area,
                 double z_min, double z_max);

}  // namespace qs::dem
