#pragma once
// Measures of a deposited packing: bulk porosity in a band away from the floor and the free
// surface, coordination.
#include <cstddef>
#include <optional>
#include <string>

#include "dem/simulation.hpp"

namespace qs::dem {

// Grain volume between the planes z_lo and z_hi (exact sphere-slab intersections), m^3.
double solid_volume_between(const Grains& g, double z_lo, double z_hi);

struct PackingMetrics {
  double height = 0.0;        // top of the highest grain, m
  double surface = 0.0;       // free surface: mean top of the grains whose top is within d_max of the highest
  double band_lo = 0.0, band_hi = 0.0;  // porosity band, m
  std::string band_rule;
  double porosity = 0.0;      // void fraction in the band
  double porosity_whole = 0.0;  // void fraction of [0, surface]
  double coordination = 0.0;  // 2 * grain-grain contacts / grains
  double coordination_mechanical = 0.0;  // the same without rattlers (grains with < 2 contacts)
  std::size_t grain_contacts = 0, floor_contacts = 0, rattlers = 0;
};

PackingMetrics measure_packing(const Simulation& sim);

// The deepest overlap between two grains (periodic in x and y), as a fraction of the smaller
// diameter: (d_i + d_j)/2 - distance over min(d_i, d_j). None when no two grains overlap.
// All pairs (N^2 / 2): for checking input files, not for a time loop.
struct Overlap {
  std::size_t i = 0, j = 0;
  double depth = 0.0;     // m
  double fraction = 0.0;  // depth / min(d_i, d_j)
};
std::optional<Overlap> deepest_overlap(const Grains& g, const Box& box);

}  // namespace qs::dem
