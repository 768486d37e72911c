#pragma once
// Steady seepage through fixed spheres: builds the lattice once, solves at any hydraulic
// gradient, returns per-sphere forces in SI. Used by the quick-condition ramp.
//
// The drive is a mean pressure gradient G confined to the sample slab [k_lo, k_hi) of node
// layers, applied as a body force on the fluid there; the two z faces are Zou-He at equal
// density. In the continuum this is exactly pressure-driven flow with dp = G dL across the
// sample and uniform pressure in the fluid layers outside it (p_total = p_lattice - G phi(z),
// phi = z clamped to the slab), but the lattice density stays uniform however long the sample,
// so the Mach number is set by the pore velocity alone. The force on grain i of the
// pressure-driven problem is then F_me,i + G V_i (V_i its lattice volume): the momentum exchange
// sees only the lattice pressure.
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "core/progress.hpp"
#include "core/units.hpp"
#include "coupling/fields.hpp"
#include "geometry/grid.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "lbm/topology.hpp"

namespace qs::coupling {

// A DomainSpec for spheres on a grid: solid ids = sphere index, wall distances when asked.
lbm::DomainSpec sphere_domain(const std::vector<geometry::Sphere>& spheres, const geometry::Grid& g,
                              lbm::Face x, lbm::Face y, lbm::Face z, bool wall_distances);

// A DomainSpec for a pipe along z (geometry::Pipe): the wall is object 0.
lbm::DomainSpec pipe_domain(const geometry::Pipe& pipe, const geometry::Grid& g, bool wall_distances);

struct FixedBedSpec {
  std::vector<geometry::Sphere> spheres;  // SI
  geometry::Grid grid;                    // periodic x, y; z bounded by two Zou-He faces
  int slab_lo = 0, slab_hi = 0;           // node layers of the sample, where G acts
  lbm::SchemeChoice schemes;
  lbm::CollisionParams params;            // tau etc. (lattice)
  double rho = 1000, nu = 1e-6;           // fluid, SI
  lbm::SteadyOptions steady;
};

struct FixedBedSolution {
  double gradient = 0;            // Pa/m, the mean pressure gradient in the slab
  double gradient_lu = 0;
  double sample_length = 0;       // m, slab thickness (k_hi - k_lo) dx
  double pressure_drop = 0;       // Pa across the sample, G * sample_length
  std::vector<Vec3> force;        // N per sphere: momentum exchange + G V_i (see above)
  std::vector<Vec3> torque;       // N m per sphere
  Vec3 total = Vec3::Zero();      // N, sum over spheres
  double superficial_velocity = 0;  // m/s, flux / area
  double interstitial_velocity = 0; // m/s, mean u_z over fluid nodes
  double u_max_lu = 0;
  double rho_min = 1, rho_max = 1;  // lattice density range (compressibility check)
  long steps = 0;
  bool converged = false;
  double residual = 0;
  // lbm::SteadyReport's estimate: decay of the change per window, and the extrapolated distance to
  // the steady state (relative; total force, worst grain over the mean |F|, velocity sum; the
  // grains' forces with their G V_i part)
  double decay_rate = 0, error_estimate = 0;
  double total_force_error = 0, grain_force_error = 0, velocity_error = 0;
  long window = 0;
  int extrapolations = 0;    // state extrapolations applied (lbm::SteadyOptions::extrapolation_order)
  bool met_by_jump = false;  // the rule met by an extrapolation's change rather than the decay estimate
  long steps_run = 0, resumed_at = 0;  // lbm::SteadyReport's: sweeps of this process, and the resumed step
  double wall_time_s = 0;
};

class FixedBed {
 public:
  explicit FixedBed(FixedBedSpec spec);
  const Units& units() const { return units_; }
  const lbm::Topology& topology() const { return *topo_; }
  const FixedBedSpec& spec() const { return spec_; }
  // Fluid fraction of the lattice between two heights: fluid cells over all cells, each layer of
  // cells weighted by the part of its thickness inside [z0, z1] (a height between two node layers
  // counts the layer it cuts in proportion).
  double lattice_porosity(double z0, double z1) const;
  // Solves from the current state (a warm start when called again) at gradient G (Pa/m).
  // hooks: checkpoints of the solve, or the one to resume from (lbm/steady.hpp).
  // stage: its name in the progress lines and events.
  FixedBedSolution solve(double gradient, Progress& progress, const lbm::SteadyHooks& hooks = {},
                         std::string_view stage = "lbm");
  double grain_volume_lattice(std::size_t i) const { return volume_lu_[i] * std::pow(spec_.grid.dx, 3); }
  double grain_cells(std::size_t i) const { return volume_lu_[i]; }  // solid cells of sphere i
  // solve() in two parts, for a caller that steps the solver itself (the convergence study,
  // tests/unit/coupling/steady_study.cpp): set_gradient warm-starts from the state held and sets
  // the drive (returns G in lattice units); grain_forces_lu is the per-grain force of solve(),
  // momentum exchange + G V_i e_z, in lattice units.
  double set_gradient(double gradient);
  // Whether set_gradient(gradient) starts from the state held, scaled (a solution is held).
  bool warm_start(double gradient) const { return last_gradient_ != 0 && gradient != 0; }
  std::vector<std::array<double, 3>> grain_forces_lu() const;
  lbm::FlowSolver& solver() { return *solver_; }
  // The state held, in SI (coupling/fields.hpp); the pressure is that of the pressure-driven
  // problem, the lattice pressure plus G (the slab's top - z) within the slab: dp at and below
  // the slab's bottom, 0 at and above its top (to within half a node: G acts on whole layers).
  FieldSnapshot fields() const;
  std::size_t memory_bytes() const { return solver_->memory_bytes(); }

 private:
  FixedBedSpec spec_;
  Units units_;
  std::vector<int32_t> solid_;
  std::unique_ptr<lbm::Topology> topo_;
  std::unique_ptr<lbm::FlowSolver> solver_;
  std::vector<std::array<double, 3>> centres_lu_;
  std::vector<double> volume_lu_;  // solid cells per sphere
  double last_gradient_ = 0;       // Pa/m of the state the solver holds
  double gradient_lu_ = 0;         // its force density, lattice units
  // The settled decay per window of the last solve that saw one (lbm::SteadyOptions::known_decay
  // of the next: the same lattice and window), NaN before.
  double decay_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace qs::coupling
