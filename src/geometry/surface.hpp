#pragma once
// The free surface of a packing resting on the floor z = 0, periodic in x and y: at each point
// (x, y) of the floor the height of the highest solid point above it (0 where the column is
// empty down to the floor). Its mean is the sample's height as a lab measures a sample with a
// rough top; grains stick out above it, and hollows reach below it.
#include <vector>

#include "geometry/grid.hpp"

namespace qs::geometry {

struct SurfaceProfile {
  double mean = 0;       // m, mean column height
  double rms = 0;        // m, root-mean-square deviation from the mean (roughness)
  double min = 0, max = 0;  // m, lowest and highest column
  double open_fraction = 0;  // share of the columns with no solid above the floor (channels through the sample)
  int samples_per_side = 0;
};

// Sampled on an n x n (n ~ lx / spacing) grid of column centres, spheres' periodic images in x
// and y included. Throws std::invalid_argument for an empty packing or non-positive sizes.
SurfaceProfile surface_profile(const std::vector<Sphere>& spheres, double lx, double ly, double spacing);

}  // namespace qs::geometry
