#include "geometry/connectivity.hpp"

#include <limits>
#include <stdexcept>

namespace qs::geometry {
namespace {

// The 18 non-rest D3Q19 directions.
constexpr int kDir[18][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},  {0, -1, 0}, {0, 0, 1},  {0, 0, -1},
                             {1, 1, 0},  {-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 0, 1},  {-1, 0, -1},
                             {1, 0, -1}, {-1, 0, 1}, {0, 1, 1},  {0, -1, -1}, {0, 1, -1}, {0, -1, 1}};

}  // namespace

FluidPath fluid_path(const std::vector<int32_t>& solid, int nx, int ny, int nz, const std::array<bool, 3>& periodic,
                     int axis) {
  const int n[3] = {nx, ny, nz};
  const std::size_t cells = std::size_t(nx) * ny * nz;
  if (solid.size() != cells || axis < 0 || axis > 2) throw std::invalid_argument("fluid_path: bad grid or axis");
  auto index = [&](const int x[3]) { return x[0] + std::size_t(nx) * (x[1] + std::size_t(ny) * x[2]); };

  FluidPath out;
  out.layer_cells = cells / std::size_t(n[axis]);
  std::vector<std::size_t> layer_fluid(std::size_t(n[axis]), 0);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int x[3] = {i, j, k};
        if (solid[index(x)] < 0) ++layer_fluid[std::size_t(x[axis])];
      }
  out.tightest_fluid = std::numeric_limits<std::size_t>::max();
  for (int l = 0; l < n[axis]; ++l)
    if (layer_fluid[std::size_t(l)] < out.tightest_fluid) {
      out.tightest_fluid = layer_fluid[std::size_t(l)];
      out.tightest_layer = l;
    }

  // Breadth-first fill. wind[c]: how many times the path to c crossed the periodic boundary of
  // `axis` upwards (0 for a non-periodic axis); a node reached twice with different windings closes
  // a loop around the axis.
  constexpr int kUnseen = std::numeric_limits<int>::min();
  std::vector<int> wind(cells, kUnseen);
  std::vector<std::size_t> queue;
  queue.reserve(cells);
  int reach = -1;  // highest layer reached from layer 0 (non-periodic axis)
  auto fill_from = [&](const std::vector<std::size_t>& seeds) {
    queue.clear();
    for (std::size_t s : seeds) {
      wind[s] = 0;
      queue.push_back(s);
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t c = queue[head];
      const int x[3] = {int(c % std::size_t(nx)), int((c / std::size_t(nx)) % std::size_t(ny)),
                        int(c / (std::size_t(nx) * ny))};
      reach = std::max(reach, x[axis]);
      for (const auto& d : kDir) {
        int y[3];
        int w = wind[c];
        bool ok = true;
        for (int a = 0; a < 3 && ok; ++a) {
          y[a] = x[a] + d[a];
          if (y[a] >= 0 && y[a] < n[a]) continue;
          if (!periodic[std::size_t(a)]) {
            ok = false;
            break;
          }
          if (a == axis) w += y[a] < 0 ? -1 : 1;
          y[a] = (y[a] + n[a]) % n[a];
        }
        if (!ok) continue;
        const std::size_t e = index(y);
        if (solid[e] >= 0) continue;
        if (wind[e] == kUnseen) {
          wind[e] = w;
          queue.push_back(e);
        } else if (wind[e] != w) {
          return true;  // a loop around the periodic axis
        }
      }
    }
    return false;
  };

  if (!periodic[std::size_t(axis)]) {
    std::vector<std::size_t> seeds;
    for (std::size_t c = 0; c < cells; ++c) {
      const int x[3] = {int(c % std::size_t(nx)), int((c / std::size_t(nx)) % std::size_t(ny)),
                        int(c / (std::size_t(nx) * ny))};
      if (x[axis] == 0 && solid[c] < 0) seeds.push_back(c);
    }
    fill_from(seeds);
    out.first_closed_layer = reach + 1;
    out.connected = out.first_closed_layer == n[axis];
    return out;
  }
  for (std::size_t c = 0; c < cells && !out.connected; ++c)
    if (solid[c] < 0 && wind[c] == kUnseen) out.connected = fill_from({c});
  return out;
}

}  // namespace qs::geometry
