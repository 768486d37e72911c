#include "dem/placement.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace qs::dem {

Grains place_on_grid(const std::vector<double>& diameters, double density, double lx, double ly,
                     std::uint64_t seed, const GridPlacement& p) {
  Grains g;
  if (diameters.empty()) return g;
  const double dmax = *std::max_element(diameters.begin(), diameters.end());
  if (!(lx >= dmax) || !(ly >= dmax)) throw std::invalid_argument("place_on_grid: box narrower than d_max");
  const double pitch = p.pitch_factor * dmax;
  const int nx = std::max(1, static_cast<int>(std::floor(lx / pitch)));
  const int ny = std::max(1, static_cast<int>(std::floor(ly / pitch)));
  const double px = lx / nx, py = ly / ny;
  // Another stream than the size sampler's (same seed), so sizes and jitter are independent.
  std::mt19937_64 rng(seed ^ 0x9E3779B97F4A7C15ull);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  for (std::size_t k = 0; k < diameters.size(); ++k) {
    const std::size_t layer = k / static_cast<std::size_t>(nx * ny);
    const int site = static_cast<int>(k % static_cast<std::size_t>(nx * ny));
    const int ix = site % nx, iy = site / nx;
    const double d = diameters[k];
    const double jx = p.jitter * std::max(0.0, px - d) * u(), jy = p.jitter * std::max(0.0, py - d) * u();
    const Vec3 c((ix + 0.5) * px + jx, (iy + 0.5) * py + jy, 0.5 * (pitch + dmax) + static_cast<double>(layer) * pitch);
    g.add(c, d, density);
  }
  return g;
}

}  // namespace qs::dem
