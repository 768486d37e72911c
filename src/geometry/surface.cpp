#include "geometry/surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace qs::geometry {

SurfaceProfile surface_profile(const std::vector<Sphere>& spheres, double lx, double ly, double spacing) {
  if (spheres.empty() || !(lx > 0) || !(ly > 0) || !(spacing > 0))
    throw std::invalid_argument("geometry::surface_profile: need spheres, lx, ly, spacing > 0");
  const int nx = std::max(1, int(std::ceil(lx / spacing))), ny = std::max(1, int(std::ceil(ly / spacing)));
  const double hx = lx / nx, hy = ly / ny;
  std::vector<double> top(std::size_t(nx) * ny, 0.0);
  // Each sphere raises the columns under its footprint (and under its periodic images' footprints).
  for (const auto& s : spheres) {
    const double r = s.radius;
    const int i0 = int(std::floor((s.centre[0] - r) / hx - 0.5)), i1 = int(std::ceil((s.centre[0] + r) / hx - 0.5));
    const int j0 = int(std::floor((s.centre[1] - r) / hy - 0.5)), j1 = int(std::ceil((s.centre[1] + r) / hy - 0.5));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double dx = (i + 0.5) * hx - s.centre[0], dy = (j + 0.5) * hy - s.centre[1];
        const double rho2 = dx * dx + dy * dy;
        if (rho2 >= r * r) continue;
        const int ii = ((i % nx) + nx) % nx, jj = ((j % ny) + ny) % ny;
        double& t = top[std::size_t(ii) + std::size_t(nx) * jj];
        t = std::max(t, s.centre[2] + std::sqrt(r * r - rho2));
      }
  }
  SurfaceProfile p;
  p.samples_per_side = std::max(nx, ny);
  double sum = 0, sum2 = 0;
  p.min = top.front();
  p.max = top.front();
  for (double t : top) {
    sum += t;
    p.min = std::min(p.min, t);
    p.max = std::max(p.max, t);
  }
  p.mean = sum / double(top.size());
  p.open_fraction = double(std::count(top.begin(), top.end(), 0.0)) / double(top.size());
  for (double t : top) sum2 += (t - p.mean) * (t - p.mean);
  p.rms = std::sqrt(sum2 / double(top.size()));
  return p;
}

}  // namespace qs::geometry
