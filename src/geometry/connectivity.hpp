#pragma once
// Does the fluid connect across the box along the drive axis? A flood fill over fluid nodes along
// the 18 D3Q19 links (a corner-only contact carries no population): the check a pressure- or
// body-force-driven run needs before it starts, since a solid layer spanning the box gives zero
// flow, a permeability of 0 and a drag of 0/0, not an error.
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/grid.hpp"

namespace qs::geometry {

struct FluidPath {
  bool connected = false;
  // Non-periodic axis: the first layer (index along `axis`) the fluid reached from layer 0 does not
  // enter (n when connected, 0 when layer 0 has no fluid). Periodic axis: -1.
  int first_closed_layer = -1;
  // The layer with the fewest fluid nodes and that count: where the grains close the box.
  int tightest_layer = 0;
  std::size_t tightest_fluid = 0;
  std::size_t layer_cells = 0;  // cells per layer
};

// solid: per cell, -1 fluid (voxelize's map, x fastest). periodic: per axis, whether links wrap
// (false for walls and pressure faces). Non-periodic axis: fluid must join layer 0 to layer n-1.
// Periodic axis: some fluid path must wind once around the axis.
FluidPath fluid_path(const std::vector<int32_t>& solid, int nx, int ny, int nz, const std::array<bool, 3>& periodic,
                     int axis);

}  // namespace qs::geometry
