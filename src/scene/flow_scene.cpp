#include "scene/flow_scene.hpp"

#include <cmath>
#include <fmt/format.h>

namespace qs::scene {

AccuracyPreset accuracy_preset(const std::string& name) {
  if (name == "fast") return {name, "halfway_bounce_back", 8, 8};
  if (name == "balanced") return {name, "bouzidi", 12, 16};
  if (name == "accurate") return {name, "bouzidi", 32, 32};
  return {};
}

LatticeSpec read_lattice(const Reader& r, const SchemeNames& names) {
  LatticeSpec l;
  if (r.has("lattice.accuracy")) {
    l.accuracy = accuracy_preset(r.choice("lattice.accuracy", {"fast", "balanced", "accurate"}));
    l.solid_boundary = l.accuracy.solid_boundary;
  }
  l.collision = r.choice("lattice.collision", names.collision, l.collision);
  l.tau = r.number("lattice.tau", l.tau, "", Range::above(0.5));
  l.magic = r.number("lattice.magic", l.magic, "", Range::positive());
  l.bulk_tau = r.number("lattice.bulk_tau", l.bulk_tau, "", Range::above(0.5));
  l.solid_boundary = r.choice("lattice.solid_boundary", names.solid_boundary, l.solid_boundary);
  l.pressure_boundary = r.choice("lattice.pressure_boundary", names.pressure_boundary, l.pressure_boundary);
  l.precision = r.choice("lattice.precision", {"double", "float"}, l.precision);
  return l;
}

FlowScene read_flow_scene(const Reader& r, const SchemeNames& names) {
  FlowScene s;
  s.name = read_name(r, "flow");
  s.fluid = read_fluid(r);
  s.lattice = read_lattice(r, names);
  s.run = read_run(r);
  auto& g = s.geometry;
  g.type = r.choice("geometry.type", {"channel", "duct", "sphere_array", "packing"});
  if (g.type == "channel") {
    g.width = r.number("geometry.width", "m", Range::positive());
    g.nodes_per_width = int(r.integer("geometry.nodes_per_width", Range::closed(2, 100000)));
    g.length = r.number("geometry.length", g.width, "m", Range::positive());
  } else if (g.type == "duct") {
    g.side = r.number("geometry.side", "m", Range::positive());
    g.nodes_per_side = int(r.integer("geometry.nodes_per_side", Range::closed(2, 100000)));
    g.length = r.number("geometry.length", g.side, "m", Range::positive());
  } else if (g.type == "sphere_array") {
    g.arrangement = r.choice("geometry.arrangement", {"sc", "bcc", "fcc"}, "sc");
    const double cmax = g.arrangement == "sc" ? M_PI / 6 : g.arrangement == "bcc" ? std::sqrt(3.0) * M_PI / 8
                                                                                   : std::sqrt(2.0) * M_PI / 6;
    g.solid_fraction = r.number("geometry.solid_fraction", "", Range{0.0, cmax, true, true});
    g.diameter = r.number("geometry.diameter", "m", Range::positive());
    g.nodes_per_diameter = s.lattice.accuracy.nodes > 0
                               ? r.number("geometry.nodes_per_diameter", s.lattice.accuracy.nodes, "", Range::closed(2, 10000))
                               : r.number("geometry.nodes_per_diameter", "", Range::closed(2, 10000));
    g.offset = r.vec3("geometry.offset", {0, 0, 0}, "lattice nodes");
  } else {
    g.file = r.path("geometry.file");
    const auto b = r.numbers("geometry.box", "m", Range::positive());
    if (b.size() != 3) r.fail("geometry.box", "expected [lx, ly, lz] in m, each > 0");
    g.box = {b[0], b[1], b[2]};
    g.nodes_per_d_min = s.lattice.accuracy.nodes_packing > 0
                            ? r.number("geometry.nodes_per_d_min", s.lattice.accuracy.nodes_packing, "", Range::closed(2, 10000))
                            : r.number("geometry.nodes_per_d_min", "", Range::closed(2, 10000));
  }
  s.drive.pressure_drop = r.optional_number("drive.pressure_drop", "Pa", Range::non_negative());
  s.drive.body_force = r.optional_number("drive.body_force", "N/m^3", Range::non_negative());
  if (s.drive.pressure_drop.has_value() == s.drive.body_force.has_value())
    r.fail("drive", "give exactly one of pressure_drop (Pa) or body_force (N/m^3)");
  return s;
}

}  // namespace qs::scene
