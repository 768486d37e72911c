#include "scene/quick_scene.hpp"

#include <fmt/format.h>

namespace qs::scene {

namespace {

// The grains: a packing file used as it is (its density and the periodic box given beside it), or
// a grading to deposit.
void read_sample_grains(const Reader& r, QuickScene& s) {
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
}

// The lattice. TRT with halfway bounce-back has a steady state that does not depend on tau at a
// fixed Lambda, so tau is chosen for the reference solve's convergence (kQuickTau; the study is
// in docs/measurement-log.md, "The quick condition's tau"); schemes whose walls move with tau
// (SchemeInfo::tau_free_steady false) keep tau = 1.
void read_quick_lattice(const Reader& r, const SchemeNames& names, QuickScene& s) {
  s.lattice = read_lattice(r, names);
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
}

void read_gradient(const Reader& r, QuickScene& s) {
  s.gradient.max = r.number("gradient.max", s.gradient.max, "", Range::positive(), {"the ramp's largest hydraulic gradient i"});
  s.gradient.steps = int(r.integer("gradient.steps", s.gradient.steps, Range::closed(3, 100000), {"gradients on the ramp, 0 to gradient.max"}));
  s.gradient.reference = r.number("gradient.reference", s.gradient.reference, "", Range::non_negative(),
                       {"gradient of the LBM solve that the ramp scales (0: automatic, small enough for Stokes flow)"});
  s.gradient.linearity = r.numbers("gradient.linearity", s.gradient.linearity, "x reference", Range::positive(),
                          {"extra LBM solves, as multiples of the reference gradient, that check the forces scale with it"});
  s.gradient.recompute_forces = r.boolean("gradient.recompute_forces", s.gradient.recompute_forces,
                                 {"solve the flow again at every gradient on the moved grains (slow) instead of scaling the reference"});
}

// The flow solves. The reference stops when the extrapolated distance to the steady state (the
// change per window times r/(1 - r), r its decay per window; lbm/steady.hpp) of the total force
// and of every grain's force is below flow.tolerance, relative (a grain's against the mean grain
// force), and of the flux below 10x that: a change in one window alone says little of the worst
// grain's distance when the decay is slow.
void read_flow_solve(const Reader& r, const SchemeNames& names, QuickScene& s) {
  s.flow.max_steps = r.integer("flow.max_steps", s.flow.max_steps, Range::closed(1, 1e12), {"LBM steps at most per flow solve"});
  s.flow.tolerance = r.number("flow.tolerance", s.flow.tolerance, "", Range::positive(),
                               {"steady state: the extrapolated distance to it of the total force and of every grain's "
                                "force, relative (of the flux: 10x this)"});
  s.flow.check_every = r.integer("flow.check_every", s.flow.check_every, Range::closed(0, 1e9),
                                 {"LBM steps between convergence checks (0: automatic)"});
  s.flow.extrapolation = int(r.integer("flow.extrapolation", default_extrapolation(names.conserves_mass(s.lattice.solid_boundary)),
                                  Range::closed(0, 8),
                                  {"modes the steady solve extrapolates away every order + 2 windows (reduced rank "
                                   "extrapolation of the state, lbm/extrapolation.hpp; 0: off)", kExtrapolationDefault}));
  s.buffer_nodes = int(r.integer("flow.buffer_nodes", s.buffer_nodes, Range::closed(2, 1000),
                                    {"fluid layers between the sample and the pressure faces, below and above"}));
  auto& g = s.regime;
  g.regime = r.choice("flow.regime", {"auto", "stokes", "inertial"}, g.regime,
                      {"stokes: one solve at a small gradient, scaled (exact in creeping flow); inertial: solves at "
                       "flow.inertial_gradients as well, each grain's force interpolated between them; auto: inertial "
                       "where the Reynolds number at the classical i_c makes the linear model's error exceed its threshold"});
  if (g.regime != "stokes") {
    g.gradients = r.numbers("flow.inertial_gradients", g.gradients, "x classical i_c", Range::positive(),
                            {"gradients of the inertial solves, as fractions of the classical critical gradient (increasing)"});
    for (std::size_t k = 1; k < g.gradients.size(); ++k)
      if (!(g.gradients[k] > g.gradients[k - 1])) r.fail("flow.inertial_gradients", "must increase");
    g.mach = r.number("flow.inertial_mach", g.mach, "", Range{0.0, 0.3, true, false},
                      {"peak lattice Mach number the inertial solves are set up for (their tau follows from it)"});
  } else {
    for (const char* key : {"flow.inertial_gradients", "flow.inertial_mach"})
      if (r.has(key)) r.fail(key, "is used only with flow.regime = \"inertial\" or \"auto\" (this scene's is \"stokes\")");
  }
}

void read_onset(const Reader& r, QuickScene& s) {
  s.onset.motion_threshold = r.number("onset.motion_threshold", s.onset.motion_threshold, "d_min", Range::positive(),
                                {"a grain has moved when displaced by more than this"});
  s.onset.bulk_fraction = r.number("onset.bulk_fraction", s.onset.bulk_fraction, "", Range{0.0, 1.0, true, true},
                             {"the sample moves when this fraction of its grains has moved"});
  s.onset.max_relax_steps = r.integer("onset.max_relax_steps", s.onset.max_relax_steps, Range::closed(1, 1e12),
                                 {"DEM steps at most of one relaxation on the ramp"});
  s.onset.window_steps = r.integer("onset.window_steps", s.onset.window_steps, Range::closed(1, 1e12),
                             {"DEM steps over which motion is judged at each gradient"});
  s.onset.bisection_steps = int(r.integer("onset.bisection_steps", s.onset.bisection_steps, Range::closed(0, 30),
                                    {"bisections of the first moving step of the ramp, for the motion detector"}));
}

}  // namespace

QuickScene read_quick_scene(const Reader& r, const SchemeNames& names) {
  QuickScene s;
  s.name = read_name(r, "quick_condition");
  read_sample_grains(r, s);
  s.contact = read_contact(r, names);
  s.relax = read_relax(r);
  s.gravity = read_gravity(r);
  if (!(s.gravity.g > 0)) r.fail("gravity.g", "must be > 0: the quick condition is a balance against weight");
  s.slices = read_slices(r);
  s.sample_top = r.choice("sample.top", {"bulk_equivalent", "mean_surface", "highest_grain"}, s.sample_top,
                          {"where the sample ends (its length dL): the uniform sample at the bulk porosity holding every grain "
                           "(the default), the mean free surface, or the top of the highest grain"});
  s.fluid = read_fluid(r);
  read_quick_lattice(r, names, s);
  read_gradient(r, s);
  read_flow_solve(r, names, s);
  read_onset(r, s);
  s.output = read_output(r, true);
  return s;
}

}  // namespace qs::scene
