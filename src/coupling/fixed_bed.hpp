#pragma once
// Steady flow through fixed spheres: builds the lattice once, solves at any driving pressure
// drop, returns per-sphere forces in SI. Used by flow scenes of type packing and by the
// quick-condition ramp.
#include <array>
#include <memory>
#include <vector>

#include "core/progress.hpp"
#include "core/units.hpp"
#include "geometry/grid.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

namespace qs::coupling {

// A DomainSpec for spheres on a grid: solid ids = sphere index, wall distances when asked.
lbm::DomainSpec sphere_domain(const std::vector<geometry::Sphere>& spheres, const geometry::Grid& g,
                              lbm::Face x, lbm::Face y, lbm::Face z, bool wall_distances);

struct FixedBedSpec {
  std::vector<geometry::Sphere> spheres;  // SI
  geometry::Grid grid;                    // periodic x, y; z bounded by two Zou-He faces
  lbm::SchemeChoice schemes;
  lbm::CollisionParams params;            // tau etc. (lattice)
  double rho = 1000, nu = 1e-6;           // fluid, SI
  lbm::SteadyOptions steady;
};

struct FixedBedSolution {
  double pressure_drop = 0;       // Pa between the two face node planes
  double pressure_drop_lu = 0;
  double gradient_length = 0;     // m, (nz - 1) dx: distance between the face planes
  std::vector<Vec3> force;        // N per sphere (fluid on sphere), momentum exchange
  std::vector<Vec3> torque;       // N m per sphere
  Vec3 total = Vec3::Zero();      // N, sum over spheres
  double superficial_velocity = 0;  // m/s, flux / area
  double interstitial_velocity = 0; // m/s, mean u_z over fluid nodes
  double u_max_lu = 0;
  long steps = 0;
  bool converged = false;
  double residual = 0;
  double wall_time_s = 0;
};

class FixedBed {
 public:
  explicit FixedBed(FixedBedSpec spec);
  const Units& units() const { return units_; }
  const lbm::Topology& topology() const { return *topo_; }
  const FixedBedSpec& spec() const { return spec_; }
  // Fluid fraction of the lattice between two heights (cells whose node lies inside).
  double lattice_porosity(double z0, double z1) const;
  // Solves from the current state (a warm start when called again) at pressure drop dp (Pa).
  FixedBedSolution solve(double dp, Progress& progress);
  std::size_t memory_bytes() const { return solver_->memory_bytes(); }

 private:
  FixedBedSpec spec_;
  Units units_;
  std::vector<int32_t> solid_;
  std::unique_ptr<lbm::Topology> topo_;
  std::unique_ptr<lbm::FlowSolver> solver_;
  std::vector<std::array<double, 3>> centres_lu_;
};

}  // namespace qs::coupling
