#pragma once
// The lattice fields of a solve in SI on the whole box, node by node (x fastest), for the
// ParaView files that app/ writes (io/vtk.hpp). Solid nodes carry the id of their solid and zero
// pressure and velocity.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/types.hpp"
#include "core/units.hpp"
#include "geometry/grid.hpp"
#include "lbm/solver.hpp"

namespace qs::coupling {

struct FieldSnapshot {
  std::array<int, 3> dims{0, 0, 0};
  double dx = 0;                  // m
  Vec3 origin = Vec3::Zero();     // m, the centre of node (0, 0, 0)
  std::vector<double> pressure;   // Pa, per node
  std::vector<double> velocity;   // m/s, 3 per node
  std::vector<int32_t> solid;     // per node: -1 fluid, else the solid's id (spheres first, walls after)
};

// pressure: c_s^2 (rho - 1) in Pa (the excess over the reference density's), plus
// extra_pressure_lu(k) (lattice units, per node layer k) when given.
FieldSnapshot field_snapshot(const lbm::FlowSolver& solver, const std::vector<int32_t>& solid, const geometry::Grid& grid,
                             const Units& units, const std::function<double(int k)>& extra_pressure_lu = {});

}  // namespace qs::coupling
