#include "scene/quick_scene.hpp"

#include <fmt/format.h>

namespace qs::scene {

QuickScene read_quick_scene(const Reader& r, const SchemeNames& names) {
  QuickScene s;
  s.name = read_name(r, "quick_condition");
  if (r.has("grains.file")) {
    s.grains_file = r.path("grains.file");
    s.grains.density = r.number("grains.density", s.grains.density, "kg/m^3", Range::positive());
    if (r.has("grains.count"))
      r.fail("grains.count", "give either grains.file (a packing used as it is) or grains.count (deposit one), not both");
    s.box.lx = r.number("box.lx", "m", Range::positive());
    s.box.ly = r.number("box.ly", "m", Range::positive());
  } else {
    s.grains = read_grains(r);
    s.box = read_box(r, s.grains.d_max);
  }
  s.contact = read_contact(r);
  s.relax = read_relax(r);
  s.gravity = read_gravity(r);
  if (!(s.gravity.g > 0)) r.fail("gravity.g", "must be > 0: the quick condition is a balance against weight");
  s.slices = read_slices(r);
  s.sample_top = r.choice("sample.top", {"mean_surface", "highest_grain"}, s.sample_top);
  s.fluid = read_fluid(r);
  s.lattice = read_lattice(r, names);
  if (s.lattice.accuracy.nodes_packing > 0) s.nodes_per_d_min = s.lattice.accuracy.nodes_packing;
  s.nodes_per_d_min = r.number("lattice.nodes_per_d_min", s.nodes_per_d_min, "", Range::closed(2, 1000));
  s.i_max = r.number("gradient.max", s.i_max, "", Range::positive());
  s.i_steps = int(r.integer("gradient.steps", s.i_steps, Range::closed(3, 100000)));
  s.i_ref = r.number("gradient.reference", s.i_ref, "", Range::non_negative());
  if (r.has("gradient.linearity")) s.linearity = r.numbers("gradient.linearity", "x reference", Range::positive());
  s.recompute_forces = r.boolean("gradient.recompute_forces", s.recompute_forces);
  s.flow.max_steps = r.integer("flow.max_steps", 100000, Range::closed(1, 1e12));
  // 1e-5 per window leaves ~1e-4 of the force to come (the window is ~0.1 of the slowest decay time):
  // far below the 1 % gates, and a third fewer steps than 1e-6.
  s.flow.tolerance = r.number("flow.tolerance", 1e-5, "", Range::positive());
  s.flow.check_every = r.integer("flow.check_every", 0, Range::closed(0, 1e9));
  s.buffer_nodes = int(r.integer("flow.buffer_nodes", s.buffer_nodes, Range::closed(2, 1000)));
  s.motion_threshold = r.number("onset.motion_threshold", s.motion_threshold, "d_min", Range::positive());
  s.bulk_fraction = r.number("onset.bulk_fraction", s.bulk_fraction, "", Range{0.0, 1.0, true, true});
  s.ramp_relax_steps = r.integer("onset.max_relax_steps", s.ramp_relax_steps, Range::closed(1, 1e12));
  s.window_steps = r.integer("onset.window_steps", s.window_steps, Range::closed(1, 1e12));
  s.bisection_steps = int(r.integer("onset.bisection_steps", s.bisection_steps, Range::closed(0, 30)));
  return s;
}

}  // namespace qs::scene
