#pragma once
// The one SI <-> lattice-unit converter. Lattice units: dx = dt = rho0 = 1.
// Built by a named factory only; everything outside lbm/ is SI, lattice numbers there are *_lu.

namespace qs {

class Units {
 public:
  // dx in m, tau dimensionless (> 0.5), nu in m^2/s, rho in kg/m^3. dt follows from
  // nu = c_s^2 (tau - 1/2) dx^2 / dt with c_s^2 = 1/3.
  static Units from_dx_tau(double dx_m, double tau, double nu_m2_s, double rho_kg_m3);
  // The tau at which a flow of peak speed u (m/s) on spacing dx runs at lattice Mach number
  // `mach` = sqrt(3) u_lu: u_lu = u dt / dx = u nu_lu dx / nu, so nu_lu = mach nu / (sqrt(3) u dx).
  static double tau_for_mach(double u_m_s, double dx_m, double nu_m2_s, double mach);

  double dx() const { return dx_; }    // m
  double dt() const { return dt_; }    // s
  double tau() const { return tau_; }
  double nu() const { return nu_; }    // m^2/s
  double rho() const { return rho_; }  // kg/m^3
  double nu_lu() const { return (tau_ - 0.5) / 3.0; }

  double length_to_lu(double m) const { return m / dx_; }
  double length_to_si(double lu) const { return lu * dx_; }
  double time_to_si(double steps) const { return steps * dt_; }
  double velocity_to_si(double lu) const { return lu * dx_ / dt_; }
  double velocity_to_lu(double m_s) const { return m_s * dt_ / dx_; }
  double pressure_unit() const { return rho_ * dx_ * dx_ / (dt_ * dt_); }  // Pa per lattice unit
  double pressure_to_lu(double pa) const { return pa / pressure_unit(); }
  double pressure_to_si(double lu) const { return lu * pressure_unit(); }
  double force_unit() const { return rho_ * dx_ * dx_ * dx_ * dx_ / (dt_ * dt_); }  // N
  double force_to_si(double lu) const { return lu * force_unit(); }
  double force_density_to_lu(double n_m3) const { return n_m3 * dt_ * dt_ / (rho_ * dx_); }
  double force_density_to_si(double lu) const { return lu * rho_ * dx_ / (dt_ * dt_); }
  double torque_to_si(double lu) const { return lu * force_unit() * dx_; }

 private:
  Units(double dx, double dt, double tau, double nu, double rho)
      : dx_(dx), dt_(dt), tau_(tau), nu_(nu), rho_(rho) {}
  double dx_, dt_, tau_, nu_, rho_;
};

}  // namespace qs
