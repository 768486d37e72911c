// coupling::FixedBed with the quick condition's stop rule (issue 14): the extrapolated distance
// to the steady state it stops on bounds the true distance of every grain's force (F_me + G V_i,
// as solve() reports it) and of the total, against the same bed solved to a window residual of
// 1e-12; and so does the solve warm-started from it at 4x the gradient (the linearity checks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coupling/fixed_bed.hpp"
#include "coupling/quick_condition.hpp"

namespace {

using qs::Vec3;

qs::coupling::FixedBedSpec spec(double tau) {
  qs::coupling::FixedBedSpec s;
  s.grid.dx = 1e-4;
  s.grid.nx = s.grid.ny = 8;
  s.grid.nz = 20;
  s.grid.origin = Vec3(0, 0, -3e-4);
  s.grid.periodic = {true, true, false};
  s.spheres = {{Vec3(4e-4, 4e-4, 3.1e-4), 3e-4}, {Vec3(1e-4, 6e-4, 7.3e-4), 2.6e-4},
               {Vec3(6e-4, 1.5e-4, 9.0e-4), 2.8e-4}, {Vec3(3e-4, 5e-4, 12.5e-4), 3.0e-4}};
  s.slab_lo = 3;
  s.slab_hi = 17;
  s.params.tau = tau;
  return s;
}

double worst_error(const qs::coupling::FixedBedSolution& a, const qs::coupling::FixedBedSolution& ref) {
  double mean = 0, worst = 0;
  for (std::size_t k = 0; k < ref.force.size(); ++k) {
    mean += ref.force[k].norm();
    worst = std::max(worst, (a.force[k] - ref.force[k]).norm());
  }
  mean /= double(ref.force.size());
  return std::max(worst / mean, (a.total - ref.total).norm() / ref.total.norm());
}

}  // namespace

TEST(FixedBedSteady, ExtrapolatedRuleBoundsEveryGrain) {
  qs::Progress quiet(true);
  for (double tau : {1.0, 0.7}) {
    auto rs = spec(tau);
    rs.steady.tolerance = 1e-12;  // the window rule, to round-off: the reference
    qs::coupling::FixedBed ref_bed(rs), ref_bed4(rs);
    const auto ref = ref_bed.solve(10.0, quiet), ref4 = ref_bed4.solve(40.0, quiet);
    ASSERT_TRUE(ref.converged);
    ASSERT_TRUE(ref4.converged);
    for (double tol : {1e-3, 1e-4, 1e-6}) {
      auto s = spec(tau);
      s.steady = qs::coupling::quick_steady_options();
      s.steady.tolerance = tol;
      s.steady.extrapolation_order = 0;  // the decay rule alone (an extrapolation jump has no decay estimate)
      qs::coupling::FixedBed bed(s);
      const auto sol = bed.solve(10.0, quiet);
      ASSERT_TRUE(sol.converged);
      const double e = worst_error(sol, ref);
      EXPECT_LT(e, tol) << "tau " << tau << " tol " << tol << ": " << sol.steps << " steps, estimate "
                        << sol.error_estimate << " (decay " << sol.decay_rate << " per window)";
      EXPECT_LT(sol.error_estimate, tol);
      EXPECT_GT(sol.window, 0);
      // warm start at 4x the gradient: the scaled state is nearly steady, the rule stops early
      const auto warm = bed.solve(40.0, quiet);
      ASSERT_TRUE(warm.converged);
      EXPECT_LT(worst_error(warm, ref4), tol) << "tau " << tau << " tol " << tol << " (warm start): " << warm.steps
                                              << " steps, estimate " << warm.error_estimate;
    }
  }
}
