#pragma once
// ---------------------------------------------------------------------------------------------
// Contact law: linear spring-dashpot in the normal direction, Coulomb friction with a viscous
// regularization in the tangential direction (no tangential spring).
//   Mansouri, Delenne, El Youssoufi, Seridi, C. R. Mecanique 337 (2009) 675-681,
//   DOI 10.1016/j.crme.2009.09.002, section 2.
//
//   N = (-k_n delta - 2 alpha sqrt(m k_n) d(delta)/dt) H(-delta) n
//   T = -min(eta |v_t|, mu |N|) v_t / |v_t|
// delta = |l| - (d_i + d_j)/2 is the gap (negative in overlap), l the branch vector from j to i,
// n = l/|l|, m = m_i m_j / (m_i + m_j) the reduced mass (m_i for the floor), v_t the sliding
// velocity of the contact point of i relative to j (rotations included). Forces act on i; j gets
// the opposite.
//
// Sign of the dashpot: the paper prints "+ 2 alpha sqrt(m k_n) d(delta)/dt". With delta the gap,
// that term does positive work (m delta'' = -k delta + c delta' gains energy), so it must be a
// typo for the dissipative sign used here; with it the restitution coefficient is the textbook
// e = exp(-pi alpha / sqrt(1 - alpha^2)) that the tests check. The normal force is not clipped
// at zero (the law as written): at the end of a damped impact it is slightly attractive, and the
// contact ends when delta returns to 0, which is what makes e exactly that expression.
//
// Caveat, and the one departure from "exactly": the viscous branch eta |v_t| is explicit. With
// the paper's eta = 1 N s/m on 0.4 mm grains (m ~ 1e-7 kg) eta dt / m_t ~ 25 at the normal
// spring's time step, and an explicit update is violently unstable (the branch would reverse the
// sliding velocity many times over in one step). The regularization is therefore capped at
//   eta_eff = min(eta, kEtaCapFraction * m_t / dt),  1/m_t = 1/m_i + r_i^2/I_i + 1/m_j + r_j^2/I_j
// (m_t the effective mass of the contact point in sliding). kEtaCapFraction * m_t / dt alone
// would remove kEtaCapFraction of the sliding velocity in one step: an implicit-in-spirit bound
// (an implicit viscous update tends to m_t/dt as eta -> infinity). The fraction 1/16 keeps the
// explicit update stable for a grain with up to 16 contacts (Gershgorin bound on the viscous
// part of the update matrix, 2 * z * fraction <= 2). The Coulomb branch (sliding) is unchanged;
// only the sliding-velocity scale below which the law is viscous, v* = mu |N| / eta_eff, grows.
// Order: the law is exact; the leapfrog integrator that uses it is second order for the spring,
// first order for the velocity-dependent terms (as in YADE's NewtonIntegrator).
// ---------------------------------------------------------------------------------------------
#include <algorithm>
#include <array>
#include <cmath>

#include "core/types.hpp"
#include "dem/contact_law.hpp"

namespace qs::dem {

inline constexpr double kEtaCapFraction = 1.0 / 16.0;

// gap < 0 assumed (the caller tests for contact). gap_rate = d(delta)/dt = (v_i - v_j) . n.
inline ContactForce linear_dashpot_coulomb(const ContactLaw& p, double gap, double gap_rate, const Vec3& n,
                                           const Vec3& v_t, double reduced_mass, double sliding_mass,
                                           double dt) {
  const double kn = p.normal_stiffness;
  const double normal = -kn * gap - 2.0 * p.damping * std::sqrt(reduced_mass * kn) * gap_rate;
  ContactForce out{normal * n, normal, false};
  const double vt = v_t.norm();
  if (vt > 0.0) {
    const double eta = std::min(p.tangential_viscosity, kEtaCapFraction * sliding_mass / dt);
    const double viscous = eta * vt, coulomb = p.friction * std::abs(normal);
    out.sliding = coulomb < viscous;
    out.force -= (std::min(viscous, coulomb) / vt) * v_t;
  }
  return out;
}

// The registry's card (dem/contact_laws.hpp): no state between steps; of the [contact] keys
// beyond the shared ones (stiffness, damping, friction) it reads the tangential viscosity.
struct LinearDashpotCoulomb {
  static constexpr const char* kName = "paper";
  static constexpr bool kTangentialHistory = false;
  static constexpr std::array<const char*, 1> kKeys{"tangential_viscosity"};
  static void check(const ContactLaw&) {}
  static ContactForce force(const ContactLaw& p, const ContactKinematics& k, Vec3& /*history*/) {
    return linear_dashpot_coulomb(p, k.gap, k.gap_rate, k.n, k.v_t, k.reduced_mass, k.sliding_mass, k.dt);
  }
};

}  // namespace qs::dem
