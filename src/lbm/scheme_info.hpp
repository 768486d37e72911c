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

// The physics card every scheme carries; `quicksand schemes` prints it.
struct SchemeInfo {
  std::string_view kind;       // collision | solid_boundary | pressure_boundary
  std::string_view name;       // the scene value
  std::string_view summary;    // the equation, in one line
  std::string_view reference;  // with DOI
  std::string_view order;      // claimed order of accuracy
  std::string_view caveats;
};

// Parameters a collision operator may use (lattice units).
struct CollisionParams {
  double tau = 1.0;
  double magic = 3.0 / 16.0;  // TRT Lambda = (tau+ - 1/2)(tau- - 1/2)
  double bulk_tau = 1.0;      // MRT: relaxation time of the bulk-viscosity (energy) moment
};

}  // namespace qs::lbm
