#include "geometry/grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace qs::geometry {

std::vector<int32_t> voxelize(const std::vector<Sphere>& spheres, const Grid& g) {
  std::vector<int32_t> solid(g.cells(), -1);
  std::vector<double> best(g.cells(), std::numeric_limits<double>::infinity());
  const int n[3] = {g.nx, g.ny, g.nz};
  for (std::size_t s = 0; s < spheres.size(); ++s) {
    const Vec3 c = spheres[s].centre;
    const double r = spheres[s].radius, r2 = r * r;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = int(std::floor((c[a] - r - g.origin[a]) / g.dx - 0.5)) - 1;
      hi[a] = int(std::ceil((c[a] + r - g.origin[a]) / g.dx - 0.5)) + 1;
      if (!g.periodic[a]) {
        lo[a] = std::max(lo[a], 0);
        hi[a] = std::min(hi[a], n[a] - 1);
      } else if (hi[a] - lo[a] + 1 > n[a]) {
        // A sphere wider than the box along a periodic axis: scan every cell once per image.
      }
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const Vec3 x = g.node(i, j, k);  // unwrapped position: the image is implied
          const double d2 = (x - c).squaredNorm();
          if (!(d2 < r2)) continue;
          int w[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) w[a] = ((w[a] % n[a]) + n[a]) % n[a];
          const std::size_t idx = w[0] + std::size_t(g.nx) * (w[1] + std::size_t(g.ny) * w[2]);
          const double pd = d2 - r2;
          if (pd < best[idx]) {
            best[idx] = pd;
            solid[idx] = int32_t(s);
          }
        }
  }
  return solid;
}

double link_fraction(const Sphere& s, const Grid& g, int i, int j, int k, const int dir[3]) {
  const Vec3 x = g.node(i, j, k);
  const Vec3 d = g.dx * Vec3(dir[0], dir[1], dir[2]);
  const Vec3 L = g.lengths();
  Vec3 c = s.centre;
  for (int a = 0; a < 3; ++a)  // nearest image of the centre to the link's end point
    if (g.periodic[a]) {
      const double e = x[a] + d[a] - c[a];
      c[a] += L[a] * std::round(e / L[a]);
    }
  // |x + t d - c|^2 = r^2, smallest t in [0, 1].
  const Vec3 m = x - c;
  const double A = d.squaredNorm(), B = 2 * m.dot(d), C = m.squaredNorm() - s.radius * s.radius;
  const double disc = B * B - 4 * A * C;
  if (disc < 0) return 0.5;
  const double sq = std::sqrt(disc);
  double t = (-B - sq) / (2 * A);
  if (t < 0) t = (-B + sq) / (2 * A);
  if (!(t > 0) || t > 1) return 0.5;
  return std::max(t, 1e-6);
}

std::vector<int32_t> voxelize(const Pipe& p, const Grid& g) {
  std::vector<int32_t> solid(g.cells(), -1);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const Vec3 x = g.node(i, j, k);
        const double dx = x[0] - p.axis[0], dy = x[1] - p.axis[1];
        if (dx * dx + dy * dy >= p.radius * p.radius) solid[i + std::size_t(g.nx) * (j + std::size_t(g.ny) * k)] = 0;
      }
  return solid;
}

double link_fraction(const Pipe& p, const Grid& g, int i, int j, int k, const int dir[3]) {
  const Vec3 x = g.node(i, j, k);
  const double mx = x[0] - p.axis[0], my = x[1] - p.axis[1];
  const double dx = g.dx * dir[0], dy = g.dx * dir[1];
  // |m + t d|^2 = r^2 from inside (C < 0): the positive root.
  const double A = dx * dx + dy * dy, B = 2 * (mx * dx + my * dy), C = mx * mx + my * my - p.radius * p.radius;
  if (A == 0) return 0.5;
  const double t = (-B + std::sqrt(std::max(0.0, B * B - 4 * A * C))) / (2 * A);
  if (!(t > 0) || t > 1) return 0.5;
  return std::max(t, 1e-6);
}

std::array<double, 3> to_lattice(const Vec3& x, const Grid& g) {
  return {(x[0] - g.origin[0]) / g.dx, (x[1] - g.origin[1]) / g.dx, (x[2] - g.origin[2]) / g.dx};
}

int spheres_per_cell(const std::string& a) {
  if (a == "sc") return 1;
  if (a == "bcc") return 2;
  if (a == "fcc") return 4;
  throw std::invalid_argument("unknown arrangement '" + a + "'");
}

std::vector<Vec3> array_centres(const std::string& a, double L, const Vec3& offset) {
  // The first sphere at the cell centre so that an sc cell holds one whole sphere.
  const Vec3 m(L / 2, L / 2, L / 2);
  std::vector<Vec3> c{m};
  if (a == "bcc") c.push_back(m + Vec3(L / 2, L / 2, L / 2));
  if (a == "fcc") {
    c.push_back(m + Vec3(L / 2, L / 2, 0));
    c.push_back(m + Vec3(L / 2, 0, L / 2));
    c.push_back(m + Vec3(0, L / 2, L / 2));
  }
  if (a != "sc" && a != "bcc" && a != "fcc") throw std::invalid_argument("unknown arrangement '" + a + "'");
  for (auto& x : c) {
    x += offset;
    for (int d = 0; d < 3; ++d) x[d] = std::fmod(std::fmod(x[d], L) + L, L);
  }
  return c;
}

double sphere_volume_in_slab(const Sphere& s, double z0, double z1) {
  // Volume of the part of a ball with |z - zc| <= r inside [z0, z1]: integrate pi (r^2 - h^2).
  const double r = s.radius;
  const double a = std::clamp(z0 - s.centre[2], -r, r), b = std::clamp(z1 - s.centre[2], -r, r);
  if (b <= a) return 0.0;
  auto F = [r](double h) { return M_PI * (r * r * h - h * h * h / 3.0); };
  return F(b) - F(a);
}

}  // namespace qs::geometry
