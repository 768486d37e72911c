#pragma once
// Scene sections shared by several kinds.
#include <string>

#include "core/constants.hpp"
#include "scene/reader.hpp"

namespace qs::scene {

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
