#pragma once
// The grain store: plain arrays (structure of arrays), SI units. Spheres only.
#include <cstddef>
#include <vector>

#include "core/types.hpp"

namespace qs::dem {

struct Grains {
  std::vector<Vec3> x;        // centre, m (x, y wrapped into the periodic box by the simulation)
  std::vector<Vec3> v;        // velocity, m/s
  std::vector<Vec3> w;        // angular velocity, rad/s
  std::vector<double> d;      // diameter, m
  std::vector<double> m;      // mass, kg
  std::vector<double> inertia;  // moment of inertia about the centre, kg m^2 (solid sphere: 0.1 m d^2)

  std::size_t size() const { return d.size(); }
  // A solid sphere of the given density at rest.
  void add(const Vec3& centre, double diameter, double density);
};

}  // namespace qs::dem
