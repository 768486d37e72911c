#pragma once
// The fluid-node store: only fluid nodes exist. For every node n and direction q, nbr[q*S + n]
// (S = stride(), size() rounded up to kStrideAlign) is the node the population q is pulled from
// (the node at x - c_q), or a negative code:
//   kOpen        : x - c_q lies beyond a pressure face; the pressure scheme supplies it;
//   -(link + 1)  : x - c_q is solid (an object or a wall); links[link] describes it.
// Nodes are ordered bulk first, then the z-min pressure layer, then the z-max layer, so that the
// sweep dispatches the pressure scheme once per range, not once per cell. Links are stored in node
// order; link_begin()[n] .. link_begin()[n + 1] are node n's.
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace qs::lbm {

enum class Face { periodic, wall, pressure };

struct DomainSpec {
  int nx = 0, ny = 0, nz = 0;
  Face x = Face::periodic, y = Face::periodic, z = Face::periodic;  // pressure only on z
  // Per cell (i + nx*(j + ny*k)): -1 fluid, >= 0 the id of the solid object occupying it.
  std::vector<int32_t> solid;
  int n_objects = 0;
  // Optional: the fraction q in (0, 1] of the link from fluid cell (i,j,k) along `dir` (pointing
  // into the solid) at which the surface of `object` lies. Absent: 1/2 (halfway).
  std::function<double(int i, int j, int k, const int dir[3], int object)> wall_distance;
};

struct Link {
  int32_t node;    // fluid node receiving the bounced population
  int32_t q;       // direction of the incoming population at that node (the solid is at x - c_q)
  int32_t object;  // object id; walls are n_objects + {0: x-, 1: x+, 2: y-, 3: y+, 4: z-, 5: z+}
  float qw;        // wall distance fraction along -c_q
};

class Topology {
 public:
  static constexpr int32_t kOpen = std::numeric_limits<int32_t>::min();
  // The per-direction arrays (nbr here, the populations in the solver) start every direction at
  // a multiple of this many nodes, so that a 64-byte block of nodes never straddles two rows.
  static constexpr std::size_t kStrideAlign = 16;

  explicit Topology(const DomainSpec& spec);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  std::size_t cells() const { return std::size_t(nx_) * ny_ * nz_; }
  std::size_t size() const { return coords_.size(); }  // fluid nodes
  std::size_t stride() const { return stride_; }        // row length of nbr (and of the populations)
  std::size_t bulk_end() const { return bulk_end_; }
  std::size_t zmin_end() const { return zmin_end_; }   // [bulk_end, zmin_end) is the z-min layer
  int n_objects() const { return n_objects_; }         // spheres (walls come after)
  int n_objects_with_walls() const { return n_objects_ + 6; }
  Face face(int axis) const { return faces_[axis]; }

  const int32_t* nbr() const { return nbr_.data(); }
  const std::vector<Link>& links() const { return links_; }
  const int32_t* link_begin() const { return link_begin_.data(); }  // size() + 1 entries

  // The pull plan of the simd sweep: nodes in groups of kGroup (group g: nodes kGroup g + l,
  // l < kGroup; only whole groups, g < size() / kGroup). For direction q >= 1 the pair
  // p = (Q - 1) g + q - 1 has two words, code = group_plan()[2 p] and aux = group_plan()[2 p + 1]:
  //   aux bits 0-7  : link lanes (x - c_q solid, or beyond a pressure face): their population is
  //                   the halfway bounce-back source, population opp(q) of the node itself;
  //   aux bits 8-15 : lanes of a second run (below);
  //   aux bits 16-31: the second run's offset d (int16);
  //   code >= 0     : lane l pulls population q of node code + l, or of code + d + l in a
  //                   second-run lane (the sources are one or two runs of consecutive nodes);
  //   code <  0     : lane l pulls population q of node group_pool()[kGroup (-code - 1) + l].
  // Lanes that are links pull from some node in [-kGroup, size() + kGroup) and are overwritten:
  // the population arrays need kGroup slots of slack on both sides of a row.
  // Direction 0 pulls the group's own nodes.
  static constexpr std::size_t kGroup = 8;
  const int32_t* group_plan() const { return group_plan_.data(); }
  const int32_t* group_pool() const { return group_pool_.data(); }
  const std::array<int32_t, 3>& coord(std::size_t n) const { return coords_[n]; }
  // Fluid node index of cell (i,j,k), or -1 when solid.
  int32_t node_at(int i, int j, int k) const { return cell_node_[i + std::size_t(nx_) * (j + std::size_t(ny_) * k)]; }
  std::size_t memory_bytes() const;

 private:
  int nx_, ny_, nz_, n_objects_;
  std::array<Face, 3> faces_;
  std::size_t bulk_end_ = 0, zmin_end_ = 0, stride_ = 0;
  std::vector<std::array<int32_t, 3>> coords_;
  std::vector<int32_t> cell_node_;
  std::vector<int32_t> nbr_;
  std::vector<Link> links_;
  std::vector<int32_t> link_begin_;
  std::vector<int32_t> group_plan_, group_pool_;
};

// The bytes a solver over this lattice holds, before it exists (a memory guard): the domain's solid
// map and the Topology's per-cell index (4 + 4 bytes a cell), per fluid node the pull index, its
// coordinates, link offsets and pull plan, and the two population lattices and force mask in
// real_bytes precision, and the links. The pull plan's pool of gathered sources is left out
// (at most 72 bytes a node, a few where the sources run in rows); tests/unit/lbm/test_memory.cpp.
// Links a solid surface of this area (in dx^2) cuts, on average over its orientations: a plane of
// normal n is crossed by the D3Q19 directions with c.n > 0, sum c.n per dx^2, whose mean over n is
// sum |c_q| / 4 = (6 + 12 sqrt 2) / 4 = 5.74.
constexpr double kLinksPerArea = (6 + 12 * 1.4142135623730951) / 4;
std::size_t estimate_solver_bytes(std::size_t cells, std::size_t fluid_nodes, std::size_t links, std::size_t real_bytes);

}  // namespace qs::lbm
