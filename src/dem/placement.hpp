#pragma once
// Dilute initial placement on a regular grid in the periodic column, above the floor.
#include <cstdint>
#include <vector>

#include "dem/grains.hpp"

namespace qs::dem {

struct GridPlacement {
  double pitch_factor = 1.1;  // grid pitch >= pitch_factor * d_max (horizontal: lx / floor(lx / pitch))
  double jitter = 0.05;       // random horizontal offset, fraction of the free space in a cell
};

// Grains of the given diameters on layers of floor(lx / pitch) x floor(ly / pitch) sites, the
// lowest layer's centres at pitch/2 + d_max/2 above the floor, in the order given. A small seeded
// horizontal jitter breaks the grid's symmetry (a perfect stack of equal columns could stand).
Grains place_on_grid(const std::vector<double>& diameters, double density, double lx, double ly,
                     std::uint64_t seed, const GridPlacement& p = {});

}  // namespace qs::dem
