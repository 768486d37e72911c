#include "geometry/connectivity.hpp"

#include <limits>
#include <stdexcept>

namespace qs::geometry {
namespace {

// The 18 non-rest D3Q19 directions.
constexpr int kDir[18][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},  {0, -1, 0}, {0, 0, 1},  {0, 0, -1},
                             {1, 1, 0},  {-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}, {1, 0, 1},  {-1, 0, -1},
                             {1, 0, -1}, {-1, 0, 1}, {0, 1, 1},  {0, -1, -1}, {0, 1, -1}, {0, -1, 1}};

// The grid the fill walks: cell index and coordinates, x fastest.
struct Cells {
  const std::vector<int32_t>& solid;
  int n[3];
  std::array<bool, 3> periodic;
  std::size_t count() const { return std::size_t(n[0]) * n[1] * n[2]; }
  std::size_t index(const int x[3]) const { return x[0] + std::size_t(n[0]) * (x[1] + std::size_t(n[1]) * x[2]); }
  void coords(std::size_t c, int x[3]) const {
    x[0] = int(c % std::size_t(n[0]));
    x[1] = int((c / std::size_t(n[0])) % std::size_t(n[1]));
    x[2] = int(c / (std::size_t(n[0]) * n[1]));
  }
};

// The layer across `axis` with the fewest fluid cells.
void tightest_layer(const Cells& g, int axis, FluidPath& out) {
  out.layer_cells = g.count() / std::size_t(g.n[axis]);
  std::vector<std::size_t> layer_fluid(std::size_t(g.n[axis]), 0);
  for (std::size_t c = 0; c < g.count(); ++c) {
    int x[3];
    g.coords(c, x);
    if (g.solid[c] < 0) ++layer_fluid[std::size_t(x[axis])];
  }
  out.tightest_fluid = std::numeric_limits<std::size_t>::max();
  for (int l = 0; l < g.n[axis]; ++l)
    if (layer_fluid[std::size_t(l)] < out.tightest_fluid) {
      out.tightest_fluid = layer_fluid[std::size_t(l)];
      out.tightest_layer = l;
    }
}

// Breadth-first fill of the fluid cells. wind[c]: how many times the path to c crossed the
// periodic boundary of `axis` upwards (0 for a non-periodic axis); a node reached twice with
// different windings closes a loop around the axis.
class Fill {
 public:
  static constexpr int kUnseen = std::numeric_limits<int>::min();
  Fill(const Cells& g, int axis) : g_(g), axis_(axis), wind_(g.count(), kUnseen) { queue_.reserve(g.count()); }

  // Fills from the seeds; true when the fill closes a loop around the periodic axis.
  bool from(const std::vector<std::size_t>& seeds) {
    queue_.clear();
    for (std::size_t s : seeds) {
      wind_[s] = 0;
      queue_.push_back(s);
    }
    for (std::size_t head = 0; head < queue_.size(); ++head)
      if (visit(queue_[head])) return true;
    return false;
  }
  bool seen(std::size_t c) const { return wind_[c] != kUnseen; }
  int reach = -1;  // highest layer reached (non-periodic axis)

 private:
  bool visit(std::size_t c) {
    int x[3];
    g_.coords(c, x);
    reach = std::max(reach, x[axis_]);
    for (const auto& d : kDir) {
      int y[3];
      int w = wind_[c];
      if (!neighbour(x, d, y, w)) continue;
      const std::size_t e = g_.index(y);
      if (g_.solid[e] >= 0) continue;
      if (wind_[e] == kUnseen) {
        wind_[e] = w;
        queue_.push_back(e);
      } else if (wind_[e] != w) {
        return true;  // a loop around the periodic axis
      }
    }
    return false;
  }
  // y = x + d wrapped on the periodic axes (w counts the windings of `axis`); false off the grid.
  bool neighbour(const int x[3], const int d[3], int y[3], int& w) const {
    for (int a = 0; a < 3; ++a) {
      y[a] = x[a] + d[a];
      if (y[a] >= 0 && y[a] < g_.n[a]) continue;
      if (!g_.periodic[std::size_t(a)]) return false;
      if (a == axis_) w += y[a] < 0 ? -1 : 1;
      y[a] = (y[a] + g_.n[a]) % g_.n[a];
    }
    return true;
  }

  const Cells& g_;
  int axis_;
  std::vector<int> wind_;
  std::vector<std::size_t> queue_;
};

}  // namespace

FluidPath fluid_path(const std::vector<int32_t>& solid, int nx, int ny, int nz, const std::array<bool, 3>& periodic,
                     int axis) {
  const Cells g{solid, {nx, ny, nz}, periodic};
  if (solid.size() != g.count() || axis < 0 || axis > 2) throw std::invalid_argument("fluid_path: bad grid or axis");
  FluidPath out;
  tightest_layer(g, axis, out);
  Fill fill(g, axis);
  if (!periodic[std::size_t(axis)]) {  // from the first layer: how far it reaches
    std::vector<std::size_t> seeds;
    for (std::size_t c = 0; c < g.count(); ++c) {
      int x[3];
      g.coords(c, x);
      if (x[axis] == 0 && solid[c] < 0) seeds.push_back(c);
    }
    fill.from(seeds);
    out.first_closed_layer = fill.reach + 1;
    out.connected = out.first_closed_layer == g.n[axis];
    return out;
  }
  for (std::size_t c = 0; c < g.count() && !out.connected; ++c)
    if (solid[c] < 0 && !fill.seen(c)) out.connected = fill.from({c});
  return out;
}

}  // namespace qs::geometry
