#pragma once
// The flow scene's geometries (scene::Geometry, one type per geometry.type): for each, its lattice
// (grid, faces, solids), what the guards and the drive need to know of it (FlowGeometryTraits),
// and what it adds to result.json. Each type has its own overloads in flow_geometry.cpp;
// run_flow.cpp calls these three and never asks which type it holds.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/drivers.hpp"
#include "app/output_dir.hpp"
#include "core/units.hpp"
#include "geometry/grid.hpp"
#include "io/json_out.hpp"
#include "lbm/solver.hpp"
#include "lbm/steady.hpp"
#include "scene/flow_scene.hpp"

namespace qs::app {

// The lattice of a flow scene: grid, faces, the solids (spheres, or a pipe's wall) and the length
// the Reynolds number is read on.
struct FlowLattice {
  geometry::Grid grid;
  std::vector<geometry::Sphere> spheres;
  std::optional<geometry::Pipe> pipe;
  lbm::Face fx = lbm::Face::periodic, fy = lbm::Face::periodic, fz = lbm::Face::periodic;
  double char_length = 0;  // m
  int n_per_cell = 0;      // spheres per periodic cell (sphere arrays)
};

// What the pipeline needs to know of a geometry beyond its lattice.
struct FlowGeometryTraits {
  std::string resolution_key;  // the key that sets the resolution (named by the memory refusal)
  double resolution = 0;       // its value
  bool conduit = false;        // a channel, duct or pipe: the Mach guard's peak velocity of a conduit
  std::optional<double> grain_nodes;     // nodes per grain diameter (the resolution guard's), where there are grains
  std::optional<double> solid_fraction;  // the nominal one (sphere arrays); else 1 - the lattice's porosity
  // the dry run's steady-step estimate: the slowest mode's length across (lattice units) under a
  // body force, and the permeability of a conduit under pressure faces (else Kozeny-Carman's)
  double mode_length_lu = 0;
  std::optional<double> conduit_permeability_lu;
  std::optional<double> drive_length_lu;  // the length a periodic drive stands for (a pipe's geometry.length)
};

// The drive in lattice units: the gradient G (a force density or a pressure gradient) and the drop
// dp over the distance it acts on.
struct DriveLu {
  double G = 0, dp = 0;
};

// The steady solve, as the reports read it.
struct Solved {
  const lbm::FlowSolver& solver;
  const lbm::Topology& topo;
  const Units& units;
  const lbm::SteadyReport& rep;
  double t_solve;
  std::vector<lbm::ObjectForce> forces;
  lbm::Moments m;
};

FlowLattice flow_lattice(const scene::Geometry& g, bool pressure_driven, const scene::Reader& reader);
FlowGeometryTraits flow_geometry_traits(const scene::Geometry& g, const FlowLattice& L);
// What the geometry adds to result.json (and its tables: profile.csv, forces.csv).
void add_geometry(io::Json& j, std::vector<Table>& tables, OutputDir& out, const scene::Geometry& g, const FlowLattice& L,
                  const DriveLu& d, const Solved& s, double mu);

}  // namespace qs::app
