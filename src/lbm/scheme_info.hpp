#pragma once
#include <string_view>

// The per-node functions of a scheme (collide, incoming, complete and their helpers) are forced
// inline into the sweep: left to GCC's unit-growth budget, solver.cpp's 24 instantiations made
// the choice flip with unrelated edits (BGK measured 1.45x slower as an out-of-line call).
#define QS_LBM_KERNEL [[gnu::always_inline]] inline
// Put before every loop over directions in a collision operator: the simd sweep vectorizes across
// nodes (one node per lane) only when each node's loops are unrolled completely, and GCC's own
// limits (16 iterations, 200 insns) stop short of a 19-direction loop.
#define QS_LBM_UNROLL _Pragma("GCC unroll 19")

namespace qs::lbm {

// The physics card every scheme carries; `quicksand schemes [--json]` prints it. The traits below
// it are what the rest of the code asks of a scheme: nothing outside the registry tests a name.
struct SchemeInfo {
  std::string_view kind;       // collision | solid_boundary | pressure_boundary
  std::string_view name;       // the scene value
  std::string_view summary;    // the equation, in one line
  std::string_view reference;  // with DOI
  std::string_view order;      // claimed order of accuracy, in words (where it holds)
  std::string_view caveats;
  // The order the validation harness holds the scheme to: solid boundaries in the location of a
  // curved wall (what a sphere's drag sees), the others in the bulk.
  double claimed_order = 0;
  // Solid boundaries: reads Link::qw, the exact wall distance (computed only when some scheme does).
  bool needs_wall_distance = false;
  // Solid boundaries: reads the second fluid node behind a link (x - 2 c_q side of the wall).
  bool needs_second_node = false;
  // The steady state does not move with tau at a fixed magic parameter (TRT with link-wise
  // bounce-back): a run may pick tau for convergence speed alone (the quick condition does).
  bool tau_free_steady = false;
  // The tau its accuracy claim is checked at (the validation harness's scheme matrix).
  double validation_tau = 1.0;
  // Mass is conserved at its links to round-off. A scheme that leaks (interpolated bounce-back) can
  // leave a nearly closed pore filling at a constant rate, a drift with no steady state, and the
  // state extrapolation jumps along it: off by default there (Bouzidi on small-30 at 24 nodes per
  // d_min drifted to rho 1.017 in 20 000 steps and diverged at 60 414 with it).
  bool conserves_mass = true;
};

// Parameters a collision operator may use (lattice units).
struct CollisionParams {
  double tau = 1.0;
  double magic = 3.0 / 16.0;  // TRT Lambda = (tau+ - 1/2)(tau- - 1/2)
  double bulk_tau = 1.0;      // MRT: relaxation time of the bulk-viscosity (energy) moment
};

}  // namespace qs::lbm
