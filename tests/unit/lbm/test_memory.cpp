// The memory guard's estimate (estimate_solver_bytes, kLinksPerArea) against what a solver holds.
// The byte count mirrors the arrays, leaving out the pull plan's pool of gathered sources and the
// row padding: it may fall short by at most 72 bytes a node (every source gathered), never more.
// The links of spheres follow from their area, 5.74 per dx^2 on average over orientations; the
// staircase of a sphere of radius r nodes scatters that by a few percent for r >= 4.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "lbm/solver.hpp"
#include "lbm/topology.hpp"

using namespace qs::lbm;

namespace {

struct Ball {
  double x, y, z, r;
};

DomainSpec spheres(int n, const std::vector<Ball>& balls) {
  DomainSpec d;
  d.nx = d.ny = d.nz = n;
  d.n_objects = int(balls.size());
  d.solid.assign(std::size_t(n) * n * n, -1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (std::size_t s = 0; s < balls.size(); ++s) {
          const double dx = i + 0.5 - balls[s].x, dy = j + 0.5 - balls[s].y, dz = k + 0.5 - balls[s].z;
          if (dx * dx + dy * dy + dz * dz < balls[s].r * balls[s].r) d.solid[i + std::size_t(n) * (j + std::size_t(n) * k)] = int32_t(s);
        }
  return d;
}

const std::vector<Ball> kBalls = {{10.3, 11.1, 9.7, 6.2}, {30.6, 12.4, 14.1, 7.7}, {20.2, 30.9, 28.4, 8.3},
                                  {35.1, 36.2, 34.8, 5.1}, {12.7, 34.4, 36.9, 4.6}};

}  // namespace

TEST(MemoryEstimate, BytesBoundWhatTheSolverHolds) {
  const DomainSpec d = spheres(44, kBalls);
  const Topology topo(d);
  for (const char* precision : {"double", "float"}) {
    SchemeChoice sc;
    sc.precision = precision;
    const auto solver = make_solver(topo, sc, CollisionParams{});
    const double held = double(solver->memory_bytes() + d.solid.size() * sizeof(int32_t));
    const double est = double(estimate_solver_bytes(topo.cells(), topo.size(), topo.links().size(),
                                                    std::string(precision) == "double" ? 8 : 4));
    std::printf("  %s: estimate %.0f B, held %.0f B (%.4f)\n", precision, est, held, held / est);
    EXPECT_LE(est, held);
    EXPECT_LE(held - est, 72.0 * double(topo.size()) + 1e5);
  }
}

TEST(MemoryEstimate, LinksFollowTheSpheresArea) {
  const DomainSpec d = spheres(44, kBalls);
  const Topology topo(d);
  double area = 0;
  for (const auto& b : kBalls) area += 4 * M_PI * b.r * b.r;
  const double est = kLinksPerArea * area, links = double(topo.links().size());
  std::printf("  links %.0f, from the area %.0f (%.4f)\n", links, est, links / est);
  EXPECT_NEAR(links / est, 1.0, 0.05);
}
