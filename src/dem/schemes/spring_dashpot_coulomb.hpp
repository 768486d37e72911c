#pragma once
// ---------------------------------------------------------------------------------------------
// Contact law "spring": linear spring-dashpot in the normal direction, Cundall-Strack tangential
// spring with a dashpot and a Coulomb slider in the tangential direction.
//   Cundall & Strack, Geotechnique 29 (1979) 47-65, DOI 10.1680/geot.1979.29.1.47;
//   as YADE's ViscElMat + Law2_ScGeom_ViscElPhys_Basic implement it (the reference of
//   reference_cases/yade/packing; YADE 2023.02a, pkg/dem/ViscoelasticPM.cpp).
//
//   N   = max(0, -k_n delta - 2 alpha sqrt(m k_n) d(delta)/dt) n
//   s  <- R s + v_t dt                    (elastic tangential displacement, per contact)
//   T_e = -k_s s
//   |T_e| >  mu |N|: s <- s mu |N| / |T_e|,  T = -k_s s                  (sliding)
//   |T_e| <= mu |N|:                         T = -k_s s - c_s v_t        (stuck)
//   k_s = ratio * k_n (default 2/7, Silbert et al. 2001),  c_s = 2 alpha_t sqrt(m k_s)
// delta, n, m (reduced mass; m_i for the floor), v_t (sliding velocity of the contact point of i
// relative to j, rotations included) as in linear_dashpot_coulomb.hpp; forces on i.
// alpha_t defaults to alpha: YADE's cs = cn sqrt(ks/kn), the same damping ratio tangentially.
// R carries s with the contact frame: s is projected onto the current tangent plane and turned
// about n by the mean spin of the two grains, dt (w_i + w_j) . n / 2 (YADE's ScGeom::rotate),
// then given back its length (a rigid rotation: the frame's turning stores no energy).
//
// The history s lives per contact (grain pair with its periodic image, or grain and floor): it is
// created at zero when the grains first overlap (and takes that step's increment, as YADE does)
// and dropped when they separate. Simulation keeps it; this file only updates it.
//
// What is exact, and what is not: the law is YADE's, term by term, including its two choices
// that differ from linear_dashpot_coulomb.hpp: the normal force is clipped at zero (no attraction
// at the end of a damped impact, so e is slightly above exp(-pi alpha / sqrt(1 - alpha^2))),
// and the tangential dashpot acts only while stuck (a sliding contact carries exactly mu |N|).
// A stuck contact can hold any tangential load below mu |N| at rest, which is what the "paper"
// law cannot. Increments v_t dt use the half-step velocities that move the grains, so s is
// exactly the contact point's accumulated tangential displacement (the tests check k_s times
// it); the dashpot uses the predicted v(t) as the normal dashpot does. Caveats: lever arms are
// the radii (the Simulation's convention), not the distances to the middle of the overlap, so
// angular momentum changes by gap n x T per step (|gap| / d ~ 1e-4 of the torque here);
// no rolling resistance. Explicit stability: k_s < k_n, so the normal spring sets dt.
// ---------------------------------------------------------------------------------------------
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/types.hpp"
#include "dem/contact_law.hpp"

namespace qs::dem {

// gap < 0 assumed (the caller tests for contact). gap_rate = (v_i - v_j) . n at time t.
// v_t: sliding velocity at time t (dashpot); slip: v_t at the half step times dt (the spring's
// increment this step); twist: dt (w_i + w_j) . n / 2. spring: s, in/out (zero for a new contact).
inline ContactForce spring_dashpot_coulomb(const ContactLaw& p, double gap, double gap_rate, const Vec3& n,
                                           const Vec3& v_t, const Vec3& slip, double twist, double reduced_mass,
                                           Vec3& spring) {
  const double kn = p.normal_stiffness, ks = p.tangential_stiffness_ratio * kn;
  const double normal = std::max(0.0, -kn * gap - 2.0 * p.damping * std::sqrt(reduced_mass * kn) * gap_rate);
  // Carry s with the contact frame (rigid rotation), then add this step's slip.
  const double len2 = spring.squaredNorm();
  if (len2 > 0.0) {
    Vec3 s = spring - spring.dot(n) * n;
    s += twist * n.cross(s);
    const double l2 = s.squaredNorm();
    spring = l2 > 0.0 ? Vec3(s * std::sqrt(len2 / l2)) : Vec3::Zero();
  }
  spring += slip;
  ContactForce out{normal * n, normal, false};
  const double cap = p.friction * normal, elastic = ks * spring.norm();
  if (elastic > cap) {
    spring *= cap / elastic;  // the slider: the spring stretches no further than mu |N| / k_s
    out.sliding = true;
    out.force -= ks * spring;
  } else {
    const double cs = 2.0 * p.tangential_damping_ratio() * std::sqrt(reduced_mass * ks);
    out.force -= ks * spring + cs * v_t;
  }
  return out;
}

// The registry's card (dem/contact_laws.hpp): the tangential spring is the contact's history,
// carried from step to step; it reads the spring's stiffness and damping ratios.
struct SpringDashpotCoulomb {
  static constexpr const char* kName = "spring";
  static constexpr bool kTangentialHistory = true;
  static constexpr std::array<const char*, 2> kKeys{"tangential_stiffness_ratio", "tangential_damping"};
  static void check(const ContactLaw& p) {
    if (!(p.tangential_stiffness_ratio > 0.0) || !(p.tangential_damping_ratio() >= 0.0 && p.tangential_damping_ratio() < 1.0))
      throw std::invalid_argument("dem::Simulation: tangential spring parameters out of range");
  }
  static ContactForce force(const ContactLaw& p, const ContactKinematics& k, Vec3& history) {
    return spring_dashpot_coulomb(p, k.gap, k.gap_rate, k.n, k.v_t, k.slip, k.twist, k.reduced_mass, history);
  }
};

}  // namespace qs::dem
