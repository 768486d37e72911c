#pragma once
// Linear interpolated bounce-back with the exact wall distance q of each link (0 < q <= 1):
//   q <  1/2: f_qbar(x, t+1) = 2q f*_i(x) + (1 - 2q) f*_i(x - c_i)
//   q >= 1/2: f_qbar(x, t+1) = f*_i(x)/(2q) + (2q - 1)/(2q) f*_qbar(x)
// with c_i pointing into the solid. Bouzidi, Firdaouss & Lallemand (2001),
// doi:10.1063/1.1399290. Second order in the wall location for curved walls; not exactly mass
// conserving; falls back to halfway bounce-back where the second fluid node is missing.
// On shifted populations g = f - w (equilibrium.hpp) the rule is the same: its weights sum to 1
// and it mixes only directions i and opp(i), of equal w.
#include <cstddef>
#include <cstdint>

#include "lbm/d3q19.hpp"
#include "lbm/scheme_info.hpp"
#include "lbm/topology.hpp"

namespace qs::lbm::boundary {

struct Bouzidi {
  static constexpr SchemeInfo info{"solid_boundary", "bouzidi",
                                   "linear interpolation of bounced populations at the exact wall distance q",
                                   "Bouzidi, Firdaouss & Lallemand 2001, doi:10.1063/1.1399290",
                                   "2 (curved walls)", "small mass leak at curved walls; needs two fluid nodes per link",
                                   /*claimed_order=*/2, /*needs_wall_distance=*/true, /*needs_second_node=*/true,
                                   /*tau_free_steady=*/false, /*validation_tau=*/1.0,
                                   /*conserves_mass=*/false};
  template <class Real>
  QS_LBM_KERNEL static Real incoming(const Real* A, std::size_t N, const int32_t* nbr, std::size_t n, int q, const Link& l) {
    const int i = d3q19::opp[q];  // into the solid
    const Real fi = A[std::size_t(i) * N + n];
    const Real qw = Real(l.qw);
    if (qw < Real(0.5)) {
      const int32_t behind = nbr[std::size_t(i) * N + n];  // node at x - c_i, where population i comes from
      if (behind < 0) return fi;
      return Real(2) * qw * fi + (Real(1) - Real(2) * qw) * A[std::size_t(i) * N + std::size_t(behind)];
    }
    return fi / (Real(2) * qw) + (Real(2) * qw - Real(1)) / (Real(2) * qw) * A[std::size_t(q) * N + n];
  }
};

}  // namespace qs::lbm::boundary
