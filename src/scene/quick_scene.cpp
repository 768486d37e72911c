#include "scene/quick_scene.hpp"

#include <fmt/format.h>

namespace qs::scene {

QuickScene read_quick_scene(const Reader& r, const SchemeNames& names) {
  QuickScene s;
  s.name = read_name(r, "quick_condition");
  if (r.has("grains.file")) {
    s.grains_file = r.path("grains.file", {"spheres CSV (x,y,z,d in m) of a packing used as it is, instead of depositing one",
                                             "none (deposit grains.count grains)"});
    s.grains.density = r.number("grains.density", s.grains.density, "kg/m^3", Range::positive(), {"grain density (quartz: 2600)"});
    if (r.has("grains.count"))
      r.fail("grains.count", "give either grains.file (a packing used as it is) or grains.count (deposit one), not both");
    s.box.lx = r.number("box.lx", "m", Range::positive(), {"periodic box length along x (>= grains.d_max)"});
    s.box.ly = r.number("box.ly", "m", Range::positive(), {"periodic box length along y (>= grains.d_max)"});
  } else {
    s.grains = read_grains(r);
    s.box = read_box(r, s.grains.d_max);
  }
  s.contact = read_contact(r);
  s.relax = read_relax(r);
  s.gravity = read_gravity(r);
  if (!(s.gravity.g > 0)) r.fail("gravity.g", "must be > 0: the quick condition is a balance against weight");
  s.slices = read_slices(r);
  s.sample_top = r.choice("sample.top", {"bulk_equivalent", "mean_surface", "highest_grain"}, s.sample_top,
                          {"where the sample ends (its length dL): the uniform sample at the bulk porosity holding every grain "
                           "(the default), the mean free surface, or the top of the highest grain"});
  s.fluid = read_fluid(r);
  s.lattice = read_lattice(r, names);
  // TRT with halfway bounce-back: the steady state does not depend on tau at a fixed Lambda, so
  // tau is chosen for the reference solve's convergence (issue 14, validation/steady_study.py, the
  // paper scene at 8 nodes per d_min against its tau = 1 solve to a residual of 1e-10: steps until
  // every grain's force stays within 1e-4 of the mean grain force: tau 1 17 018, 0.9 13 666,
  // 0.8 10 780, 0.7 10 364, 0.6 20 776; the stop rule stops at 18 802 (tau 1) and 12 138 (0.8).
  // Below 0.7 a staggered mode (u_z alternating layer by layer) decays more slowly as nu falls).
  // The grains' forces move by < 3e-5 of the mean grain force, the total by < 1e-6 (0.8 against 1);
  // the flux by 3e-4 (the lattice density varies less: the drive scales with nu^2, quick_condition.cpp).
  // Schemes whose walls move with tau (SchemeInfo::tau_free_steady false) keep tau = 1.
  if (!r.has("lattice.tau") && names.is_tau_free(s.lattice.collision) && names.is_tau_free(s.lattice.solid_boundary))
    s.lattice.tau = kQuickTau;
  r.set_default("lattice.tau", s.lattice.tau,
                fmt::format("{:g} where the collision and the solid boundary give a tau-free steady state (TRT with "
                            "halfway bounce-back), else {:g}",
                            kQuickTau, LatticeSpec{}.tau));
  if (s.lattice.accuracy.nodes_packing > 0) s.nodes_per_d_min = s.lattice.accuracy.nodes_packing;
  const std::string nodes_default = fmt::format("{:g}, or lattice.accuracy's", QuickScene{}.nodes_per_d_min);
  s.nodes_per_d_min = r.number("lattice.nodes_per_d_min", s.nodes_per_d_min, "", Range::closed(2, 1000),
                               {"lattice nodes per diameter of the smallest grain", nodes_default});
  s.i_max = r.number("gradient.max", s.i_max, "", Range::positive(), {"the ramp's largest hydraulic gradient i"});
  s.i_steps = int(r.integer("gradient.steps", s.i_steps, Range::closed(3, 100000), {"gradients on the ramp, 0 to gradient.max"}));
  s.i_ref = r.number("gradient.reference", s.i_ref, "", Range::non_negative(),
                       {"gradient of the LBM solve that the ramp scales (0: automatic, small enough for Stokes flow)"});
  s.linearity = r.numbers("gradient.linearity", s.linearity, "x reference", Range::positive(),
                          {"extra LBM solves, as multiples of the reference gradient, that check the forces scale with it"});
  s.recompute_forces = r.boolean("gradient.recompute_forces", s.recompute_forces,
                                 {"solve the flow again at every gradient on the moved grains (slow) instead of scaling the reference"});
  s.flow.max_steps = r.integer("flow.max_steps", 100000, Range::closed(1, 1e12), {"LBM steps at most per flow solve"});
  // The reference solve stops when the extrapolated distance to the steady state (the change per
  // window times r/(1 - r), r its decay per window; lbm/steady.hpp) of the total force and of every
  // grain's force is below flow.tolerance, relative (a grain's against the mean grain force), and
  // of the flux below 10x that. Until issue 14 it was the change of the total force and flux in one
  // window below 1e-5, which left ~1e-6 of the total force but 2.5e-3 of the worst grain's force
  // (paper scene, 8 nodes per d_min, tau 1; validation/steady_study.py).
  s.flow.tolerance = r.number("flow.tolerance", 1e-4, "", Range::positive(),
                               {"steady state: the extrapolated distance to it of the total force and of every grain's "
                                "force, relative (of the flux: 10x this)"});
  s.flow.check_every = r.integer("flow.check_every", 0, Range::closed(0, 1e9), {"LBM steps between convergence checks (0: automatic)"});
  s.extrapolation = int(r.integer("flow.extrapolation", default_extrapolation(names.conserves_mass(s.lattice.solid_boundary)),
                                  Range::closed(0, 8),
                                  {"modes the steady solve extrapolates away every order + 2 windows (reduced rank "
                                   "extrapolation of the state, lbm/extrapolation.hpp; 0: off)", kExtrapolationDefault}));
  s.buffer_nodes = int(r.integer("flow.buffer_nodes", s.buffer_nodes, Range::closed(2, 1000),
                                    {"fluid layers between the sample and the pressure faces, below and above"}));
  s.motion_threshold = r.number("onset.motion_threshold", s.motion_threshold, "d_min", Range::positive(),
                                {"a grain has moved when displaced by more than this"});
  s.bulk_fraction = r.number("onset.bulk_fraction", s.bulk_fraction, "", Range{0.0, 1.0, true, true},
                             {"the sample moves when this fraction of its grains has moved"});
  s.ramp_relax_steps = r.integer("onset.max_relax_steps", s.ramp_relax_steps, Range::closed(1, 1e12),
                                 {"DEM steps at most of one relaxation on the ramp"});
  s.window_steps = r.integer("onset.window_steps", s.window_steps, Range::closed(1, 1e12),
                             {"DEM steps over which motion is judged at each gradient"});
  s.bisection_steps = int(r.integer("onset.bisection_steps", s.bisection_steps, Range::closed(0, 30),
                                    {"bisections of the first moving step of the ramp, for the motion detector"}));
  s.output = read_output(r, true);
  return s;
}

}  // namespace qs::scene
