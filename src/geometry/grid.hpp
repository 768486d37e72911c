#pragma once
// A regular grid: node (i,j,k) at origin + ((i+1/2) dx, (j+1/2) dx, (k+1/2) dx), SI.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace qs::geometry {

struct Sphere {
  Vec3 centre;  // m
  double radius;  // m
};

struct Grid {
  double dx = 0;                 // m
  int nx = 0, ny = 0, nz = 0;
  Vec3 origin = Vec3::Zero();    // m, corner of cell (0,0,0)
  std::array<bool, 3> periodic{true, true, true};
  Vec3 node(int i, int j, int k) const {
    return origin + dx * Vec3(i + 0.5, j + 0.5, k + 0.5);
  }
  Vec3 lengths() const { return dx * Vec3(nx, ny, nz); }
  std::size_t cells() const { return std::size_t(nx) * ny * nz; }
};

// Per cell: -1 fluid, else the index of the sphere containing the node strictly (periodic images
// across periodic axes). Where spheres overlap, the node goes to the sphere with the smallest
// |x - c|^2 - r^2 (power distance), so each node has one owner.
std::vector<int32_t> voxelize(const std::vector<Sphere>& spheres, const Grid& g);

// Fraction q in (0, 1] along the link from node (i,j,k) in lattice direction `dir` (integers, to
// the solid) at which the surface of sphere s is crossed (nearest periodic image). Falls back to
// 1/2 if the ray misses (a node owned through overlap).
double link_fraction(const Sphere& s, const Grid& g, int i, int j, int k, const int dir[3]);

// A circular pipe along z: its axis through `axis` (x, y in m), its wall at `radius`. The fluid is
// inside; every cell whose node lies outside (or on) the wall is solid, object 0.
struct Pipe {
  std::array<double, 2> axis{0, 0};  // m
  double radius = 0;                 // m
};
std::vector<int32_t> voxelize(const Pipe& p, const Grid& g);
// Fraction q in (0, 1] along the link from fluid node (i,j,k) in direction `dir` (to the wall) at
// which the wall is crossed: |x + q d - axis| = radius in the x-y plane.
double link_fraction(const Pipe& p, const Grid& g, int i, int j, int k, const int dir[3]);

// Lattice coordinates of a point (node (i,j,k) at i+1/2, ...), as lbm/ expects for torques.
std::array<double, 3> to_lattice(const Vec3& x, const Grid& g);

// Unit cell of side L with sphere centres for sc (1), bcc (2), fcc (4), shifted by `offset` (m).
std::vector<Vec3> array_centres(const std::string& arrangement, double L, const Vec3& offset);
int spheres_per_cell(const std::string& arrangement);

// Geometric volume of the spheres inside the slab z0 <= z <= z1 (exact cap formula).
double sphere_volume_in_slab(const Sphere& s, double z0, double z1);

}  // namespace qs::geometry
