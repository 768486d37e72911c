#include "scene/flow_scene.hpp"

#include <cmath>
#include <fmt/format.h>
#include <utility>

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
    std::string presets;
    for (const char* p : {"fast", "balanced", "accurate"}) {
      const auto a = accuracy_preset(p);
      presets += fmt::format("{}{}: {}, {:g} ({:g} on packings)", presets.empty() ? "" : "; ", p, a.solid_boundary,
                             a.nodes, a.nodes_packing);
    }
    const std::string meaning = fmt::format(
        "a preset of lattice.solid_boundary and lattice.nodes_per_d_min from the measured trade-off ({})", presets);
    l.accuracy = accuracy_preset(r.choice("lattice.accuracy", {"fast", "balanced", "accurate"}, Doc{meaning, "none"}));
    l.solid_boundary = l.accuracy.solid_boundary;
  }
  l.collision = r.choice("lattice.collision", names.collision, l.collision,
                         {"collision operator (`quicksand schemes` lists each with its order and caveats)"});
  l.tau = r.number("lattice.tau", l.tau, "", Range::above(0.5),
                   {"relaxation time in lattice units: sets dt = (tau - 1/2) dx^2 / (3 nu)"});
  l.magic = r.number("lattice.magic", l.magic, "", Range::positive(),
                     {"TRT magic parameter Lambda (3/16 puts a halfway wall exactly halfway)"});
  l.bulk_tau = r.number("lattice.bulk_tau", l.bulk_tau, "", Range::above(0.5),
                        {"relaxation time of the bulk (energy) moments, for the MRT operators"});
  l.solid_boundary = r.choice("lattice.solid_boundary", names.solid_boundary, l.solid_boundary,
                              {"scheme at the grains' surfaces", "halfway_bounce_back, or lattice.accuracy's"});
  l.pressure_boundary = r.choice("lattice.pressure_boundary", names.pressure_boundary, l.pressure_boundary,
                                 {"scheme at the inlet and outlet faces of a pressure drive"});
  l.precision = r.choice("lattice.precision", {"double", "float"}, l.precision,
                         {"floating point type of the populations (float halves the memory)"});
  return l;
}

namespace {

// The resolution of the grains, in every kind under one name (the old names still read, with a warning).
double read_grain_nodes(const Reader& r, const char* old_key, double preset) {
  const Doc doc{"lattice nodes per diameter of the smallest grain (of the spheres in an array)", "required, or lattice.accuracy's"};
  r.alias(old_key, "lattice.nodes_per_d_min");
  return preset > 0 ? r.number("lattice.nodes_per_d_min", preset, "", Range::closed(2, 10000), doc)
                    : r.number("lattice.nodes_per_d_min", "", Range::closed(2, 10000), doc);
}

double read_length(const Reader& r, double fallback) {
  return r.number("geometry.length", fallback, "m", Range::positive(),
                  {"length along z (pressure drive only; a body force runs one periodic layer)", "the width or side"});
}

void read_geometry(const Reader& r, const LatticeSpec&, ChannelGeometry& g) {
  g.width = r.number("geometry.width", "m", Range::positive(), {"gap between the plates (along x)"});
  g.nodes = int(r.integer("geometry.nodes_per_width", Range::closed(2, 100000), {"lattice nodes across the gap"}));
  g.length = read_length(r, g.width);
}

void read_geometry(const Reader& r, const LatticeSpec&, DuctGeometry& g) {
  g.side = r.number("geometry.side", "m", Range::positive(), {"side of the square section (x and y)"});
  g.nodes = int(r.integer("geometry.nodes_per_side", Range::closed(2, 100000), {"lattice nodes across a side"}));
  g.length = read_length(r, g.side);
}

// A curved wall with an exact answer (Hagen-Poiseuille): every wall distance q in (0, 1] occurs,
// which a plane wall midway between nodes never tests.
void read_geometry(const Reader& r, const LatticeSpec&, PipeGeometry& g) {
  g.diameter = r.number("geometry.diameter", "m", Range::positive(), {"inner diameter of the pipe"});
  g.nodes_per_diameter = r.number("geometry.nodes_per_diameter", "", Range::closed(4, 100000),
                                  {"lattice spacings across the pipe's diameter (fractional: the wall cuts links "
                                   "at other distances)"});
  g.offset = r.vec3("geometry.offset", {0, 0, 0}, "lattice nodes", {"shift of the pipe's axis against the lattice (x, y; z is ignored)"});
  g.length = r.number("geometry.length", g.diameter, "m", Range::positive(),
                      {"length over which drive.pressure_drop acts (the pipe runs one periodic layer: the drop "
                       "is applied as the equivalent body force)", "the diameter"});
}

void read_geometry(const Reader& r, const LatticeSpec& lattice, SphereArrayGeometry& g) {
  g.arrangement = r.choice("geometry.arrangement", {"sc", "bcc", "fcc"}, "sc",
                           {"the array's unit cell: simple, body-centred or face-centred cubic"});
  // the solid fraction at which the spheres touch
  const double cmax = g.arrangement == "sc" ? M_PI / 6 : g.arrangement == "bcc" ? std::sqrt(3.0) * M_PI / 8 : std::sqrt(2.0) * M_PI / 6;
  g.solid_fraction = r.number("geometry.solid_fraction", "", Range{0.0, cmax, true, true},
                              {"volume fraction of the spheres (below touching: pi/6 sc, sqrt(3) pi/8 bcc, sqrt(2) pi/6 fcc)"});
  g.diameter = r.number("geometry.diameter", "m", Range::positive(), {"diameter of the spheres (of a pipe: its bore)"});
  g.nodes_per_diameter = read_grain_nodes(r, "geometry.nodes_per_diameter", lattice.accuracy.nodes);
  g.offset = r.vec3("geometry.offset", {0, 0, 0}, "lattice nodes",
                    {"shift of the spheres (a pipe's axis) against the lattice (tests how the result depends on "
                     "where the walls cut)"});
}

void read_geometry(const Reader& r, const LatticeSpec& lattice, PackingGeometry& g) {
  g.file = r.path("geometry.file", {"spheres CSV (x,y,z,d in m, a header line), e.g. a packing run's spheres.csv"});
  const auto b = r.numbers("geometry.box", "m", Range::positive(),
                           {"the box [lx, ly, lz]; x and y periodic, z the drive (with a pressure drop, fluid layers above and below)"});
  if (b.size() != 3) r.fail("geometry.box", "expected [lx, ly, lz] in m, each > 0");
  g.box = {b[0], b[1], b[2]};
  g.nodes_per_d_min = read_grain_nodes(r, "geometry.nodes_per_d_min", lattice.accuracy.nodes_packing);
}

// geometry.type, one choice per alternative of Geometry (its kType), and that type's keys.
template <std::size_t... I>
Geometry read_geometry(const Reader& r, const LatticeSpec& lattice, std::index_sequence<I...>) {
  const std::vector<std::string> types{std::variant_alternative_t<I, Geometry>::kType...};
  const std::string type = r.choice("geometry.type", types,
                                    Doc{"what the fluid flows through: plates, a square duct, a circular pipe, a periodic "
                                        "array of spheres, a packing file"});
  Geometry g;
  ((type == types[I] ? (g.template emplace<I>(), read_geometry(r, lattice, std::get<I>(g)), 0) : 0), ...);
  return g;
}

}  // namespace

FlowScene read_flow_scene(const Reader& r, const SchemeNames& names) {
  FlowScene s;
  s.name = read_name(r, "flow");
  s.fluid = read_fluid(r);
  s.lattice = read_lattice(r, names);
  s.run = read_run(r, default_extrapolation(names.conserves_mass(s.lattice.solid_boundary)));
  s.output = read_output(r, false);
  s.geometry = read_geometry(r, s.lattice, std::make_index_sequence<std::variant_size_v<Geometry>>{});
  s.drive.pressure_drop = r.optional_number("drive.pressure_drop", "Pa", Range::non_negative(),
                                            {"pressure difference across the domain along z (give this or drive.body_force)"});
  s.drive.body_force = r.optional_number("drive.body_force", "N/m^3", Range::non_negative(),
                                         {"body force density along z, in a periodic domain (give this or drive.pressure_drop)"});
  if (s.drive.pressure_drop.has_value() == s.drive.body_force.has_value())
    r.fail("drive", "give exactly one of pressure_drop (Pa) or body_force (N/m^3)");
  return s;
}

}  // namespace qs::scene
