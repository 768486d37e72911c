#pragma once
// Halfway bounce-back: a population that would stream into a solid returns, reversed, to the
// node it left: f_q(x, t+1) = f*_{opp q}(x, t). The wall sits halfway along the link.
// Ladd (1994), doi:10.1017/S0022112094001771; Ziegler (1993), doi:10.1007/BF01049438.
// Second order for walls midway between nodes; curved walls become staircases, first order in
// their location. The momentum exchange is (f*_{opp q} + f_q) c_{opp q} per link.
// On shifted populations g = f - w (equilibrium.hpp) the rule is the same: w_q = w_opp(q).
#include <cstddef>
#include <cstdint>

#include "lbm/d3q19.hpp"
#include "lbm/scheme_info.hpp"
#include "lbm/topology.hpp"

namespace qs::lbm::boundary {

struct HalfwayBounceBack {
  static constexpr SchemeInfo info{"solid_boundary", "halfway_bounce_back",
                                   "f_q(x, t+1) = f*_opp(q)(x, t)",
                                   "Ladd 1994, doi:10.1017/S0022112094001771",
                                   "2 for walls midway between nodes; 1 in the location of curved walls",
                                   "staircase geometry; wall position depends on tau with BGK",
                                   /*claimed_order=*/1, /*needs_wall_distance=*/false, /*needs_second_node=*/false,
                                   /*tau_free_steady=*/true, /*validation_tau=*/1.0};
  // incoming() is f*_opp(q)(x): the simd sweep takes it from its pull plan (solver.cpp).
  static constexpr bool kHalfway = true;
  template <class Real>
  QS_LBM_KERNEL static Real incoming(const Real* A, std::size_t N, const int32_t* /*nbr*/, std::size_t n, int q,
                              const Link& /*l*/) {
    return A[std::size_t(d3q19::opp[q]) * N + n];
  }
};

}  // namespace qs::lbm::boundary
