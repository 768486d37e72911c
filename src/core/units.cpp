#include "core/units.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"

namespace qs {

double Units::tau_for_mach(double u_m_s, double dx_m, double nu_m2_s, double mach) {
  if (!(u_m_s > 0) || !(dx_m > 0) || !(nu_m2_s > 0) || !(mach > 0))
    throw InputError(fmt::format("tau for Mach {:g} at u = {:g} m/s, dx = {:g} m, nu = {:g} m^2/s: each must be > 0", mach,
                                 u_m_s, dx_m, nu_m2_s));
  return 0.5 + 3 * mach * nu_m2_s / (std::sqrt(3.0) * u_m_s * dx_m);
}

Units Units::from_dx_tau(double dx_m, double tau, double nu_m2_s, double rho_kg_m3) {
  if (!(dx_m > 0.0) || !std::isfinite(dx_m))
    throw InputError(fmt::format("lattice spacing dx = {} m: must be > 0", dx_m));
  if (!(tau > 0.5) || !std::isfinite(tau))
    throw InputError(fmt::format("lattice.tau = {}: must be > 0.5 (BGK/TRT need positive viscosity)", tau));
  if (!(nu_m2_s > 0.0) || !std::isfinite(nu_m2_s))
    throw InputError(fmt::format("fluid.kinematic_viscosity = {} m^2/s: must be > 0", nu_m2_s));
  if (!(rho_kg_m3 > 0.0) || !std::isfinite(rho_kg_m3))
    throw InputError(fmt::format("fluid.density = {} kg/m^3: must be > 0", rho_kg_m3));
  const double dt = (tau - 0.5) / 3.0 * dx_m * dx_m / nu_m2_s;
  return Units(dx_m, dt, tau, nu_m2_s, rho_kg_m3);
}

}  // namespace qs
