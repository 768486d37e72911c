#pragma once
// Scene sections shared by several kinds.
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "scene/reader.hpp"

namespace qs::scene {

// Names the registries know; the driver passes them in so that scene/ stays free of lbm/ and dem/.
struct SchemeNames {
  std::vector<std::string> collision, solid_boundary, pressure_boundary;
  // schemes whose steady state does not move with tau (SchemeInfo::tau_free_steady)
  std::vector<std::string> tau_free_steady;
  bool is_tau_free(const std::string& name) const {
    for (const auto& n : tau_free_steady)
      if (n == name) return true;
    return false;
  }
  // schemes that leak mass (SchemeInfo::conserves_mass false): no state extrapolation by default
  std::vector<std::string> leaking;
  bool conserves_mass(const std::string& name) const {
    for (const auto& n : leaking)
      if (n == name) return false;
    return true;
  }
  // contact laws (dem/contact_laws.hpp), each with the [contact] keys only it reads (its kKeys)
  struct ContactLaw {
    std::string name;
    std::vector<std::string> keys;
  };
  std::vector<ContactLaw> contact_laws;
  std::vector<std::string> contact_law_names() const {
    std::vector<std::string> v;
    for (const auto& l : contact_laws) v.push_back(l.name);
    return v;
  }
};

struct FluidSpec {
  double density = 1000.0;              // kg/m^3
  double kinematic_viscosity = 1.0e-6;  // m^2/s
};
FluidSpec read_fluid(const Reader& r);

struct RunSpec {
  long long max_steps = 200000;
  double tolerance = 1.0e-8;   // relative change of mean velocity and total force per check window
  long long check_every = 0;   // steps between convergence checks; 0 = automatic
  int extrapolation = 3;       // order of the state extrapolation (lbm/extrapolation.hpp); 0 = off
};
// extrapolation: run.extrapolation's default (0 where the solid boundary leaks mass).
RunSpec read_run(const Reader& r, int extrapolation);
// The state extrapolation's order unless a scene sets it: 3, or 0 for a scheme that leaks mass.
inline int default_extrapolation(bool conserves_mass) { return conserves_mass ? 3 : 0; }
inline constexpr const char* kExtrapolationDefault = "3, or 0 where the solid boundary leaks mass (its card's conserves_mass)";

struct GravitySpec {
  double g = kGravity;  // m/s^2, along -z
};
GravitySpec read_gravity(const Reader& r);

struct SlicesSpec {
  int count = 5;
};
SlicesSpec read_slices(const Reader& r);

// [output]: the files that cost time or disk, off by default.
struct OutputSpec {
  bool fields = false;       // output.fields: fields.vti (lattice) and grains.vtp
  bool ramp_series = false;  // output.ramp_series (quick condition): ramp.pvd and ramp/grains_NNNN.vtp
};
// ramp: whether the kind has a gradient ramp (reads output.ramp_series).
OutputSpec read_output(const Reader& r, bool ramp);

// The scene's kind and name (top-level keys).
std::string read_kind(const Reader& r);
std::string read_name(const Reader& r, const std::string& fallback);

}  // namespace qs::scene
