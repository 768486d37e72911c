#pragma once
// kind = "quick_condition": a packing (deposited from [grains], or read from grains.file), the
// seepage flow through it, and the gradient ramp. Plain structs holding the one set of defaults;
// the pipeline (coupling::QuickSpec) takes the sections it reads as they are ([fluid], [gravity],
// [slices], [gradient], [onset]) and the others in dem's and lbm's types (app/run_quick.cpp).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/common.hpp"
#include "scene/flow_scene.hpp"
#include "scene/packing_scene.hpp"

namespace qs::scene {

// [gradient]: the ramp
struct GradientSpec {
  double max = 1.5;               // gradient.max
  int steps = 31;                 // gradient.steps: 0, max/(steps - 1), ..., max
  double reference = 0;           // gradient.reference: the LBM solve that the ramp scales (0: automatic)
  std::vector<double> linearity{4, 16};  // gradient.linearity: extra LBM solves, multiples of the reference
  bool recompute_forces = false;  // gradient.recompute_forces
};

// [onset]: when a grain, and the sample, count as moving
struct OnsetSpec {
  double motion_threshold = 0.1;       // onset.motion_threshold, fraction of d_min
  double bulk_fraction = 0.5;          // onset.bulk_fraction: the sample moves when this fraction of grains moved
  long long max_relax_steps = 200000;  // onset.max_relax_steps: cap of one relaxation on the ramp
  long long window_steps = 20000;      // onset.window_steps: averaging window once grains move
  int bisection_steps = 4;             // onset.bisection_steps: of the first moving step of the ramp
};

// [flow] regime: how the seepage forces follow the gradient (coupling/inertia.hpp)
struct RegimeSpec {
  std::string regime = "auto";  // flow.regime: "auto" | "stokes" | "inertial"
  // flow.inertial_gradients: the gradients of the inertial solves, fractions of the classical i_c
  std::vector<double> gradients{0.25, 0.5, 1.0, 1.5};
  double mach = 0.1;  // flow.inertial_mach: the peak lattice Mach number the inertial solves' tau is chosen for
};

// [flow]'s solve: flow.max_steps, flow.tolerance (the extrapolated distance to the steady state,
// relative), flow.check_every, flow.extrapolation (coupling::quick_steady_options applies them)
inline constexpr RunSpec kQuickFlow{100000, 1e-4, 0, 3};

struct QuickScene {
  std::string name;
  // grains: either generated and deposited, or a file used as it is
  std::optional<std::filesystem::path> grains_file;
  GrainsSpec grains;
  BoxSpec box;
  ContactSpec contact;
  RelaxSpec relax;
  GravitySpec gravity;
  SlicesSpec slices;
  // sample.top: where the sample ends, its length dL from the floor (coupling::SampleTop):
  // "bulk_equivalent" (the uniform sample at the bulk porosity holding every grain),
  // "mean_surface" (the mean height of the packing's free surface) or "highest_grain"
  std::string sample_top = "bulk_equivalent";
  FluidSpec fluid;
  LatticeSpec lattice;
  double nodes_per_d_min = 16;    // lattice.nodes_per_d_min
  GradientSpec gradient;
  RunSpec flow = kQuickFlow;
  int buffer_nodes = 3;           // flow.buffer_nodes
  RegimeSpec regime;
  OnsetSpec onset;
  OutputSpec output;              // [output]
};

// lattice.tau when the scene gives none, for TRT with halfway bounce-back (quick_scene.cpp).
inline constexpr double kQuickTau = 0.8;

QuickScene read_quick_scene(const Reader& r, const SchemeNames& names);

}  // namespace qs::scene
