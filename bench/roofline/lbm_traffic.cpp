// The bytes per fluid-node update that `make bench`'s LBM case moves, as the solver's kernel
// reports them (FlowSolver::traffic, src/lbm/solver.hpp), on the bench geometry voxelized as
// quicksand does it (geometry::voxelize). bench/run.sh builds it with g++ against the build's
// libraries and divides the measured bandwidth by it (the roofline).
//   lbm_traffic <spheres.csv> <box edge, lattice units> <double|float> <collision> <solid boundary> [kernel]
// Prints one JSON object.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/grid.hpp"
#include "lbm/solver.hpp"
#include "lbm/topology.hpp"

using namespace qs;

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: lbm_traffic <spheres.csv> <box> <double|float> <collision> <solid> [kernel]\n");
    return 2;
  }
  const int n = std::atoi(argv[2]);
  std::vector<geometry::Sphere> spheres;
  std::ifstream in(argv[1]);
  std::string line;
  std::getline(in, line);  // x,y,z,d
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    double v[4];
    char comma;
    ss >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3];
    spheres.push_back({Vec3(v[0], v[1], v[2]), 0.5 * v[3]});
  }
  geometry::Grid g;
  g.dx = 1;
  g.nx = g.ny = g.nz = n;
  lbm::DomainSpec d;
  d.nx = d.ny = d.nz = n;
  d.solid = geometry::voxelize(spheres, g);
  d.n_objects = int(spheres.size());
  d.wall_distance = [&](int i, int j, int k, const int dir[3], int o) {
    return geometry::link_fraction(spheres[std::size_t(o)], g, i, j, k, dir);
  };
  const lbm::Topology t(d);
  lbm::SchemeChoice sc{argv[4], argv[5], "zou_he", argv[3]};
  if (argc > 6) sc.kernel = argv[6];
  auto s = lbm::make_solver(t, sc, {});
  s->set_body_force({0, 0, 1e-5});  // as bench/lbm.toml: a body force on every node
  const lbm::Traffic tr = s->traffic();
  std::printf(
      "{\"fluid_nodes\": %zu, \"links\": %zu, \"kernel\": \"%s\", \"precision\": \"%s\", \"bytes_per_update\": %.2f, "
      "\"populations_read\": %.2f, \"populations_written\": %.2f, \"write_allocate\": %.2f, \"index\": %.2f, "
      "\"links_read\": %.2f, \"mask\": %.2f, \"streaming_stores\": %s}\n",
      t.size(), t.links().size(), s->schemes().kernel.c_str(), argv[3], tr.total(), tr.populations_read,
      tr.populations_written, tr.write_allocate, tr.index, tr.links, tr.mask, tr.streaming_stores ? "true" : "false");
  return 0;
}
