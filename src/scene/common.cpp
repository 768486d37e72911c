#include "scene/common.hpp"

namespace qs::scene {

FluidSpec read_fluid(const Reader& r) {
  FluidSpec f;
  f.density = r.number("fluid.density", f.density, "kg/m^3", Range::positive());
  f.kinematic_viscosity = r.number("fluid.kinematic_viscosity", f.kinematic_viscosity, "m^2/s", Range::positive());
  return f;
}

RunSpec read_run(const Reader& r) {
  RunSpec s;
  s.max_steps = r.integer("run.max_steps", s.max_steps, Range::closed(1, 1e12));
  s.tolerance = r.number("run.tolerance", s.tolerance, "", Range::positive());
  s.check_every = r.integer("run.check_every", s.check_every, Range::closed(0, 1e9));
  return s;
}

GravitySpec read_gravity(const Reader& r) {
  GravitySpec g;
  g.g = r.number("gravity.g", g.g, "m/s^2", Range::non_negative());
  return g;
}

SlicesSpec read_slices(const Reader& r) {
  SlicesSpec s;
  s.count = static_cast<int>(r.integer("slices.count", s.count, Range::closed(1, 1000)));
  return s;
}

std::string read_kind(const Reader& r) {
  return r.choice("kind", {"flow", "packing", "quick_condition"});
}

std::string read_name(const Reader& r, const std::string& fallback) {
  std::string n = r.string("name", fallback);
  if (n.empty() || n.find('/') != std::string::npos) r.fail("name", "must be a non-empty name without '/'");
  return n;
}

}  // namespace qs::scene
