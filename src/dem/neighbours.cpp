#include "dem/neighbours.hpp"

#include <algorithm>
#include <cmath>

namespace qs::dem {
namespace {
int floor_div(int a, int n) { return a >= 0 ? a / n : -((-a + n - 1) / n); }
}  // namespace

std::vector<Pair> build_pairs(const std::vector<Vec3>& x, const std::vector<double>& d, double lx, double ly,
                              double skin) {
  const int n = static_cast<int>(x.size());
  std::vector<Pair> pairs;
  if (n == 0) return pairs;
  const double dmax = *std::max_element(d.begin(), d.end());
  const double cell = dmax + skin;
  double zlo = x[0].z(), zhi = x[0].z();
  for (const auto& p : x) {
    zlo = std::min(zlo, p.z());
    zhi = std::max(zhi, p.z());
  }
  const int ncx = std::max(1, static_cast<int>(std::floor(lx / cell)));
  const int ncy = std::max(1, static_cast<int>(std::floor(ly / cell)));
  const int ncz = std::max(1, static_cast<int>(std::floor((zhi - zlo) / cell)) + 1);
  const double wx = lx / ncx, wy = ly / ncy;
  // A box narrower than a cell (lx < d_max + skin) has one cell and needs images two boxes away.
  const int kx = static_cast<int>(std::ceil(cell / wx - 1e-12)), ky = static_cast<int>(std::ceil(cell / wy - 1e-12));
  auto cx_of = [&](const Vec3& p) { return std::clamp(static_cast<int>(p.x() / wx), 0, ncx - 1); };
  auto cy_of = [&](const Vec3& p) { return std::clamp(static_cast<int>(p.y() / wy), 0, ncy - 1); };
  auto cz_of = [&](const Vec3& p) { return std::clamp(static_cast<int>((p.z() - zlo) / cell), 0, ncz - 1); };

  const std::size_t ncells = static_cast<std::size_t>(ncx) * ncy * ncz;
  std::vector<int> head(ncells, -1), next(n, -1);
  // Insert in reverse so that each cell's list runs in increasing grain index.
  for (int i = n - 1; i >= 0; --i) {
    const std::size_t c = (static_cast<std::size_t>(cz_of(x[i])) * ncy + cy_of(x[i])) * ncx + cx_of(x[i]);
    next[i] = head[c];
    head[c] = i;
  }
  pairs.reserve(static_cast<std::size_t>(n) * 8);
  for (int i = 0; i < n; ++i) {
    const int cx = cx_of(x[i]), cy = cy_of(x[i]), cz = cz_of(x[i]);
    for (int oz = -1; oz <= 1; ++oz) {
      const int z = cz + oz;
      if (z < 0 || z >= ncz) continue;
      for (int oy = -ky; oy <= ky; ++oy) {
        const int sy = floor_div(cy + oy, ncy), y = cy + oy - sy * ncy;
        for (int ox = -kx; ox <= kx; ++ox) {
          const int sx = floor_div(cx + ox, ncx), xx = cx + ox - sx * ncx;
          const std::size_t c = (static_cast<std::size_t>(z) * ncy + y) * ncx + xx;
          for (int j = head[c]; j >= 0; j = next[j]) {
            if (j < i) continue;
            if (j == i && !(sx > 0 || (sx == 0 && sy > 0))) continue;
            const Vec3 xj = x[j] + Vec3(sx * lx, sy * ly, 0.0);
            const double reach = 0.5 * (d[i] + d[j]) + skin;
            if ((x[i] - xj).squaredNorm() < reach * reach)
              pairs.push_back({i, j, static_cast<std::int8_t>(sx), static_cast<std::int8_t>(sy)});
          }
        }
      }
    }
  }
  return pairs;
}

}  // namespace qs::dem
