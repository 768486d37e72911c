#include "coupling/fields.hpp"

#include <stdexcept>

#include "lbm/topology.hpp"

namespace qs::coupling {

FieldSnapshot field_snapshot(const lbm::FlowSolver& solver, const std::vector<int32_t>& solid, const geometry::Grid& grid,
                             const Units& units, const std::function<double(int k)>& extra_pressure_lu) {
  const auto& topo = solver.topology();
  const std::size_t cells = grid.cells();
  if (solid.size() != cells || topo.cells() != cells) throw std::invalid_argument("field_snapshot: grid and lattice differ");
  FieldSnapshot f;
  f.dims = {grid.nx, grid.ny, grid.nz};
  f.dx = grid.dx;
  f.origin = grid.node(0, 0, 0);
  f.pressure.assign(cells, 0.0);
  f.velocity.assign(3 * cells, 0.0);
  f.solid = solid;
  std::vector<double> rho, u;
  solver.fields(rho, u);
  const double pu = units.pressure_unit(), vu = units.velocity_to_si(1.0);
  for (std::size_t n = 0; n < topo.size(); ++n) {
    const auto& c = topo.coord(n);
    const std::size_t cell = std::size_t(c[0]) + std::size_t(grid.nx) * (std::size_t(c[1]) + std::size_t(grid.ny) * std::size_t(c[2]));
    double p_lu = (rho[n] - 1.0) / 3.0;
    if (extra_pressure_lu) p_lu += extra_pressure_lu(c[2]);
    f.pressure[cell] = pu * p_lu;
    for (int a = 0; a < 3; ++a) f.velocity[3 * cell + std::size_t(a)] = vu * u[3 * n + std::size_t(a)];
    f.solid[cell] = -1;
  }
  return f;
}

}  // namespace qs::coupling
