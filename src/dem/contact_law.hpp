#pragma once
// The contact law's parameters, the choice of law, and what a law is given and returns (schemes/*.hpp:
// one law per file; dem/contact_laws.hpp: the registry).
// SI units. Keys of the same names live in the scene's [contact] table (scene/packing_scene.hpp).
#include <stdexcept>
#include <string>

#include "core/types.hpp"

namespace qs::dem {

struct ContactLaw {
  double normal_stiffness = 1.0e4;    // k_n, N/m
  double damping = 0.5;               // alpha in [0, 1), normal dashpot 2 alpha sqrt(m k_n)
  double tangential_viscosity = 1.0;  // eta, N s/m (paper scheme only)
  double friction = 0.3;              // mu
  std::string scheme = "paper";       // the law's name in the registry (dem/contact_laws.hpp)
  double tangential_stiffness_ratio = 2.0 / 7.0;  // k_s / k_n (spring scheme only)
  double tangential_damping = -1.0;   // alpha_t in [0, 1) (spring only); < 0: alpha_t = alpha
  double tangential_damping_ratio() const { return tangential_damping < 0.0 ? damping : tangential_damping; }
};

// What every scheme returns for one contact.
struct ContactForce {
  Vec3 force;       // on i, N
  double normal;    // signed normal magnitude N . n, N (> 0 repulsive)
  bool sliding;     // on the Coulomb branch
};

// What a law is given for one contact, computed by the contact sweep for any law. Forces act on i.
struct ContactKinematics {
  double gap;           // delta = |l| - (d_i + d_j)/2, < 0 in contact
  double gap_rate;      // d(delta)/dt = (v_i - v_j) . n at time t
  Vec3 n;               // unit normal from j to i
  Vec3 v_t;             // sliding velocity of the contact point at time t (rotations included)
  Vec3 slip;            // the sliding displacement of this step: dt x the half-step sliding velocity
  double twist;         // dt (w_i + w_j) . n / 2: the contact frame's rotation about n this step
  double reduced_mass;  // m_i m_j / (m_i + m_j) (m_i for the floor)
  double sliding_mass;  // 1 / (1/m_i + r_i^2/I_i + 1/m_j + r_j^2/I_j): the contact point's sliding mass
  double dt;            // s
};

}  // namespace qs::dem
