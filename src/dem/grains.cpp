#include "dem/grains.hpp"

#include <numbers>

namespace qs::dem {

void Grains::add(const Vec3& centre, double diameter, double density) {
  const double mass = density * std::numbers::pi / 6.0 * diameter * diameter * diameter;
  x.push_back(centre);
  v.push_back(Vec3::Zero());
  w.push_back(Vec3::Zero());
  d.push_back(diameter);
  m.push_back(mass);
  inertia.push_back(0.1 * mass * diameter * diameter);
}

}  // namespace qs::dem
