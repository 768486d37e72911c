#include "dem/stress.hpp"

#include <algorithm>
#include <stdexcept>

namespace qs::dem {

std::vector<SliceStress> slice_stress(const std::vector<ContactRecord>& contacts, const std::vector<Vec3>& centres,
                                      const std::vector<Vec3>& body_force, double area, int slices, double z_min,
                                      double z_max) {
  if (slices < 1 || !(z_max > z_min) || !(area > 0.0))
    throw std::invalid_argument("dem::slice_stress: need slices >= 1, z_max > z_min, area > 0");
  const double dz = (z_max - z_min) / slices;
  std::vector<SliceStress> out(static_cast<std::size_t>(slices));
  for (int k = 0; k < slices; ++k) {
    out[k].z_min = z_min + k * dz;
    out[k].z_max = k + 1 == slices ? z_max : z_min + (k + 1) * dz;
  }
  for (const auto& c : contacts) {
    const double zi = centres[c.i].z(), zj = zi - c.branch.z();
    const double lo = std::min(zi, zj), hi = std::max(zi, zj);
    const Mat3 fl = c.force * c.branch.transpose();
    for (auto& s : out) {
      double frac;
      if (hi > lo) {
        frac = std::max(0.0, std::min(hi, s.z_max) - std::max(lo, s.z_min)) / (hi - lo);
      } else {
        const bool last = &s == &out.back();
        frac = (zi >= s.z_min && (zi < s.z_max || (last && zi <= s.z_max))) ? 1.0 : 0.0;
      }
      if (frac > 0.0) s.sigma += frac * fl;
    }
  }
  for (auto& s : out) {
    const double volume = area * (s.z_max - s.z_min);
    s.sigma /= volume;
    s.sigma_zz = s.sigma(2, 2);
    double w = 0.0;
    for (std::size_t i = 0; i < centres.size(); ++i)
      w += -body_force[i].z() * std::clamp(centres[i].z() - s.z_min, 0.0, s.z_max - s.z_min);
    s.weight_above = w / volume;
  }
  return out;
}

Mat3 band_stress(const std::vector<ContactRecord>& contacts, const std::vector<Vec3>& centres, double area,
                 double z_min, double z_max) {
  const std::vector<Vec3> none(centres.size(), Vec3::Zero());
  return slice_stress(contacts, centres, none, area, 1, z_min, z_max).front().sigma;
}

}  // namespace qs::dem
