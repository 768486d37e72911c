#pragma once
// Reduced rank extrapolation (RRE; Mesina 1977, Eddy 1979; Sidi, "Vector Extrapolation Methods",
// 2017) of the LBM state. A creeping-flow solve is an affine fixed-point iteration x <- T x + b
// (the quadratic terms of the equilibrium are O(Ma^2) of the drive), and what keeps it from the
// steady state for thousands of steps is a few slow modes: the pressure field diffusing like
// c_s^2 k / nu along the column. From k + 2 states one window apart, x_0 .. x_{k+1}, RRE finds the
// weights gamma (sum 1) that minimize |sum gamma_i (x_{i+1} - x_i)|, which removes k modes of the
// window map exactly; it returns sum gamma_i x_{i+1}, the combination advanced by one window
// (T applied to the extrapolated state, since T is affine). Restarted every k + 1 windows it is
// GMRES(k + 1) on the window map, so the state it gives is never further from the fixed point
// in that residual than the one it replaces (up to round-off).
#include <cstddef>
#include <vector>

namespace qs::lbm {

class StateExtrapolation {
 public:
  explicit StateExtrapolation(int order);  // order k >= 1: k + 2 states per cycle
  // Holds x (the populations, any consistent layout), dropping the oldest beyond k + 2; true once
  // k + 2 states are held.
  bool add(const std::vector<double>& x);
  bool ready() const { return int(x_.size()) == k_ + 2; }
  // The extrapolated state (needs ready()); drops the held states (the next cycle starts afresh).
  // residual_ratio: |sum gamma_i u_i| / |u_{k}|, the extrapolated
  // generalized residual against the last window's change (1: nothing gained).
  std::vector<double> extrapolate();
  double residual_ratio() const { return residual_ratio_; }
  void clear() { x_.clear(); }
  // The states held in this cycle (a checkpoint's share), and putting them back.
  const std::vector<std::vector<double>>& held() const { return x_; }
  void restore(std::vector<std::vector<double>> held);

 private:
  int k_;
  std::vector<std::vector<double>> x_;
  std::vector<double> gamma_;
  double residual_ratio_ = 1;
};

}  // namespace qs::lbm
