#pragma once
// The flow solver behind a small virtual interface: one virtual call per sweep (or per query),
// never per cell. The concrete solver is a template over precision, collision, solid and pressure
// scheme (solver.cpp), chosen once by make_solver from the registry names.
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "lbm/scheme_info.hpp"
#include "lbm/topology.hpp"

namespace qs::lbm {

struct SchemeChoice {
  std::string collision = "trt";
  std::string solid = "halfway_bounce_back";
  std::string pressure = "zou_he";
  std::string precision = "double";  // double | float
  // The sweep: "simd" (blocks of nodes, vectorized collision, the default) or "reference" (the
  // node-by-node kernel it is tested against, tests/unit/lbm/test_kernel.cpp). Empty: the
  // environment variable QS_LBM_KERNEL if set (how bench/run.sh times both), else "simd".
  // FlowSolver::schemes() holds the kernel that runs.
  std::string kernel = "";
};

struct ObjectForce {
  std::array<double, 3> force{};   // lattice units, on the object, from the fluid
  std::array<double, 3> torque{};  // about the object's centre (when given)
};

struct Health {
  bool ok = true;
  std::size_t bad_node = 0;  // first node with a non-finite or out-of-range density
  double rho_min = 1, rho_max = 1, u_max = 0;
};

struct Moments {
  double mass = 0;                   // sum of rho over fluid nodes
  std::array<double, 3> momentum{};  // sum of rho u over fluid nodes (force-corrected)
  std::array<double, 3> velocity_sum{};  // sum of u over fluid nodes
};

// Memory traffic of one sweep, bytes per fluid-node update, as the running kernel moves it: every
// population read once and written once (the pulls' reuse of a neighbour's line assumed to hit
// in cache), the read of a line an ordinary store allocates (none with streaming stores), the
// index bytes (pull plan or nbr), the links the kernel reads and the body-force mask.
struct Traffic {
  double populations_read = 0, populations_written = 0, write_allocate = 0, index = 0, links = 0, mask = 0;
  bool streaming_stores = false;
  double total() const { return populations_read + populations_written + write_allocate + index + links + mask; }
};

class FlowSolver {
 public:
  virtual ~FlowSolver() = default;
  virtual void step(long n) = 0;
  virtual long steps_done() const = 0;
  virtual void set_body_force(const std::array<double, 3>& f) = 0;  // force density, lattice units
  // Restrict the body force to the node layers k_lo <= k < k_hi (default: every node). A mean
  // pressure gradient confined to a sample slab, so that the density stays uniform elsewhere.
  virtual void set_body_force_layers(int k_lo, int k_hi) = 0;
  virtual void set_pressure_densities(double rho_zmin, double rho_zmax) = 0;
  // Equilibrium at velocity u; density linear in z between the two values (a pressure-driven
  // start close to the steady state).
  virtual void initialize(double rho_zmin, double rho_zmax, const std::array<double, 3>& u) = 0;
  // f <- w rho0 + s (f - w rho0): the steady Stokes state of a drive s times larger, to first
  // order in u (a warm start when only the drive's magnitude changes).
  virtual void scale_deviation(double s) = 0;
  // f <- f + w drho at every fluid node: the density moved by drho, the momentum untouched (how a
  // closed domain puts back the mass a leaking solid scheme lost; SteadyOptions::hold_mass).
  virtual void add_density(double drho) = 0;
  virtual Moments moments() const = 0;
  // Per fluid node: rho and u (3 per node), force-corrected.
  virtual void fields(std::vector<double>& rho, std::vector<double>& u) const = 0;
  // Momentum-exchange force on every object and wall (n_objects + 6 entries), with the rest-state
  // populations w_q rho0 (rho0 = 1) subtracted so that an ambient pressure exerts no force. Torques about
  // centres[id] (lattice coordinates, node (i,j,k) at (i+1/2, j+1/2, k+1/2)) when given.
  virtual std::vector<ObjectForce> object_forces(const std::vector<std::array<double, 3>>& centres) const = 0;
  // The stored post-collision populations g_q = f_q - w_q rho0, g[q * size + n] (a copy).
  virtual void populations(std::vector<double>& g) const = 0;
  // The state populations() gave, and the step count it was taken at (a checkpoint restored: the
  // sweeps after it repeat those of the run it was taken from, bit for bit).
  virtual void set_populations(const std::vector<double>& g, long steps_done) = 0;
  virtual Health health() const = 0;
  virtual const Topology& topology() const = 0;
  virtual std::size_t memory_bytes() const = 0;
  virtual Traffic traffic() const = 0;
  virtual const SchemeChoice& schemes() const = 0;
};

// Throws std::invalid_argument naming the unknown scheme.
std::unique_ptr<FlowSolver> make_solver(const Topology& topo, const SchemeChoice& s, const CollisionParams& p);

}  // namespace qs::lbm
