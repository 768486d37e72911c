#include "lbm/topology.hpp"

#include <stdexcept>

#include "lbm/d3q19.hpp"

namespace qs::lbm {

Topology::Topology(const DomainSpec& s)
    : nx_(s.nx), ny_(s.ny), nz_(s.nz), n_objects_(s.n_objects), faces_{s.x, s.y, s.z} {
  using namespace d3q19;
  if (nx_ < 1 || ny_ < 1 || nz_ < 1) throw std::invalid_argument("Topology: empty domain");
  if (s.x == Face::pressure || s.y == Face::pressure)
    throw std::invalid_argument("Topology: pressure faces are supported on z only");
  if (s.z == Face::pressure && nz_ < 3) throw std::invalid_argument("Topology: pressure faces need nz >= 3");
  const std::size_t ncell = cells();
  if (!s.solid.empty() && s.solid.size() != ncell) throw std::invalid_argument("Topology: solid map size");
  auto solid_at = [&](int i, int j, int k) { return s.solid.empty() ? -1 : s.solid[i + std::size_t(nx_) * (j + std::size_t(ny_) * k)]; };

  // Order: bulk, then z-min layer, then z-max layer (the last two only with pressure faces).
  const bool pz = s.z == Face::pressure;
  cell_node_.assign(ncell, -1);
  auto layer = [&](int k) { return !pz ? 0 : (k == 0 ? 1 : (k == nz_ - 1 ? 2 : 0)); };
  for (int pass = 0; pass < 3; ++pass) {
    for (int k = 0; k < nz_; ++k)
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
          if (layer(k) != pass || solid_at(i, j, k) >= 0) continue;
          cell_node_[i + std::size_t(nx_) * (j + std::size_t(ny_) * k)] = int32_t(coords_.size());
          coords_.push_back({i, j, k});
        }
    if (pass == 0) bulk_end_ = coords_.size();
    if (pass == 1) zmin_end_ = coords_.size();
  }
  const std::size_t N = coords_.size();
  if (N == 0) throw std::invalid_argument("Topology: no fluid node");
  stride_ = (N + kStrideAlign - 1) / kStrideAlign * kStrideAlign;
  const std::size_t S = stride_;
  nbr_.assign(std::size_t(Q) * S, 0);
  link_begin_.assign(N + 1, 0);
  const int dims[3] = {nx_, ny_, nz_};
  for (std::size_t n = 0; n < N; ++n) {
    link_begin_[n] = int32_t(links_.size());
    nbr_[n] = int32_t(n);
    for (int q = 1; q < Q; ++q) {
      int src[3];
      int wall_axis = -1, wall_side = 0;
      bool open = false;
      for (int a = 0; a < 3; ++a) {
        src[a] = coords_[n][a] - c[q][a];
        if (src[a] < 0 || src[a] >= dims[a]) {
          const int side = src[a] < 0 ? 0 : 1;
          if (faces_[a] == Face::periodic) {
            src[a] = (src[a] + dims[a]) % dims[a];
          } else if (faces_[a] == Face::pressure) {
            open = true;
          } else if (wall_axis < 0) {
            wall_axis = a;
            wall_side = side;
          }
        }
      }
      int32_t code;
      if (open) {
        code = kOpen;  // the pressure scheme reconstructs it (even in an edge that also meets a wall)
      } else {
        int object = -1;
        if (wall_axis >= 0) object = n_objects_ + 2 * wall_axis + wall_side;
        else object = solid_at(src[0], src[1], src[2]);
        if (object < 0) {
          code = cell_node_[src[0] + std::size_t(nx_) * (src[1] + std::size_t(ny_) * src[2])];
        } else {
          const int dir[3] = {-c[q][0], -c[q][1], -c[q][2]};
          double qw = 0.5;
          if (wall_axis < 0 && s.wall_distance)
            qw = s.wall_distance(coords_[n][0], coords_[n][1], coords_[n][2], dir, object);
          links_.push_back({int32_t(n), q, object, float(qw)});
          code = -int32_t(links_.size());
        }
      }
      nbr_[std::size_t(q) * S + n] = code;
    }
  }
  link_begin_[N] = int32_t(links_.size());
  // Padding nodes (size() <= n < stride()) pull from themselves; no sweep reads them.
  for (int q = 0; q < Q; ++q)
    for (std::size_t n = N; n < S; ++n) nbr_[std::size_t(q) * S + n] = int32_t(n);

  // The simd sweep's pull plan (topology.hpp). Consecutive nodes mostly pull from consecutive
  // nodes (a run along x pulls from the neighbouring run): on the bench packing, with link lanes
  // free, 70 % of the (group of 8, direction) pairs are one run and 24 % two; 8 bytes describe
  // such a pair where 8 indices took 32, and the rest (two runs too far apart for int16, three
  // or more runs) keep the 8 indices.
  const std::size_t G = kGroup, ng = N / G;
  group_plan_.assign(2 * ng * (Q - 1), 0);
  for (std::size_t g = 0; g < ng; ++g)
    for (int q = 1; q < Q; ++q) {
      const int32_t* nq = &nbr_[std::size_t(q) * S + G * g];
      uint32_t links = 0, run2 = 0;
      int64_t base[2] = {0, 0}, last = 0;  // the first two runs' offsets; the latest run's
      int runs = 0;
      for (std::size_t l = 0; l < G; ++l) {
        if (nq[l] < 0) {
          links |= 1u << l;
          continue;
        }
        const int64_t b = int64_t(nq[l]) - int64_t(l);
        if (runs == 0 || b != last) {
          if (runs < 2) base[runs] = b;
          last = b;
          ++runs;
        }
        if (runs == 2) run2 |= ~0u << l;  // this lane and all after it (a later link is masked anyway)
      }
      if (runs == 0) base[0] = int64_t(G * g);  // no lane has a source
      const int64_t d = base[1] - base[0];
      int32_t code;
      uint32_t aux = links;
      if (base[0] >= 0 && (runs <= 1 || (runs == 2 && d >= -32768 && d <= 32767))) {
        code = int32_t(base[0]);
        if (runs == 2) aux |= ((run2 & 0xFFu) << 8) | (uint32_t(uint16_t(int16_t(d))) << 16);
      } else {
        code = -int32_t(group_pool_.size() / G) - 1;
        for (std::size_t l = 0; l < G; ++l) group_pool_.push_back(nq[l] >= 0 ? nq[l] : int32_t(G * g + l));
      }
      group_plan_[2 * (g * (Q - 1) + std::size_t(q - 1))] = code;
      group_plan_[2 * (g * (Q - 1) + std::size_t(q - 1)) + 1] = int32_t(aux);
    }
}

std::size_t Topology::memory_bytes() const {
  return nbr_.size() * sizeof(int32_t) + links_.size() * sizeof(Link) + coords_.size() * sizeof(coords_[0]) +
         cell_node_.size() * sizeof(int32_t) + link_begin_.size() * sizeof(int32_t) +
         (group_plan_.size() + group_pool_.size()) * sizeof(int32_t);
}

std::size_t estimate_solver_bytes(std::size_t cells, std::size_t fluid_nodes, std::size_t links, std::size_t real_bytes) {
  using d3q19::Q;
  const std::size_t per_cell = 2 * sizeof(int32_t);
  const std::size_t per_node = Q * sizeof(int32_t) + sizeof(std::array<int32_t, 3>) + sizeof(int32_t) +
                               2 * (Q - 1) * sizeof(int32_t) / Topology::kGroup + (2 * Q + 1) * real_bytes;
  return cells * per_cell + fluid_nodes * per_node + links * sizeof(Link);
}

}  // namespace qs::lbm
