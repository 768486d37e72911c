#include "lbm/steady.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/progress.hpp"
#include "lbm/extrapolation.hpp"

namespace qs::lbm {
namespace {
using V3 = std::array<double, 3>;
double norm3(const V3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double rel_change(const V3& now, const V3& before) {
  const double scale = std::max(norm3(now), norm3(before));
  if (scale == 0.0) return 0.0;  // nothing moves and nothing pushes: trivially steady
  return norm3(sub(now, before)) / scale;
}
double ratio(double a, double scale) { return scale > 0 ? a / scale : 0.0; }
V3 sum(const std::vector<V3>& f) {
  V3 t{};
  for (const auto& x : f)
    for (int a = 0; a < 3; ++a) t[a] += x[a];
  return t;
}
V3 total_force(const std::vector<ObjectForce>& f) {
  V3 t{};
  for (const auto& x : f)
    for (int a = 0; a < 3; ++a) t[a] += x.force[a];
  return t;
}
// Mean |F| over the entries that carry force (an unused wall or a periodic face carries none).
double mean_force(const std::vector<V3>& f) {
  double mx = 0;
  for (const auto& x : f) mx = std::max(mx, norm3(x));
  double s = 0;
  int n = 0;
  for (const auto& x : f)
    if (norm3(x) > 1e-12 * mx) {
      s += norm3(x);
      ++n;
    }
  return n > 0 ? s / n : 0.0;
}
// What both rules measure of a change (df, du) of the forces f and velocity sum u, relative: of
// the total force, of the worst entry's force over the mean |F|, and of the velocity sum.
std::array<double, 3> relative_changes(const std::vector<V3>& f, const std::vector<V3>& df, const V3& u, const V3& du) {
  double worst = 0;
  for (const auto& d : df) worst = std::max(worst, norm3(d));
  return {ratio(norm3(sum(df)), norm3(sum(f))), ratio(worst, mean_force(f)), ratio(norm3(du), norm3(u))};
}
// Below this share of the tolerance, one window's change cannot add up to the tolerance unless
// the decay per window is slower than 0.999: converged even where round-off hides the decay.
constexpr double kFloor = 1e-3;
constexpr double kSteadyRatio = 0.1;
// The extrapolated rule stops at half the tolerance: on the paper scene the true distance was up
// to 1.45 x the estimate at tau = 0.7 (0.95-1.02 x at 0.8-1), the ratio still creeping up within
// the band above (validation/steady_study.py).
constexpr double kSafety = 2.0;
constexpr double kJumpSafety = 4.0;  // see SteadyExtrapolation::jump_met
double velocity_tolerance(const SteadyOptions& o) { return o.velocity_tolerance > 0 ? o.velocity_tolerance : o.tolerance; }
std::vector<V3> with_offsets(const std::vector<ObjectForce>& f, const std::vector<V3>& offset) {
  std::vector<V3> out(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    out[k] = f[k].force;
    if (k < offset.size())
      for (int a = 0; a < 3; ++a) out[k][a] += offset[k][a];
  }
  return out;
}
}  // namespace

std::vector<V3> SteadyMonitor::with_offset(const std::vector<ObjectForce>& f) const { return with_offsets(f, o_.force_offset); }

void SteadyMonitor::start(const V3& velocity_sum, const std::vector<ObjectForce>& forces) {
  u_prev_ = velocity_sum;
  f_prev_ = with_offset(forces);
  rebase();
}

void SteadyMonitor::rebase() {
  df_prev_.clear();
  du_prev_ = {};
  ratios_.fill(std::numeric_limits<double>::quiet_NaN());
  tail_ = std::numeric_limits<double>::infinity();
  windows_ = 0;
  r_ = SteadyReport{};
}

bool SteadyMonitor::update(const V3& u, const std::vector<ObjectForce>& forces) {
  const auto f = with_offset(forces);
  ++windows_;
  // The residual of the window rule, as before issue 14: total force without offsets.
  std::vector<ObjectForce> prev(f_prev_.size());
  for (std::size_t k = 0; k < f_prev_.size(); ++k) {
    prev[k].force = f_prev_[k];
    if (k < o_.force_offset.size())
      for (int a = 0; a < 3; ++a) prev[k].force[a] -= o_.force_offset[k][a];
  }
  r_.velocity_residual = rel_change(u, u_prev_);
  r_.force_residual = rel_change(total_force(forces), total_force(prev));
  r_.residual = std::max(r_.velocity_residual, r_.force_residual);

  // Changes in this window, their norms, and the decay against the previous window.
  std::vector<V3> df(f.size());
  double n2 = 0, n2_prev = 0;
  for (std::size_t k = 0; k < f.size(); ++k) {
    df[k] = k < f_prev_.size() ? sub(f[k], f_prev_[k]) : V3{};
    n2 += df[k][0] * df[k][0] + df[k][1] * df[k][1] + df[k][2] * df[k][2];
    if (k < df_prev_.size()) n2_prev += df_prev_[k][0] * df_prev_[k][0] + df_prev_[k][1] * df_prev_[k][1] + df_prev_[k][2] * df_prev_[k][2];
  }
  const V3 du = sub(u, u_prev_);
  double q = std::numeric_limits<double>::quiet_NaN();
  if (windows_ >= 2) {
    const double qf = n2_prev > 0 ? std::sqrt(n2 / n2_prev) : (n2 > 0 ? INFINITY : 0.0);
    const double nu_prev = norm3(du_prev_);
    const double qu = nu_prev > 0 ? norm3(du) / nu_prev : (norm3(du) > 0 ? INFINITY : 0.0);
    q = std::max(qf, qu);
  }
  // r: the largest of the last three ratios (one window's ratio can dip while a slower mode takes
  // over). Geometric: the three agree to a tenth of 1 - r, i.e. r/(1-r) is known to ~10 %. While a
  // slower mode takes over, the ratio climbs window after window (0.2 -> 0.97 over 20 windows on
  // the paper scene at tau = 0.55) and an estimate from it falls short of the true distance; and a
  // fast first transient gives small ratios that agree for two windows before the slower mode
  // shows (a 20-layer bed at tau 1: 0.06 twice, then 0.7): three windows catch it.
  ratios_[0] = ratios_[1];
  ratios_[1] = ratios_[2];
  ratios_[2] = q;
  const double qmax = std::max({ratios_[0], ratios_[1], ratios_[2]});
  const double qmin = std::min({ratios_[0], ratios_[1], ratios_[2]});
  const bool seen = !std::isnan(ratios_[0]) && !std::isnan(ratios_[1]) && !std::isnan(ratios_[2]);
  double r = seen ? qmax : (!std::isnan(ratios_[1]) && !std::isnan(q) ? std::max(ratios_[1], q)
                                                                      : std::numeric_limits<double>::quiet_NaN());
  r_.geometric = seen && r < 1 && qmax - qmin <= kSteadyRatio * (1 - r);
  r_.decay_rate = r;
  if (o_.known_decay > 0 && o_.known_decay < 1) {  // a bound from an earlier solve of this lattice
    double rk = o_.known_decay;
    for (double x : ratios_)
      if (!std::isnan(x)) rk = std::max(rk, x);
    r_.decay_rate = r = rk;
    r_.geometric = r < 1;
  }
  tail_ = (!std::isnan(r) && r < 1) ? r / (1 - r) : std::numeric_limits<double>::infinity();

  const auto [c_total, c_object, c_velocity] = relative_changes(f, df, u, du);
  const double c_max = std::max({c_total, c_object, c_velocity});
  if (std::isfinite(tail_)) {
    r_.total_force_error = c_total * tail_;
    r_.object_force_error = c_object * tail_;
    r_.velocity_error = c_velocity * tail_;
    r_.error_estimate = std::max({r_.total_force_error, r_.object_force_error, r_.velocity_error});
  } else {
    r_.total_force_error = r_.object_force_error = r_.velocity_error = r_.error_estimate =
        c_max == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  }
  u_prev_ = u;
  du_prev_ = du;
  f_prev_ = f;
  df_prev_ = std::move(df);
  if (o_.rule == StopRule::window) return r_.residual < o_.tolerance;
  const double tol_u = velocity_tolerance(o_);
  if (r_.geometric && kSafety * std::max(r_.total_force_error, r_.object_force_error) < o_.tolerance &&
      kSafety * r_.velocity_error < tol_u)
    return true;
  return windows_ >= 2 && std::max(c_total, c_object) < kFloor * o_.tolerance && c_velocity < kFloor * tol_u;
}

void SteadyMonitor::restore(const State& s) {
  r_ = s.report;
  u_prev_ = s.u_prev;
  du_prev_ = s.du_prev;
  ratios_ = s.ratios;
  f_prev_ = s.f_prev;
  df_prev_ = s.df_prev;
  tail_ = s.tail;
  windows_ = s.windows;
}

std::vector<V3> SteadyMonitor::extrapolated_forces() const {
  auto f = f_prev_;
  if (std::isfinite(tail_))
    for (std::size_t k = 0; k < f.size() && k < df_prev_.size(); ++k)
      for (int a = 0; a < 3; ++a) f[k][a] += df_prev_[k][a] * tail_;
  return f;
}

V3 SteadyMonitor::extrapolated_velocity_sum() const {
  V3 u = u_prev_;
  if (std::isfinite(tail_))
    for (int a = 0; a < 3; ++a) u[a] += du_prev_[a] * tail_;
  return u;
}

struct SteadyExtrapolation::Impl {
  StateExtrapolation x;
};
SteadyExtrapolation::SteadyExtrapolation(const SteadyOptions& o) : max_(o.max_extrapolations), o_(o) {
  if (o.extrapolation_order <= 0) return;
  impl_ = std::make_unique<Impl>(Impl{StateExtrapolation(o.extrapolation_order)});
  every_ = std::max(o.extrapolation_every > 0 ? o.extrapolation_every : o.extrapolation_order + 2, o.extrapolation_order + 1);
}
SteadyExtrapolation::~SteadyExtrapolation() = default;
void SteadyExtrapolation::start(const FlowSolver& s) {
  if (!impl_) return;
  impl_->x.clear();
  since_ = 1;  // a start from a guess is like a jump, but its first window needs no skipping
  s.populations(state_);
  impl_->x.add(state_);
}
bool SteadyExtrapolation::after_window(FlowSolver& s, SteadyMonitor& mon) {
  if (!impl_ || applied_ >= max_) return false;
  ++since_;
  s.populations(state_);
  impl_->x.add(state_);  // holds the latest order + 2
  if (since_ == 1) {  // the first window after a jump: the monitor starts here
    mon.rebase();
    return false;
  }
  if (since_ < every_ || !impl_->x.ready()) return false;
  const auto u0 = mon.last_velocity_sum();
  const auto f0 = mon.last_forces();
  state_ = impl_->x.extrapolate();
  last_ratio_ = impl_->x.residual_ratio();
  s.set_populations(state_, s.steps_done());
  ++applied_;
  since_ = 0;
  const auto u1 = s.moments().velocity_sum;
  const auto forces = s.object_forces({});
  const auto f1 = with_offsets(forces, o_.force_offset);
  std::vector<V3> df(f1.size());
  for (std::size_t k = 0; k < f1.size(); ++k) df[k] = sub(f1[k], f0[k]);
  jump_ = relative_changes(f1, df, u1, sub(u1, u0));
  const double tol_u = velocity_tolerance(o_);
  jump_met_ = o_.rule == StopRule::extrapolated && kJumpSafety * std::max(jump_[0], jump_[1]) < o_.tolerance &&
              kJumpSafety * jump_[2] < tol_u;
  mon.start(u1, forces);
  return true;
}
std::vector<std::vector<double>> SteadyExtrapolation::held() const {
  return impl_ ? impl_->x.held() : std::vector<std::vector<double>>{};
}
void SteadyExtrapolation::restore(std::vector<std::vector<double>> held, int applied, int since) {
  applied_ = applied;
  since_ = since;
  if (impl_) impl_->x.restore(std::move(held));
}

namespace {
SteadyOutlook outlook(const SteadyReport& r, const SteadyOptions& o, long window, long done, bool met, double& first) {
  SteadyOutlook out;
  out.residual = r.residual;
  out.target = o.tolerance;
  out.measure = r.residual;
  if (o.rule == StopRule::extrapolated && std::isfinite(r.error_estimate)) {
    const double tol_u = velocity_tolerance(o);
    out.measure = kSafety * std::max(std::max(r.total_force_error, r.object_force_error), r.velocity_error * o.tolerance / tol_u);
  }
  out.decay_rate = r.decay_rate;
  if (!(first > 0) && out.measure > 0 && std::isfinite(out.measure)) first = out.measure;
  const double by_steps = o.max_steps > 0 ? double(done) / double(o.max_steps) : 0.0;
  if (met) {
    out.fraction = 1;
    out.steps_left = 0;
    return out;
  }
  // The decay rate only once it has settled: the first windows' fast transients give small ratios
  // (0.06 where the slower mode then decays at 0.96), and a steps-left from them would be far short.
  if (r.geometric && std::isfinite(r.decay_rate) && r.decay_rate > 0 && r.decay_rate < 1 && out.measure > out.target &&
      std::isfinite(out.measure)) {
    out.steps_left = std::log(out.target / out.measure) / std::log(r.decay_rate) * double(window);
    out.fraction = double(done) / (double(done) + out.steps_left);
  } else {
    out.fraction = std::isfinite(out.measure) ? log_fraction(first, out.measure, out.target) : 0.0;
  }
  out.fraction = std::clamp(std::max(out.fraction, by_steps), 0.0, 1.0);
  // Not met yet means one more window at least (the extrapolated rule also waits for its decay
  // ratios to agree while the distance is already below the target): 1 is for the end alone.
  out.fraction = std::min(out.fraction, double(done) / double(done + window));
  if (std::isfinite(out.steps_left)) out.steps_left = std::min(out.steps_left, double(o.max_steps - done));
  return out;
}

// The window: the option's, or twice the longest box edge (a sound crossing), at least 50. Even:
// the forces carry a mode that flips sign every step and decays at ~1e-4 per step (1e-2 of the
// worst grain's force after 20 000 steps on the paper scene at tau 1), so windows of an odd length
// never see a steady state and an extrapolation over them converges to a wrong one.
long steady_window(const SteadyOptions& o, const Topology& t) {
  long window = o.check_every > 0 ? o.check_every : std::max<long>(50, 2L * std::max({t.nx(), t.ny(), t.nz()}));
  return window + window % 2;
}

void refuse_divergence(const FlowSolver& s, const Health& h) {
  if (h.ok) return;
  const auto& x = s.topology().coord(h.bad_node);
  throw DivergenceError(fmt::format(
      "at step {} the state left the valid range at cell ({}, {}, {}) (rho in [{:.4g}, {:.4g}], max |u| = {:.3g} "
      "lattice units); lower the pressure drop or body force (Mach), raise lattice.tau, or refine the lattice",
      s.steps_done(), x[0], x[1], x[2], h.rho_min, h.rho_max, h.u_max));
}

SteadyCheckpoint make_checkpoint(const FlowSolver& s, long done, const SteadyMonitor& mon, const SteadyExtrapolation& ex,
                                 double settled) {
  SteadyCheckpoint c;
  s.populations(c.populations);
  c.solver_steps = s.steps_done();
  c.done = done;
  c.monitor = mon.state();
  c.extrapolation_states = ex.held();
  c.extrapolations = ex.applied();
  c.extrapolation_windows = ex.windows_since();
  c.settled_decay = settled;
  return c;
}

// A solve met by a jump: the monitor restarted there, so the estimate is the jump's change times
// kJumpSafety / kSafety (both ways of meeting the rule then read kSafety x estimate < tolerance),
// and the residuals and decay are those of the window before the jump (the restarted monitor has
// seen none).
void report_jump(SteadyReport& r, const SteadyReport& last_window, const SteadyExtrapolation& ex) {
  r.met_by_jump = true;
  r.residual = last_window.residual;
  r.velocity_residual = last_window.velocity_residual;
  r.force_residual = last_window.force_residual;
  r.decay_rate = last_window.decay_rate;
  r.geometric = last_window.geometric;
  r.total_force_error = ex.last_jump()[0] * kJumpSafety / kSafety;
  r.object_force_error = ex.last_jump()[1] * kJumpSafety / kSafety;
  r.velocity_error = ex.last_jump()[2] * kJumpSafety / kSafety;
  r.error_estimate = std::max({r.total_force_error, r.object_force_error, r.velocity_error});
}

// SteadyOptions::hold_mass: the mean density back to rho0 = 1; returns what it had lost.
double restore_mass(FlowSolver& s) {
  const double lost = 1.0 - s.moments().mass / double(s.topology().size());
  s.add_density(lost);
  return lost;
}
}  // namespace

SteadyReport run_to_steady(FlowSolver& s, const SteadyOptions& o, const SteadyProgress& progress, const SteadyHooks& hooks) {
  const long window = steady_window(o, s.topology());
  SteadyMonitor mon(o);
  bool converged = false;
  long done = 0;
  double first = 0;  // the first window's measure, for the progress fraction
  SteadyExtrapolation ex(o);
  bool jump_met = false;
  SteadyReport last_window;  // the monitor's report of the last window, before any jump restarted it
  double settled = std::numeric_limits<double>::quiet_NaN();  // SteadyReport::settled_decay
  if (hooks.resume) {
    s.set_populations(hooks.resume->populations, hooks.resume->solver_steps);
    mon.restore(hooks.resume->monitor);
    done = hooks.resume->done;
    ex.restore(hooks.resume->extrapolation_states, hooks.resume->extrapolations, hooks.resume->extrapolation_windows);
    settled = hooks.resume->settled_decay;
  } else {
    mon.start(s.moments().velocity_sum, s.object_forces({}));
    ex.start(s);
  }
  const long entry_steps = s.steps_done();
  const auto checkpoint = [&] { return make_checkpoint(s, done, mon, ex, settled); };
  double leak = 0;      // SteadyReport::mass_leak_per_step
  double sweep_s = 0;  // in step() only: the kernel's rate apart from the monitor and the extrapolation
  while (done < o.max_steps) {
    const long n = std::min(window, o.max_steps - done);
    const auto t0 = std::chrono::steady_clock::now();
    s.step(n);
    sweep_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    done += n;
    const Health h = s.health();
    refuse_divergence(s, h);
    if (o.hold_mass) leak = restore_mass(s) / double(n);
    bool met = mon.update(s.moments().velocity_sum, s.object_forces({}));
    const SteadyReport seen = mon.report();  // this window's, before an extrapolation restarts the monitor
    last_window = seen;
    if (seen.geometric) settled = seen.decay_rate;
    bool jumped = false;
    if (!(done >= o.min_steps && met) && done < o.max_steps) jumped = ex.after_window(s, mon);
    if (jumped && ex.jump_met() && done >= o.min_steps) {
      jump_met = true;
      met = true;
    }
    if (hooks.save && hooks.wanted && hooks.wanted()) hooks.save(checkpoint(), false);
    try {
      if (progress)
        progress(s.steps_done(), outlook(seen, o, window, done, (done >= o.min_steps && met) || done >= o.max_steps, first),
                 h);
    } catch (const Interrupted&) {
      if (hooks.save) hooks.save(checkpoint(), true);
      throw;
    }
    if (done >= o.min_steps && met) {
      converged = true;
      break;
    }
  }
  SteadyReport r = mon.report();
  r.converged = converged;
  r.extrapolations = ex.applied();
  if (jump_met) report_jump(r, last_window, ex);
  r.window = window;
  r.steps = s.steps_done();
  r.steps_run = s.steps_done() - entry_steps;
  r.sweep_seconds = sweep_s;
  r.mass_leak_per_step = leak;
  r.settled_decay = settled;
  r.resumed_at = hooks.resume ? hooks.resume->solver_steps : 0;
  return r;
}

}  // namespace qs::lbm
