#pragma once
// The contact law's parameters, the choice of scheme and the force a scheme returns (schemes/*.hpp: one law per file).
// SI units. Keys of the same names live in the scene's [contact] table (scene/packing_scene.hpp).
#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/types.hpp"

namespace qs::dem {

enum class ContactScheme {
  paper,   // schemes/linear_dashpot_coulomb.hpp: viscous-regularized Coulomb, no tangential spring
  spring,  // schemes/spring_dashpot_coulomb.hpp: Cundall-Strack tangential spring, dashpot, slider
};

struct ContactLaw {
  double normal_stiffness = 1.0e4;    // k_n, N/m
  double damping = 0.5;               // alpha in [0, 1), normal dashpot 2 alpha sqrt(m k_n)
  double tangential_viscosity = 1.0;  // eta, N s/m (paper scheme only)
  double friction = 0.3;              // mu
  ContactScheme scheme = ContactScheme::paper;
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

// Scheme names as the scene spells them ([contact] scheme = "..."), in the order listed to users.
inline constexpr std::array<std::pair<std::string_view, ContactScheme>, 2> kContactSchemes{{
    {"paper", ContactScheme::paper},
    {"spring", ContactScheme::spring},
}};

inline ContactScheme contact_scheme(std::string_view name) {
  std::string valid;
  for (const auto& [n, s] : kContactSchemes) {
    if (n == name) return s;
    valid += (valid.empty() ? "" : ", ") + std::string(n);
  }
  throw std::invalid_argument("dem: unknown contact scheme '" + std::string(name) + "' (one of: " + valid + ")");
}

inline std::string_view contact_scheme_name(ContactScheme s) {
  for (const auto& [n, v] : kContactSchemes)
    if (v == s) return n;
  return "?";
}

}  // namespace qs::dem
