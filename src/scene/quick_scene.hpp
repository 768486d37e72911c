#pragma once
// kind = "quick_condition": a packing (deposited from [grains], or read from grains.file), the
// seepage flow through it, and the gradient ramp. Plain structs; the driver maps them onto the
// coupling's QuickSpec.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/common.hpp"
#include "scene/flow_scene.hpp"
#include "scene/packing_scene.hpp"

namespace qs::scene {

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
  // [gradient]
  double i_max = 1.5;             // gradient.max
  int i_steps = 31;               // gradient.steps
  double i_ref = 0;               // gradient.reference: the LBM solve that the ramp scales (0: automatic)
  std::vector<double> linearity{4, 16};  // gradient.linearity: extra LBM solves, multiples of the reference
  bool recompute_forces = false;  // gradient.recompute_forces
  // [flow]
  // flow.max_steps, flow.tolerance (the extrapolated distance to the steady state, relative),
  // flow.check_every, as coupling::quick_steady_options
  RunSpec flow{100000, 1e-4, 0, 3};
  int buffer_nodes = 3;           // flow.buffer_nodes
  int extrapolation = 3;          // flow.extrapolation: the order of the state extrapolation (0: off)
  // [onset]
  double motion_threshold = 0.1;  // onset.motion_threshold, fraction of d_min
  double bulk_fraction = 0.5;     // onset.bulk_fraction: the sample moves when this fraction of grains moved
  long long ramp_relax_steps = 200000;  // onset.max_relax_steps: cap of one relaxation on the ramp
  long long window_steps = 20000; // onset.window_steps
  int bisection_steps = 4;        // onset.bisection_steps
  OutputSpec output;              // [output]
};

// lattice.tau when the scene gives none, for TRT with halfway bounce-back (quick_scene.cpp).
inline constexpr double kQuickTau = 0.8;

QuickScene read_quick_scene(const Reader& r, const SchemeNames& names);

}  // namespace qs::scene
