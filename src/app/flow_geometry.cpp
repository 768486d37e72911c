// One section per geometry type: its lattice, its traits, its report.
#include "app/flow_geometry.hpp"

#include <cmath>
#include <fmt/format.h>
#include <variant>

#include "core/error.hpp"
#include "coupling/flow_reference.hpp"
#include "io/spheres_csv.hpp"

namespace qs::app {
namespace {

using scene::ChannelGeometry;
using scene::DuctGeometry;
using scene::PackingGeometry;
using scene::PipeGeometry;
using scene::SphereArrayGeometry;

FlowGeometryTraits keyed(const char* resolution_key, double resolution) {
  FlowGeometryTraits t;
  t.resolution_key = resolution_key;
  t.resolution = resolution;
  return t;
}

// ---- channels and ducts: walls across x (and y), one periodic layer under a body force

FlowLattice conduit_lattice(double w, int n, double length, bool duct, bool pressure_driven) {
  FlowLattice L;
  L.grid.dx = w / n;
  L.grid.nx = n;
  L.grid.ny = duct ? n : 1;
  L.fx = lbm::Face::wall;
  if (duct) L.fy = lbm::Face::wall;
  if (pressure_driven) {
    L.fz = lbm::Face::pressure;
    L.grid.nz = std::max(3, int(std::lround(length / L.grid.dx)));
  } else {
    L.grid.nz = 1;
  }
  L.char_length = w;
  return L;
}

FlowLattice lattice_of(const ChannelGeometry& g, bool pressure_driven, const scene::Reader&) {
  return conduit_lattice(g.width, g.nodes, g.length, false, pressure_driven);
}
FlowLattice lattice_of(const DuctGeometry& g, bool pressure_driven, const scene::Reader&) {
  return conduit_lattice(g.side, g.nodes, g.length, true, pressure_driven);
}

FlowGeometryTraits traits_of(const ChannelGeometry& g, const FlowLattice& L) {
  FlowGeometryTraits t = keyed("geometry.nodes_per_width", double(g.nodes));
  t.conduit = true;
  t.mode_length_lu = L.grid.nx;
  t.conduit_permeability_lu = double(L.grid.nx) * L.grid.nx / 12;
  return t;
}
FlowGeometryTraits traits_of(const DuctGeometry& g, const FlowLattice& L) {
  FlowGeometryTraits t = keyed("geometry.nodes_per_side", double(g.nodes));
  t.conduit = true;
  t.mode_length_lu = L.grid.nx / std::sqrt(2.0);  // confined across x and y: decays twice as fast as a channel's
  t.conduit_permeability_lu = double(L.grid.nx) * L.grid.nx / 12;
  return t;
}

// The flow rate through the mid-layer and the mid-line profile against the closed forms (profile.csv).
void report_conduit(io::Json& j, std::vector<Table>& tables, OutputDir& out, double w, int nodes, bool duct,
                    const FlowLattice& L, const DriveLu& d, const Solved& s, double mu) {
  const auto& grid = L.grid;
  const auto& units = s.units;
  const int k = grid.nz / 2;
  std::vector<double> rho, u;
  s.solver.fields(rho, u);
  const double G_si = units.force_density_to_si(d.G);  // Pa/m, equal for both drives
  double q_lu = 0;
  for (int jj = 0; jj < grid.ny; ++jj)
    for (int i = 0; i < grid.nx; ++i) q_lu += u[3 * std::size_t(s.topo.node_at(i, jj, k)) + 2];
  const double Q = units.velocity_to_si(q_lu) * grid.dx * (duct ? grid.dx : 1.0);
  const double Qex = duct ? coupling::duct_flow_rate(G_si, mu, w) : coupling::channel_flow_rate(G_si, mu, w);
  j["flow_rate"] = Q;
  j["flow_rate_exact"] = Qex;
  j["flow_rate_error"] = (Q - Qex) / Qex;
  Table prof{"profile", {"x", "u", "u_exact"}, {}};
  double e2 = 0, n2 = 0;
  const int jmid = grid.ny / 2;
  for (int i = 0; i < grid.nx; ++i) {
    const double x = (i + 0.5) * grid.dx;
    const double uu = units.velocity_to_si(u[3 * std::size_t(s.topo.node_at(i, jmid, k)) + 2]);
    const double ue = duct ? coupling::duct_midline_velocity(G_si, mu, w, x) : coupling::channel_velocity(G_si, mu, w, x);
    prof.rows.push_back({x, uu, ue});
    e2 += (uu - ue) * (uu - ue);
    n2 += ue * ue;
  }
  j["profile_l2_error"] = std::sqrt(e2 / n2);
  out.write("profile.csv", [&](const std::filesystem::path& p) { write_csv(p, prof); });
  tables.push_back(std::move(prof));
  j["geometry"]["width"] = w;
  j["geometry"]["nodes"] = nodes;
}

void report(io::Json& j, std::vector<Table>& tables, OutputDir& out, const ChannelGeometry& g, const FlowLattice& L,
            const DriveLu& d, const Solved& s, double mu) {
  report_conduit(j, tables, out, g.width, g.nodes, false, L, d, s, mu);
}
void report(io::Json& j, std::vector<Table>& tables, OutputDir& out, const DuctGeometry& g, const FlowLattice& L,
            const DriveLu& d, const Solved& s, double mu) {
  report_conduit(j, tables, out, g.side, g.nodes, true, L, d, s, mu);
}

// ---- the pipe: one periodic layer, the wall a circle cutting the links at every distance

FlowLattice lattice_of(const PipeGeometry& g, bool, const scene::Reader&) {
  FlowLattice L;
  L.grid.dx = g.diameter / g.nodes_per_diameter;
  L.grid.nx = L.grid.ny = int(std::ceil(g.nodes_per_diameter)) + 2;  // at least one solid layer around
  L.grid.nz = 1;
  L.pipe = geometry::Pipe{{L.grid.dx * (L.grid.nx / 2.0 + g.offset[0]), L.grid.dx * (L.grid.ny / 2.0 + g.offset[1])},
                          g.diameter / 2};
  L.char_length = g.diameter;
  return L;
}

FlowGeometryTraits traits_of(const PipeGeometry& g, const FlowLattice& L) {
  FlowGeometryTraits t = keyed("geometry.nodes_per_diameter", g.nodes_per_diameter);
  t.conduit = true;
  t.mode_length_lu = L.grid.nx;
  t.drive_length_lu = g.length / L.grid.dx;  // the layer stands for geometry.length of pipe
  return t;
}

// The lattice flux through the one periodic layer against Hagen-Poiseuille.
void report(io::Json& j, std::vector<Table>&, OutputDir&, const PipeGeometry& g, const FlowLattice& L, const DriveLu& d,
            const Solved& s, double mu) {
  std::vector<double> rho, u;
  s.solver.fields(rho, u);
  double q_lu = 0;
  for (std::size_t n = 0; n < s.topo.size(); ++n) q_lu += u[3 * n + 2];
  const double G_si = s.units.force_density_to_si(d.G);
  const double Q = s.units.velocity_to_si(q_lu) * L.grid.dx * L.grid.dx;
  const double Qex = coupling::pipe_flow_rate(G_si, mu, g.diameter / 2);
  j["flow_rate"] = Q;
  j["flow_rate_exact"] = Qex;
  j["flow_rate_error"] = (Q - Qex) / Qex;
  j["geometry"]["diameter"] = g.diameter;
  j["geometry"]["nodes_per_diameter"] = g.nodes_per_diameter;
  j["geometry"]["offset"] = g.offset;
}

// ---- the sphere array: one periodic cell

FlowLattice lattice_of(const SphereArrayGeometry& g, bool, const scene::Reader&) {
  FlowLattice L;
  L.n_per_cell = geometry::spheres_per_cell(g.arrangement);
  const double cell = g.diameter * std::cbrt(L.n_per_cell * M_PI / (6 * g.solid_fraction));
  const int n = std::max(3, int(std::lround(g.nodes_per_diameter * cell / g.diameter)));
  L.grid.dx = cell / n;
  L.grid.nx = L.grid.ny = L.grid.nz = n;
  const Vec3 off = L.grid.dx * Vec3(g.offset[0], g.offset[1], g.offset[2]);
  for (const auto& c : geometry::array_centres(g.arrangement, cell, off)) L.spheres.push_back({c, g.diameter / 2});
  L.char_length = g.diameter;
  return L;
}

FlowGeometryTraits traits_of(const SphereArrayGeometry& g, const FlowLattice& L) {
  FlowGeometryTraits t = keyed("lattice.nodes_per_d_min", g.nodes_per_diameter);
  t.grain_nodes = g.diameter / L.grid.dx;
  t.solid_fraction = g.solid_fraction;
  t.mode_length_lu = L.grid.nx;
  return t;
}

// The whole force per sphere of the pressure-driven problem: momentum exchange (G V_fluid in
// total) plus the mean-pressure part G V_solid, i.e. G V_cell / n at steady state.
void report(io::Json& j, std::vector<Table>&, OutputDir&, const SphereArrayGeometry& g, const FlowLattice& L,
            const DriveLu& d, const Solved& s, double mu) {
  const double cells = double(s.topo.cells());
  double Fs = 0;
  for (std::size_t i = 0; i < L.spheres.size(); ++i) Fs += s.forces[i].force[2];
  const double v_solid = cells - double(s.topo.size());
  const double F_sphere = s.units.force_to_si((Fs + d.G * v_solid) / double(L.n_per_cell));
  const double U = s.units.velocity_to_si(s.m.velocity_sum[2] / cells);
  j["drag_K"] = coupling::drag_coefficient_K(F_sphere, mu, g.diameter / 2, U);
  j["force_per_sphere"] = F_sphere;
  j["geometry"]["arrangement"] = g.arrangement;
  j["geometry"]["solid_fraction"] = g.solid_fraction;
  j["geometry"]["diameter"] = g.diameter;
  j["geometry"]["nodes_per_diameter"] = g.diameter / L.grid.dx;
  j["geometry"]["cell_nodes"] = L.grid.nx;
  j["geometry"]["lattice_solid_fraction"] = 1 - double(s.topo.size()) / cells;
  j["geometry"]["offset"] = g.offset;
}

// ---- a packing from a file: x and y periodic, z periodic or between pressure faces

FlowLattice lattice_of(const PackingGeometry& g, bool pressure_driven, const scene::Reader& reader) {
  FlowLattice L;
  const auto rows = io::read_spheres_csv(g.file);
  double dmin = 1e300, dsum = 0;
  for (const auto& r : rows) {
    dmin = std::min(dmin, r.d);
    dsum += r.d;
  }
  const auto& b = g.box;
  auto& grid = L.grid;
  grid.nx = std::max(1, int(std::lround(b[0] * g.nodes_per_d_min / dmin)));
  grid.dx = b[0] / grid.nx;
  grid.ny = std::max(1, int(std::lround(b[1] / grid.dx)));
  grid.nz = std::max(3, int(std::lround(b[2] / grid.dx)));
  if (std::abs(grid.ny * grid.dx - b[1]) > 1e-6 * b[1])
    reader.fail("geometry.box", fmt::format("ly = {:g} m is not a whole number of lattice spacings dx = lx/nx = {:g} m", b[1], grid.dx));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const bool z_out = !pressure_driven ? (r.z < 0 || r.z > b[2]) : (r.z - r.d / 2 < 0 || r.z + r.d / 2 > b[2]);
    if (r.x < 0 || r.x > b[0] || r.y < 0 || r.y > b[1] || z_out)
      throw InputError(fmt::format("{}:{}: sphere at ({:g}, {:g}, {:g}) m, d = {:g} m lies outside the box "
                                   "[0, {:g}] x [0, {:g}] x [0, {:g}] (geometry.box; with a pressure drop z is not periodic)",
                                   g.file.string(), i + 2, r.x, r.y, r.z, r.d, b[0], b[1], b[2]));
    L.spheres.push_back({Vec3(r.x, r.y, r.z), r.d / 2});
  }
  if (pressure_driven) L.fz = lbm::Face::pressure;
  L.char_length = dsum / double(rows.size());
  return L;
}

FlowGeometryTraits traits_of(const PackingGeometry& g, const FlowLattice& L) {
  FlowGeometryTraits t = keyed("lattice.nodes_per_d_min", g.nodes_per_d_min);
  t.grain_nodes = g.nodes_per_d_min;
  t.mode_length_lu = L.char_length / L.grid.dx;
  return t;
}

// The force on every grain (forces.csv).
void report(io::Json& j, std::vector<Table>& tables, OutputDir& out, const PackingGeometry& g, const FlowLattice& L,
            const DriveLu&, const Solved& s, double) {
  Table fc{"forces", {"id", "d", "x", "y", "z", "fx", "fy", "fz"}, {}};
  for (std::size_t i = 0; i < L.spheres.size(); ++i) {
    const auto& sp = L.spheres[i];
    const auto& f = s.forces[i].force;
    fc.rows.push_back({double(i), 2 * sp.radius, sp.centre[0], sp.centre[1], sp.centre[2], s.units.force_to_si(f[0]),
                       s.units.force_to_si(f[1]), s.units.force_to_si(f[2])});
  }
  out.write("forces.csv", [&](const std::filesystem::path& p) { write_csv(p, fc); });
  tables.push_back(std::move(fc));
  j["geometry"]["file"] = g.file.string();
  j["geometry"]["spheres"] = L.spheres.size();
  j["geometry"]["nodes_per_d_min"] = g.nodes_per_d_min;
  j["geometry"]["box"] = g.box;
}

}  // namespace

FlowLattice flow_lattice(const scene::Geometry& g, bool pressure_driven, const scene::Reader& reader) {
  return std::visit([&](const auto& x) { return lattice_of(x, pressure_driven, reader); }, g);
}

FlowGeometryTraits flow_geometry_traits(const scene::Geometry& g, const FlowLattice& L) {
  return std::visit([&](const auto& x) { return traits_of(x, L); }, g);
}

void add_geometry(io::Json& j, std::vector<Table>& tables, OutputDir& out, const scene::Geometry& g, const FlowLattice& L,
                  const DriveLu& d, const Solved& s, double mu) {
  std::visit([&](const auto& x) { report(j, tables, out, x, L, d, s, mu); }, g);
}

}  // namespace qs::app
