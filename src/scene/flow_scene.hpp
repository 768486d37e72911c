#pragma once
// kind = "flow": a fixed geometry, a drive, a lattice; steady Stokes/Navier-Stokes flow.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "scene/common.hpp"

namespace qs::scene {

// [lattice] accuracy = "fast" | "balanced" | "accurate": defaults for the solid boundary and the
// resolution, from the measured trade-off (validation/tradeoff.py; the figures are in
// docs/measurement-log.md, "Accuracy presets"); every key can still be set on its own and wins.
// Two resolutions, because a deposited packing's pore throats converge more slowly than a sphere
// array's drag: `nodes` per diameter for sphere arrays, `nodes_packing` per d_min for packings and
// the quick condition.
struct AccuracyPreset {
  std::string name = "";  // empty: no preset
  std::string solid_boundary = "halfway_bounce_back";
  double nodes = 0;       // 0: the scene must give its resolution key (sphere arrays)
  double nodes_packing = 0;  // the same for packings and the quick condition
};
AccuracyPreset accuracy_preset(const std::string& name);

struct LatticeSpec {
  AccuracyPreset accuracy;
  std::string collision = "trt";
  double tau = 1.0;
  double magic = 3.0 / 16.0;
  double bulk_tau = 1.0;
  std::string solid_boundary = "halfway_bounce_back";
  std::string pressure_boundary = "zou_he";
  std::string precision = "double";
};
// Reads [lattice] collision/tau/magic/solid_boundary/pressure_boundary/precision.
LatticeSpec read_lattice(const Reader& r, const SchemeNames& names);

// [geometry]: one type per geometry.type, each with its own keys; the flow driver gives each its
// lattice and what it reports (app/flow_geometry.hpp).
struct ChannelGeometry {  // plates at x = 0 and x = width, periodic along y
  static constexpr const char* kType = "channel";
  double width = 0;  // m
  int nodes = 0;     // geometry.nodes_per_width
  double length = 0;  // along z (pressure-driven only), m; default the width
};
struct DuctGeometry {  // a square section, walls at x and y = 0 and side
  static constexpr const char* kType = "duct";
  double side = 0;   // m
  int nodes = 0;     // geometry.nodes_per_side
  double length = 0;  // along z (pressure-driven only), m; default the side
};
struct PipeGeometry {  // a circular pipe along z, one periodic layer
  static constexpr const char* kType = "pipe";
  double diameter = 0;  // m
  double nodes_per_diameter = 0;  // may be fractional: where the wall cuts the links
  std::array<double, 3> offset{0, 0, 0};  // of the axis, lattice nodes
  double length = 0;  // over which drive.pressure_drop acts, m; default the diameter
};
struct SphereArrayGeometry {  // one periodic cell of an sc, bcc or fcc array
  static constexpr const char* kType = "sphere_array";
  std::string arrangement = "sc";
  double solid_fraction = 0;
  double diameter = 0;  // m
  double nodes_per_diameter = 0;  // lattice.nodes_per_d_min
  std::array<double, 3> offset{0, 0, 0};  // lattice nodes
};
struct PackingGeometry {  // spheres from a file in a box, x and y periodic
  static constexpr const char* kType = "packing";
  std::filesystem::path file;
  std::array<double, 3> box{0, 0, 0};  // m
  double nodes_per_d_min = 0;
};
using Geometry = std::variant<ChannelGeometry, DuctGeometry, PipeGeometry, SphereArrayGeometry, PackingGeometry>;
// geometry.type of a geometry (its kType)
inline std::string geometry_type(const Geometry& g) {
  return std::visit([](const auto& x) { return std::string(x.kType); }, g);
}

struct DriveSpec {
  std::optional<double> pressure_drop;  // Pa across the domain along z
  std::optional<double> body_force;     // N/m^3 along z
};

struct FlowScene {
  std::string name;
  FluidSpec fluid;
  LatticeSpec lattice;
  Geometry geometry;
  DriveSpec drive;
  RunSpec run;
  OutputSpec output;
};

FlowScene read_flow_scene(const Reader& r, const SchemeNames& names);

}  // namespace qs::scene
