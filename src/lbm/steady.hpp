#pragma once
// Steady-state driver: steps the solver in windows of `check_every` steps; after each window it
// measures the relative change of the summed fluid velocity and of the total force on all solids
// (the residual) and, from the decay of those changes, estimates how far the state still is from
// the steady one (SteadyMonitor). Every window also checks the state (finite, density in
// [0.5, 1.5]) and throws DivergenceError naming step and cell.
//
// Stokes flow is a linear fixed-point iteration: once the fast transients are gone, the change
// per window decays geometrically, delta_n = r delta_{n-1}, and what is still to come is the tail
// of a geometric series, delta_n r/(1 - r). The estimate uses r = the largest of the last three
// observed ratios of the windowed changes (forces of every object and the velocity sum), and is
// applied to the total force, to every object's force and to the velocity sum.
//
// Two stop rules:
//   window:       residual < tolerance (the rule before issue 14). What is left is about
//                 tolerance r/(1-r): ~10 tolerance at r = 0.9 per window.
//   extrapolated: the estimated distance to steady state of the total force, of the worst object's
//                 force (over the mean |F| of the objects) and of the velocity sum is below half
//                 the tolerance (each relative; the velocity sum's own velocity_tolerance when set),
//                 once the decay is geometric: the last three ratios agree to 0.1 (1 - r) (while
//                 a slower mode takes over, the ratio climbs and the estimate falls short; the
//                 factor 2 covers what the band lets through: up to 1.45 x on the paper scene). Also converged when one window's change is below 1e-3
//                 tolerance (round-off hides the decay; the tail could reach the tolerance only
//                 at r > 0.999). tests/unit/lbm/test_steady.cpp checks that the estimate bounds
//                 the true error to a reference.
//                 With the state extrapolation (extrapolation_order > 0) the rule is also met by
//                 a jump whose change is below a quarter of the tolerance (SteadyExtrapolation).
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "lbm/solver.hpp"

namespace qs::lbm {

enum class StopRule { window, extrapolated };

struct SteadyOptions {
  long max_steps = 200000;
  double tolerance = 1e-8;
  long check_every = 0;  // 0: automatic (twice the longest box edge, at least 50)
  long min_steps = 0;    // never stop before this
  StopRule rule = StopRule::window;
  // The extrapolated rule's tolerance for the velocity sum; 0: `tolerance`. (The quick condition
  // needs its forces to 1e-4 and reports the flux only in the Reynolds number and permeability.)
  double velocity_tolerance = 0;
  // Per entry of object_forces (objects, then walls): added to the force before the relative
  // measures (a caller that reports F + G V_i per grain gives G V_i). Empty: none.
  std::vector<std::array<double, 3>> force_offset;
  // Reduced rank extrapolation of the state (lbm/extrapolation.hpp): every extrapolation_order + 1
  // windows the state is replaced by the RRE combination of the last extrapolation_order + 2
  // window-end states, and the monitor starts afresh from it (its decay ratios are of the plain
  // iteration only, so the stop rule still judges a state the solver itself reached). 0: off.
  // At most max_extrapolations cycles. Costs extrapolation_order + 2 copies of the populations.
  int extrapolation_order = 0;
  int max_extrapolations = 50;
  // Windows per cycle (0: order + 2). The window right after a jump is left out of both the
  // extrapolation and the monitor: the jump's fast transients would spoil the decay ratios.
  int extrapolation_every = 0;
  // An upper bound of the decay per window already measured on this lattice with this window (the
  // settled_decay of an earlier solve of the same geometry); NaN: none. Every mode decays at most
  // this fast, so a warm-started solve (the last solution scaled: FixedBed) can judge its distance
  // to the steady state from its first window, with r = max(known_decay, the ratios seen) instead
  // of waiting three windows for its own ratios to agree.
  double known_decay = std::numeric_limits<double>::quiet_NaN();
  // A closed domain (no pressure face) whose solid scheme leaks mass (SchemeInfo::conserves_mass
  // false): its density drifts at a constant rate and it has no steady state. After every window
  // the mean density is put back to rho0 = 1 (FlowSolver::add_density: no momentum change), so
  // the window-end states the monitor compares all hold the same mass.
  bool hold_mass = false;
};

struct SteadyReport {
  long steps = 0;
  long steps_run = 0;   // sweeps this call made: steps less those of a resumed checkpoint
  long resumed_at = 0;  // the solver's step count at the checkpoint resumed from; 0 when not resumed
  double sweep_seconds = 0;  // wall time of this call's steps_run sweeps alone (no monitor, no extrapolation)
  bool converged = false;
  int extrapolations = 0;  // state extrapolations applied (SteadyOptions::extrapolation_order)
  // How the extrapolated rule was met: by the monitor's decay estimate, or by an extrapolation's
  // jump (its relative change of the total force, the worst object's force and the velocity sum,
  // each times kJumpSafety = 4, below the tolerance; see SteadyExtrapolation).
  bool met_by_jump = false;  // (residual and decay_rate are then the window's before the jump)
  double residual = 0;
  double velocity_residual = 0, force_residual = 0;
  // The geometric estimate (whatever the rule): r, the decay of the change per window, and the
  // estimated distance to the steady state, relative, of the total force, of the worst object's
  // force (|F_k,inf - F_k| / mean_k |F_k|) and of the velocity sum; error_estimate = the largest.
  // Infinite while no decay has been seen (fewer than three windows, or r >= 1).
  long window = 0;
  bool geometric = false;  // the decay ratio has settled (see the extrapolated rule)
  // The last settled decay per window of the plain iteration (over every window of the solve,
  // extrapolations included): what a later solve of the same lattice may take as known_decay.
  double settled_decay = std::numeric_limits<double>::quiet_NaN();
  double decay_rate = std::numeric_limits<double>::quiet_NaN();
  double error_estimate = std::numeric_limits<double>::infinity();
  double total_force_error = std::numeric_limits<double>::infinity();
  double object_force_error = std::numeric_limits<double>::infinity();
  double velocity_error = std::numeric_limits<double>::infinity();
  // hold_mass: the mean density the last window lost and got back, per step (0 when off).
  double mass_leak_per_step = 0;
};

// The bookkeeping of run_to_steady, apart so that a caller stepping the solver itself (the
// convergence study, tests/unit/coupling/steady_study.cpp) applies the same rule.
class SteadyMonitor {
 public:
  explicit SteadyMonitor(const SteadyOptions& o) : o_(o) {}
  // The state at the start (before the first window).
  void start(const std::array<double, 3>& velocity_sum, const std::vector<ObjectForce>& forces);
  // Starts afresh from the state of the last update (the same as start() with that state's values).
  void rebase();
  // The last update's (or start's) velocity sum and forces, offsets included.
  const std::array<double, 3>& last_velocity_sum() const { return u_prev_; }
  const std::vector<std::array<double, 3>>& last_forces() const { return f_prev_; }
  // After a window: updates the report's residuals and estimates; true when the rule is met
  // (min_steps aside).
  bool update(const std::array<double, 3>& velocity_sum, const std::vector<ObjectForce>& forces);
  const SteadyReport& report() const { return r_; }
  // Extrapolated steady values (Aitken: X + delta r/(1-r)) of every entry's force (offset
  // included) and of the velocity sum; the current values while no decay is seen.
  std::vector<std::array<double, 3>> extrapolated_forces() const;
  std::array<double, 3> extrapolated_velocity_sum() const;

  // Everything update() carries from window to window (a checkpoint's share of the monitor).
  struct State {
    SteadyReport report;
    std::array<double, 3> u_prev{}, du_prev{}, ratios{};
    std::vector<std::array<double, 3>> f_prev, df_prev;
    double tail = 0;
    int windows = 0;
  };
  State state() const { return {r_, u_prev_, du_prev_, ratios_, f_prev_, df_prev_, tail_, windows_}; }
  void restore(const State& s);

 private:
  std::vector<std::array<double, 3>> with_offset(const std::vector<ObjectForce>& f) const;
  SteadyOptions o_;
  SteadyReport r_;
  std::array<double, 3> u_prev_{}, du_prev_{};
  std::vector<std::array<double, 3>> f_prev_, df_prev_;
  std::array<double, 3> ratios_{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                                std::numeric_limits<double>::quiet_NaN()};  // the last three window ratios
  double tail_ = std::numeric_limits<double>::infinity();  // r/(1-r), inf while unknown
  int windows_ = 0;
};

// The extrapolation cycle of run_to_steady (SteadyOptions::extrapolation_order), apart so that a
// caller stepping the solver itself (the convergence study) applies the same one. Inactive at
// order 0.
class SteadyExtrapolation {
 public:
  explicit SteadyExtrapolation(const SteadyOptions& o);
  ~SteadyExtrapolation();
  void start(const FlowSolver& s);  // the state the first cycle starts from
  // After a window that did not meet the rule: the state joins the cycle; a full cycle is replaced
  // by its extrapolation, and the monitor starts afresh from it. True when the state was replaced.
  bool after_window(FlowSolver& s, SteadyMonitor& mon);
  // The last jump's relative change (total force, worst object over the mean |F|, velocity sum),
  // and whether it meets the rule: each times 4 below its tolerance. The error left after a jump
  // was up to 3.4 x its change on the paper scene (tau 0.6-1, orders 2-5, validation/steady_study.py),
  // the remaining modes being those the cycle could not see; the monitor's decay estimate,
  // restarted at every jump, would need ~30 plain windows to settle on the slowest of them.
  std::array<double, 3> last_jump() const { return jump_; }
  bool jump_met() const { return jump_met_; }
  int applied() const { return applied_; }
  double last_residual_ratio() const { return last_ratio_; }
  std::vector<std::vector<double>> held() const;
  void restore(std::vector<std::vector<double>> held, int applied, int since);
  int windows_since() const { return since_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int max_ = 0, applied_ = 0, every_ = 0, since_ = 0;
  double last_ratio_ = 1;
  std::array<double, 3> jump_{};
  bool jump_met_ = false;
  SteadyOptions o_;
  std::vector<double> state_;
};

// Where a solve stands after a window, for its progress line: the stop rule's measure against
// its target and, from the decay per window, the steps still to come (the measure falls by r per
// window: log(target/measure)/log(r) windows).
struct SteadyOutlook {
  double residual = 0;  // the window rule's residual
  // What the rule compares with `target`: the residual (window rule), or the largest extrapolated
  // distance, times the rule's safety factor 2, in units of the force tolerance (extrapolated
  // rule; the residual until the estimate is finite).
  double measure = 0, target = 0;
  double decay_rate = std::numeric_limits<double>::quiet_NaN();
  double steps_left = std::numeric_limits<double>::quiet_NaN();  // NaN until the decay r < 1 has settled (geometric)
  // Estimated, [0, 1]: steps done over done + left, else the log-scale way from the first window's
  // measure to the target; at least steps over max_steps; 1 once the rule is met.
  double fraction = 0;
};
using SteadyProgress = std::function<void(long step, const SteadyOutlook& o, const Health& h)>;

// A solve to resume: the populations and step count of the solver (FlowSolver::set_populations),
// the monitor, and the steps this solve had done.
struct SteadyCheckpoint {
  std::vector<double> populations;
  long solver_steps = 0, done = 0;
  SteadyMonitor::State monitor;
  // The extrapolation's window-end states held so far in its cycle, and the cycles applied.
  std::vector<std::vector<double>> extrapolation_states;
  int extrapolations = 0, extrapolation_windows = 0;
  double settled_decay = std::numeric_limits<double>::quiet_NaN();  // SteadyReport::settled_decay so far
};
// Called after every window with the state to save (cheap to ignore: taken only when asked for
// through `wanted`), and once more when Interrupted unwinds the solve, with forced = true.
struct SteadyHooks {
  std::function<bool()> wanted;  // whether to take a checkpoint after this window
  std::function<void(const SteadyCheckpoint&, bool forced)> save;
  const SteadyCheckpoint* resume = nullptr;  // continue from this state instead of starting
};

SteadyReport run_to_steady(FlowSolver& s, const SteadyOptions& o, const SteadyProgress& progress = {},
                           const SteadyHooks& hooks = {});

}  // namespace qs::lbm
