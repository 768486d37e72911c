#pragma once
// Yu, Mei, Luo & Shyy's linear interpolated bounce-back (YLI), added as a user adds a scheme: this
// one file, built with `cmake -DQS_EXTRA_SCHEMES=tests/schemes/yli.hpp` (or
// `make try-scheme FILE=tests/schemes/yli.hpp`). Test-only: not in the shipped solver.
//
// Physics card. One formula for every wall distance q (c_i into the solid, x_f the fluid node,
// x_ff = x_f - c_i the next one away from the wall, * post-collision):
//   f_opp(i)(x_f, t+1) = [ (1 - q) f*_i(x_ff) + q f*_i(x_f) + q f*_opp(i)(x_f) ] / (1 + q)
// Yu, Mei, Luo & Shyy 2003, Prog. Aerosp. Sci. 39:329, doi:10.1016/S0376-0421(03)00003-4 (their
// unified scheme, written in post-collision populations). Second order in the wall location; not
// exactly mass conserving; falls back to halfway bounce-back where x_ff is not fluid. The weights
// sum to 1 and mix only directions i and opp(i) (equal w): the same on shifted populations.
#include <cstddef>
#include <cstdint>

#include "lbm/d3q19.hpp"
#include "lbm/scheme_info.hpp"
#include "lbm/topology.hpp"

namespace qs::lbm::boundary {

struct YuLinear {
  static constexpr SchemeInfo info{"solid_boundary", "yli",
                                   "[(1-q) f*_i(x_ff) + q f*_i(x_f) + q f*_opp(i)(x_f)] / (1+q) at the wall distance q",
                                   "Yu, Mei, Luo & Shyy 2003, doi:10.1016/S0376-0421(03)00003-4",
                                   "2 (curved walls)",
                                   "test-only (tests/schemes/yli.hpp); small mass leak; needs two fluid nodes per link",
                                   /*claimed_order=*/2, /*needs_wall_distance=*/true, /*needs_second_node=*/true,
                                   /*tau_free_steady=*/false, /*validation_tau=*/1.0,
                                   /*conserves_mass=*/false};
  template <class Real>
  QS_LBM_KERNEL static Real incoming(const Real* A, std::size_t N, const int32_t* nbr, std::size_t n, int q, const Link& l) {
    const int i = d3q19::opp[q];  // into the solid
    const Real fi = A[std::size_t(i) * N + n];
    const int32_t behind = nbr[std::size_t(i) * N + n];  // x_ff, where population i comes from
    if (behind < 0) return fi;
    const Real qw = Real(l.qw);
    return ((Real(1) - qw) * A[std::size_t(i) * N + std::size_t(behind)] + qw * fi + qw * A[std::size_t(q) * N + n]) /
           (Real(1) + qw);
  }
};

}  // namespace qs::lbm::boundary

namespace qs::lbm {
struct ExtraSchemes : NoExtraSchemes {
  using solid_boundaries = TypeList<boundary::YuLinear>;
};
}  // namespace qs::lbm
