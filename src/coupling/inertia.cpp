#include "coupling/inertia.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "lbm/estimates.hpp"

namespace qs::coupling {

// The fit of validation/inertial_study.py over its converged solves (the header of
// validation/inertial_small30/solves.csv; that case fails when these differ from a refit of it).
constexpr double kInertialCoefficient = 0.002351519606;
constexpr double kInertialExponent = 0.8292153487;

double kozeny_reynolds(double porosity, double d_sauter, double d_mean, double i, double g, double nu) {
  const double k = lbm::kozeny_carman_permeability(d_sauter, porosity);  // any length unit: here m
  const double U = k * i * g / nu;  // rho_w g i / mu with mu = rho_w nu
  return U * d_mean / nu;
}

double predicted_linear_error(double reynolds) { return kInertialCoefficient * std::pow(reynolds, kInertialExponent); }

LinearErrorLaw linear_error_law() { return {kInertialCoefficient, kInertialExponent}; }

RegimeChoice choose_regime(const std::string& asked, double reynolds_estimate) {
  RegimeChoice c;
  c.asked = asked;
  c.reynolds_estimate = reynolds_estimate;
  c.predicted_error = predicted_linear_error(reynolds_estimate);
  if (asked == "stokes" || asked == "inertial") {
    c.ran = asked;
    c.why = fmt::format("flow.regime = \"{}\"", asked);
  } else if (asked == "auto") {
    const bool inertial = c.predicted_error > kInertialThreshold;
    c.ran = inertial ? "inertial" : "stokes";
    c.why = fmt::format("Re = {:.3g} at the classical i_c (Kozeny-Carman): the linear model's predicted error {:.2g} % is {} "
                        "the {:.2g} % threshold",
                        reynolds_estimate, 100 * c.predicted_error, inertial ? "above" : "within", 100 * kInertialThreshold);
  } else {
    throw std::invalid_argument("flow.regime: '" + asked + "' is none of auto, stokes, inertial");
  }
  return c;
}

void InertialForces::add(double i, const std::vector<Vec3>& force) {
  if (force.size() != ref_.size() || !(i > 0) || (!i_.empty() && !(i > i_.back())))
    throw std::invalid_argument("InertialForces::add: one force per grain, at increasing gradients > 0");
  std::vector<Vec3> D(force.size());
  for (std::size_t k = 0; k < force.size(); ++k) D[k] = force[k] - (i / i_ref_) * ref_[k];
  i_.push_back(i);
  departure_.push_back(std::move(D));
}

std::vector<Vec3> InertialForces::at(double i) const {
  std::vector<Vec3> f(ref_.size());
  for (std::size_t k = 0; k < f.size(); ++k) f[k] = (i / i_ref_) * ref_[k];
  if (i_.empty() || i <= 0) return f;
  // the segment [a, b] holding i (the first below the first solve, the last beyond the last)
  std::size_t s = 0;
  while (s + 1 < i_.size() && i > i_[s]) ++s;
  const double a = s == 0 ? 0.0 : i_[s - 1], b = i_[s];
  const double t = (i - a) / (b - a);
  for (std::size_t k = 0; k < f.size(); ++k) {
    const Vec3 Da = s == 0 ? Vec3::Zero() : departure_[s - 1][k];
    f[k] += Da + t * (departure_[s][k] - Da);
  }
  return f;
}

}  // namespace qs::coupling
