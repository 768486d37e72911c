#pragma once
// Beyond creeping flow (issue 19): whether a quick-condition scene needs the seepage forces at the
// physical gradient (flow.regime), and the per-grain forces between solves at several gradients.
//
// In Stokes flow a grain's seepage force is proportional to the gradient, so one solve at a small
// reference gradient, scaled, gives every gradient of the ramp ("stokes"). At the Reynolds number
// of a sand at its critical gradient the fluid's inertia adds a part that grows faster than the
// gradient (Forchheimer; Ergun's second term). "inertial" solves at several physical gradients and
// carries each grain's departure from the scaled reference between them; "auto" chooses before
// any solve, from the Reynolds number that Kozeny-Carman predicts at the classical i_c.
#include <string>
#include <vector>

#include "core/types.hpp"

namespace qs::coupling {

// Re = U d_mean / nu of a packing at hydraulic gradient i, U from Kozeny-Carman on the Sauter
// diameter: U = k i rho_w g / mu, k = d_s^2 n^3 / (180 (1 - n)^2). The quick condition's
// reynolds_at_analytic_gradient is the same Re from the solved flow.
double kozeny_reynolds(double porosity, double d_sauter, double d_mean, double i, double g, double nu);

// The linear model's error at Reynolds number Re (kozeny_reynolds at the gradient): the worst
// relative error of a slice's seepage load (LinearityCheck::slice_load; the total's is nil by the
// momentum balance, so a slice's zero crossing is what moves), fitted as
// delta = coefficient Re^exponent to the inertial solves of validation/inertial_study.py
// (stored in validation/inertial_small30/solves.csv; that case holds these constants to the fit;
// docs/measurement-log.md, "Beyond creeping flow").
double predicted_linear_error(double reynolds);
struct LinearErrorLaw {
  double coefficient, exponent;
};
LinearErrorLaw linear_error_law();  // the constants of predicted_linear_error (result.json regime.law)
// "auto" takes the inertial path where predicted_linear_error at the classical i_c exceeds this:
// a slice's zero crossing moves by about its load's relative error, and half a per cent is the
// standard deviation of the paper scene's critical gradient over packings (the ensembles of
// validation/quick_condition_paper200: 0.5-0.7 % for the band and bottom-slice detectors), so a
// smaller shift is lost in the scatter of the sample itself.
inline constexpr double kInertialThreshold = 5e-3;

struct RegimeChoice {
  std::string asked;   // flow.regime
  std::string ran;     // "stokes" or "inertial"
  std::string why;     // one sentence
  double reynolds_estimate = 0;  // Kozeny-Carman's Re at the classical i_c
  double predicted_error = 0;    // predicted_linear_error(reynolds_estimate)
};
// asked: "stokes", "inertial" or "auto"; throws std::invalid_argument on anything else.
RegimeChoice choose_regime(const std::string& asked, double reynolds_estimate);

// The seepage forces between solves: grain k's force at gradient i is the scaled reference
// (i / i_ref) F_ref,k plus its departure D_k(i) from it, D_k piecewise linear in i through
// D_k(0) = 0 and the solved gradients, continued beyond the last along its last segment.
class InertialForces {
 public:
  InertialForces() = default;
  InertialForces(std::vector<Vec3> reference, double i_ref) : ref_(std::move(reference)), i_ref_(i_ref) {}
  // A solve at gradient i (> every earlier one) with its per-grain forces.
  void add(double i, const std::vector<Vec3>& force);
  bool empty() const { return i_.empty(); }
  std::vector<Vec3> at(double i) const;
  const std::vector<double>& gradients() const { return i_; }

 private:
  std::vector<Vec3> ref_;
  double i_ref_ = 1;
  std::vector<double> i_;                   // solved gradients, increasing
  std::vector<std::vector<Vec3>> departure_;  // D_k at each
};

}  // namespace qs::coupling
