#pragma once
// Steady-state driver: steps the solver in windows of `check_every` steps; after each window the
// relative change of the summed fluid velocity and of the total force on all solids is the
// residual. Converged when both fall below `tolerance` in one window. Every window also checks
// the state (finite, density in [0.5, 1.5]) and throws DivergenceError naming step and cell.
#include <functional>

#include "lbm/solver.hpp"

namespace qs::lbm {

struct SteadyOptions {
  long max_steps = 200000;
  double tolerance = 1e-8;
  long check_every = 0;  // 0: automatic (twice the longest box edge, at least 50)
  long min_steps = 0;    // never stop before this
};

struct SteadyReport {
  long steps = 0;
  bool converged = false;
  double residual = 0;
  double velocity_residual = 0, force_residual = 0;
};

using SteadyProgress = std::function<void(long step, double residual, const Health& h)>;

SteadyReport run_to_steady(FlowSolver& s, const SteadyOptions& o, const SteadyProgress& progress = {});

}  // namespace qs::lbm
