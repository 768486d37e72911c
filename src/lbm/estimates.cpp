#include "lbm/estimates.hpp"

#include <cmath>

namespace qs::lbm {

double kozeny_carman_permeability(double d, double porosity) {
  const double n = porosity;
  return d * d * n * n * n / (180 * (1 - n) * (1 - n));
}

double expected_peak_velocity(const PeakVelocityInput& in) {
  const double G = std::abs(in.gradient), L = in.length;
  if (in.nu <= 0 || L <= 0) return 0;
  if (in.channel || in.porosity >= 1) return G * L * L / (8 * in.nu);
  const double U = kozeny_carman_permeability(L, in.porosity) * G / in.nu;  // Darcy
  return 3 * U / in.porosity;
}

double estimate_steady_steps(double length, double diffusivity, double tol) {
  return length * length / (M_PI * M_PI * diffusivity) * std::log(1 / tol);
}

}  // namespace qs::lbm
