#pragma once
// A solid boundary kept outside src/, registered through the QS_EXTRA_SCHEMES hook of
// lbm/schemes.hpp with no edit to any list: the proof that a scheme in one new file reaches the
// solver factory, the scene check, `quicksand schemes` and the validation matrix.
//
// Physics card: halfway bounce-back written out again, f_q(x, t+1) = f*_opp(q)(x, t), so that
// every run with it must reproduce halfway_bounce_back to round-off (the test's reference).
// Ladd (1994), doi:10.1017/S0022112094001771. Order 2 for walls midway between nodes, 1 in the
// location of curved walls. Test-only: it is not in the shipped solver.
#include <cstddef>
#include <cstdint>

#include "lbm/d3q19.hpp"
#include "lbm/scheme_info.hpp"
#include "lbm/topology.hpp"

namespace qs::lbm::boundary {

struct TestBounceBack {
  static constexpr SchemeInfo info{"solid_boundary", "test_bounce_back",
                                   "f_q(x, t+1) = f*_opp(q)(x, t) (test-only copy of halfway_bounce_back)",
                                   "Ladd 1994, doi:10.1017/S0022112094001771",
                                   "2 for walls midway between nodes; 1 in the location of curved walls",
                                   "test-only scheme (tests/unit/lbm/extra_scheme), registered via QS_EXTRA_SCHEMES",
                                   /*claimed_order=*/1, /*needs_wall_distance=*/false, /*needs_second_node=*/false,
                                   /*tau_free_steady=*/true};
  template <class Real>
  static inline Real incoming(const Real* A, std::size_t N, const int32_t* /*nbr*/, std::size_t n, int q,
                              const Link& /*l*/) {
    return A[std::size_t(d3q19::opp[q]) * N + n];
  }
};

}  // namespace qs::lbm::boundary

namespace qs::lbm {
struct ExtraSchemes : NoExtraSchemes {
  using solid_boundaries = TypeList<boundary::TestBounceBack>;
};
}  // namespace qs::lbm
