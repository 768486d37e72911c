#include "lbm/solver.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/registry.hpp"
#include "lbm/schemes.hpp"

namespace qs::lbm {
namespace {

using namespace d3q19;

// Below this many nodes a sweep runs on one thread: the fork/join of a parallel region costs more
// than it saves, and on a loaded machine a descheduled thread stalls every barrier.
constexpr std::size_t kParallelMin = 32768;

// 64-byte aligned storage: a block of nodes of one direction is then exactly one cache line.
template <class T>
struct Aligned64 {
  using value_type = T;
  Aligned64() = default;
  template <class U>
  Aligned64(const Aligned64<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  bool operator==(const Aligned64&) const { return true; }
};
template <class T>
using AlignedVector = std::vector<T, Aligned64<T>>;

// The population arrays hold g_q = f_q - w_q rho0 (rho0 = 1), in Real, and every scheme works on
// g (equilibrium.hpp): in float an absolute f ~ w_q cannot resolve the ~1e-6 relative
// non-equilibrium of creeping flow, and the steady residual stalled at 1e-6 to 4e-4
// (tests/unit/lbm/test_float_shift.cpp).

// Streaming stores of one 64-byte block (a cache line, dst 64-byte aligned): the next sweep reads
// the other lattice, so the line need not be fetched before it is written (no write-allocate)
// nor kept in cache.
template <class Real>
inline void stream_block(Real* dst, const Real* src) {
#if defined(__AVX512F__)
  if constexpr (std::is_same_v<Real, double>) _mm512_stream_pd(dst, _mm512_load_pd(src));
  else _mm512_stream_ps(dst, _mm512_load_ps(src));
#elif defined(__AVX__)
  for (int h = 0; h < 2; ++h) {
    if constexpr (std::is_same_v<Real, double>) _mm256_stream_pd(dst + 4 * h, _mm256_load_pd(src + 4 * h));
    else _mm256_stream_ps(dst + 8 * h, _mm256_load_ps(src + 8 * h));
  }
#elif defined(__SSE2__)
  constexpr int L = 16 / sizeof(Real);
  for (int h = 0; h < 64 / 16; ++h) {
    if constexpr (std::is_same_v<Real, double>) _mm_stream_pd(dst + L * h, _mm_load_pd(src + L * h));
    else _mm_stream_ps(dst + L * h, _mm_load_ps(src + L * h));
  }
#else
  std::memcpy(dst, src, 64);
#endif
}
inline void stream_fence() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

// One pair of the pull plan (topology.hpp): the 8 populations of direction q for a group of 8
// nodes, from row Aq (= A + q S) at one or two runs of consecutive sources or through 8 indices,
// link lanes from `own` (population opp(q) of the group's own nodes: halfway bounce-back).
// AVX-512: masked loads, so a lane outside a mask is not read; else lane by lane.
template <class Real>
QS_LBM_KERNEL void pull8(Real* dst, const Real* Aq, const Real* own, int32_t code, uint32_t aux, const int32_t* pool) {
  const unsigned links = aux & 0xFFu, run2 = (aux >> 8) & 0xFFu;
  const int32_t d = int32_t(int16_t(uint16_t(aux >> 16)));
#if defined(__AVX512F__) && defined(__AVX512VL__)
  if constexpr (std::is_same_v<Real, double>) {
    __m512d v;
    if (code >= 0) {
      v = _mm512_loadu_pd(Aq + code);
      v = _mm512_mask_loadu_pd(v, __mmask8(run2), Aq + code + d);
    } else {
      // The masked gather: GCC 12's unmasked one warns of an uninitialized source.
      const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pool));
      v = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, i, Aq, 8);
    }
    _mm512_storeu_pd(dst, _mm512_mask_loadu_pd(v, __mmask8(links), own));
  } else {
    __m256 v;
    if (code >= 0) {
      v = _mm256_loadu_ps(Aq + code);
      v = _mm256_mask_loadu_ps(v, __mmask8(run2), Aq + code + d);
    } else {
      const __m256i i = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(pool));
      v = _mm256_mmask_i32gather_ps(_mm256_setzero_ps(), 0xFF, i, Aq, 4);
    }
    _mm256_storeu_ps(dst, _mm256_mask_loadu_ps(v, __mmask8(links), own));
  }
#else
  for (int l = 0; l < 8; ++l) {
    if (links >> l & 1u) dst[l] = own[l];
    else if (code < 0) dst[l] = Aq[pool[l]];
    else dst[l] = Aq[code + ((run2 >> l & 1u) ? d : 0) + l];
  }
#endif
}

// A solid scheme may declare `static constexpr bool kHalfway = true`: its incoming() is
// f*_opp(q)(x), which the simd sweep then takes from the pull plan instead of calling it per link.
template <class S>
constexpr bool declares_halfway() {
  if constexpr (requires { S::kHalfway; }) return S::kHalfway;
  else return false;
}
template <class S>
inline constexpr bool kHalfway = declares_halfway<S>();

enum class Kernel { reference, simd };

Kernel kernel_from(const std::string& name) {
  std::string k = name;
  if (k.empty()) {
    const char* e = std::getenv("QS_LBM_KERNEL");  // the benchmark's switch; the default otherwise
    k = e && *e ? e : "simd";
  }
  if (k == "simd") return Kernel::simd;
  if (k == "reference") return Kernel::reference;
  throw std::invalid_argument("unknown LBM kernel '" + k + "' (simd | reference)");
}

template <class Real, class Coll, class Solid, class Pres>
class Solver final : public FlowSolver {
  // Nodes per block of the simd kernel: one cache line of one direction.
  static constexpr std::size_t W = 64 / sizeof(Real);
  static_assert(Topology::kStrideAlign % W == 0);

 public:
  Solver(const Topology& t, const SchemeChoice& s, const CollisionParams& p)
      : topo_(t), schemes_(s), coll_(p), kernel_(kernel_from(s.kernel)), N_(t.size()), S_(t.stride()),
        a_(std::size_t(Q) * S_ + Topology::kGroup, Real(0)), b_(std::size_t(Q) * S_ + Topology::kGroup, Real(0)),
        mask_(N_, Real(1)) {
    // Streaming stores pay off once the lattices no longer stay in cache: below that the next
    // sweep would find B there, and a streamed line must come back from memory. The environment
    // variable QS_LBM_STREAM_STORES=0/1 overrides the choice (tests, measurements).
    const char* e = std::getenv("QS_LBM_STREAM_STORES");
    const std::size_t bytes = a_.size() * sizeof(Real);
    stream_stores_ = e && *e ? std::atoi(e) != 0 : bytes > kStreamStoreMin;
    schemes_.kernel = kernel_ == Kernel::simd ? "simd" : "reference";  // what runs, for the record
    initialize(1.0, 1.0, {0, 0, 0});
  }

  void step(long n) override {
    const bool force = F_[0] != 0 || F_[1] != 0 || F_[2] != 0;
    for (long s = 0; s < n; ++s) {
      if (force) sweep_all<true>();
      else sweep_all<false>();
      a_.swap(b_);
      ++steps_;
    }
  }
  long steps_done() const override { return steps_; }
  void set_body_force(const std::array<double, 3>& f) override {
    for (int a = 0; a < 3; ++a) F_[a] = Real(f[a]);
  }
  void set_body_force_layers(int k_lo, int k_hi) override {
    mask_all_ = true;
    for (std::size_t n = 0; n < N_; ++n) {
      const int k = topo_.coord(n)[2];
      mask_[n] = (k >= k_lo && k < k_hi) ? Real(1) : Real(0);
      if (mask_[n] == Real(0)) mask_all_ = false;
    }
  }
  void set_pressure_densities(double r0, double r1) override {
    drho_face_[0] = Real(r0 - 1.0);
    drho_face_[1] = Real(r1 - 1.0);
  }
  void initialize(double r0, double r1, const std::array<double, 3>& u) override {
    const int nz = topo_.nz();
    const Real uu[3] = {Real(u[0]), Real(u[1]), Real(u[2])};
    const Real usq = uu[0] * uu[0] + uu[1] * uu[1] + uu[2] * uu[2];
    for (std::size_t n = 0; n < N_; ++n) {
      const double t = nz > 1 ? double(topo_.coord(n)[2]) / double(nz - 1) : 0.0;
      const Real drho = Real((r0 - 1.0) + (r1 - r0) * t);
      for (int q = 0; q < Q; ++q) a_[std::size_t(q) * S_ + n] = feq_shifted<Real>(q, drho, uu, usq);
    }
    steps_ = 0;
  }

  void scale_deviation(double sc) override {
    const Real s = Real(sc);
    for (Real& g : a_) g *= s;  // g is already f - w rho0 (the padding stays 0)
  }

  void add_density(double drho) override {
    for (int q = 0; q < Q; ++q) {
      const Real dq = Real(w[q] * drho);
      Real* a = a_.data() + std::size_t(q) * S_;
      for (std::size_t n = 0; n < N_; ++n) a[n] += dq;  // the padding past N_ stays 0
    }
  }

  Moments moments() const override {
    double m = 0, jx = 0, jy = 0, jz = 0, vx = 0, vy = 0, vz = 0;
#pragma omp parallel for schedule(static) reduction(+ : m, jx, jy, jz, vx, vy, vz) if (N_ > kParallelMin)
    for (std::size_t n = 0; n < N_; ++n) {
      double rho, j[3];
      node_moments(n, rho, j);
      m += rho;
      jx += j[0];
      jy += j[1];
      jz += j[2];
      vx += j[0] / rho;
      vy += j[1] / rho;
      vz += j[2] / rho;
    }
    return {m, {jx, jy, jz}, {vx, vy, vz}};
  }

  void fields(std::vector<double>& rho, std::vector<double>& u) const override {
    rho.resize(N_);
    u.resize(3 * N_);
#pragma omp parallel for schedule(static) if (N_ > kParallelMin)
    for (std::size_t n = 0; n < N_; ++n) {
      double r, j[3];
      node_moments(n, r, j);
      rho[n] = r;
      for (int a = 0; a < 3; ++a) u[3 * n + a] = j[a] / r;
    }
  }

  std::vector<ObjectForce> object_forces(const std::vector<std::array<double, 3>>& centres) const override {
    std::vector<ObjectForce> out(std::size_t(topo_.n_objects_with_walls()));
    const int dims[3] = {topo_.nx(), topo_.ny(), topo_.nz()};
    // Serial, in link order: the same bits on every run whatever the thread count.
    for (const Link& l : topo_.links()) {
      const int o = opp[l.q];  // the direction pointing into the solid
      const double fin = double(Solid::template incoming<Real>(b_ready(), S_, topo_.nbr(), std::size_t(l.node), l.q, l));
      const double fout = double(a_[std::size_t(o) * S_ + std::size_t(l.node)]);
      // Relative to the rest state (rho0 = 1): a grain whose voxels touch another's has an open
      // lattice surface, and the ambient pressure rho0/3 on it would give a large spurious force
      // (it cancels between the two grains, not on each). The stored g = f - w are that already.
      const double mag = fout + fin;
      ObjectForce& of = out[std::size_t(l.object)];
      const double F[3] = {mag * c[o][0], mag * c[o][1], mag * c[o][2]};
      for (int a = 0; a < 3; ++a) of.force[a] += F[a];
      if (std::size_t(l.object) < centres.size()) {
        const auto& x = topo_.coord(std::size_t(l.node));
        double r[3];
        for (int a = 0; a < 3; ++a) {
          r[a] = double(x[a]) + 0.5 + 0.5 * c[o][a] - centres[std::size_t(l.object)][a];
          if (topo_.face(a) == Face::periodic) r[a] -= dims[a] * std::round(r[a] / dims[a]);
        }
        of.torque[0] += r[1] * F[2] - r[2] * F[1];
        of.torque[1] += r[2] * F[0] - r[0] * F[2];
        of.torque[2] += r[0] * F[1] - r[1] * F[0];
      }
    }
    return out;
  }

  void populations(std::vector<double>& g) const override {
    g.resize(std::size_t(Q) * N_);
    for (int q = 0; q < Q; ++q)
      for (std::size_t n = 0; n < N_; ++n) g[std::size_t(q) * N_ + n] = double(a_[std::size_t(q) * S_ + n]);
  }

  void set_populations(const std::vector<double>& g, long steps_done) override {
    if (g.size() != std::size_t(Q) * N_)
      throw std::invalid_argument("set_populations: " + std::to_string(g.size()) + " values for " +
                                  std::to_string(std::size_t(Q) * N_));
    for (int q = 0; q < Q; ++q)
      for (std::size_t n = 0; n < N_; ++n) a_[std::size_t(q) * S_ + n] = Real(g[std::size_t(q) * N_ + n]);
    steps_ = steps_done;
  }

  Health health() const override {
    Health h;
    double rmin = 1e300, rmax = -1e300, umax = 0;
    std::size_t bad = N_;
#pragma omp parallel for schedule(static) reduction(min : rmin, bad) reduction(max : rmax, umax) if (N_ > kParallelMin)
    for (std::size_t n = 0; n < N_; ++n) {
      double rho, j[3];
      node_moments(n, rho, j);
      const double u2 = (j[0] * j[0] + j[1] * j[1] + j[2] * j[2]) / (rho * rho);
      if (!std::isfinite(rho) || !std::isfinite(u2) || rho < 0.5 || rho > 1.5) bad = std::min(bad, n);
      if (std::isfinite(rho)) {
        rmin = std::min(rmin, rho);
        rmax = std::max(rmax, rho);
      }
      umax = std::max(umax, std::sqrt(u2));
    }
    h.ok = bad == N_;
    h.bad_node = bad;
    h.rho_min = rmin;
    h.rho_max = rmax;
    h.u_max = umax;
    return h;
  }

  const Topology& topology() const override { return topo_; }
  std::size_t memory_bytes() const override {
    return (2 * a_.size() + mask_.size()) * sizeof(Real) + topo_.memory_bytes();
  }
  const SchemeChoice& schemes() const override { return schemes_; }

  Traffic traffic() const override {
    const double R = sizeof(Real), N = double(N_), nlinks = double(topo_.links().size());
    // Nodes the simd kernel sweeps (whole blocks before the pressure layers); the rest, and all
    // with the reference kernel, go node by node.
    const std::size_t ns = kernel_ == Kernel::simd ? topo_.bulk_end() / W * W : 0;
    const double fs = double(ns) / N;
    Traffic t;
    t.streaming_stores = ns > 0 && stream_stores_;
    t.populations_read = Q * R;
    t.populations_written = Q * R;
    t.write_allocate = (t.streaming_stores ? 1 - fs : 1.0) * Q * R;
    // simd: two words per group and direction, 8 slots per pool entry its groups use; node by
    // node: nbr, all 19 directions.
    double pool = 0;
    const int32_t* gp = topo_.group_plan();
    for (std::size_t g = 0; g < ns / Topology::kGroup; ++g)
      for (int q = 1; q < Q; ++q) pool += gp[2 * (g * (Q - 1) + std::size_t(q - 1))] < 0 ? 1 : 0;
    t.index = (fs * (Q - 1) * 8.0 / Topology::kGroup + pool * Topology::kGroup * 4.0 / N) + (1 - fs) * Q * 4.0;
    // Links: read by the node-by-node kernel always, by the simd kernel unless the plan holds
    // them (halfway bounce-back).
    std::size_t simd_links = std::size_t(topo_.link_begin()[ns]);
    const double read_links = kHalfway<Solid> ? nlinks - double(simd_links) : nlinks;
    t.links = read_links * double(sizeof(Link)) / N;
    // The mask: read with a body force, by the simd kernel only where it is not 1 everywhere.
    const bool force = F_[0] != 0 || F_[1] != 0 || F_[2] != 0;
    t.mask = force ? (mask_all_ ? 1 - fs : 1.0) * R : 0;
    return t;
  }

 private:
  // Above this many bytes per lattice the simd kernel writes with streaming stores (see the
  // constructor). Measured on the 2-core bench machine (1 MB L2), bench-like packings, one
  // thread: 1.2-1.55x faster with them from 8 MB (48^3) to 67 MB (96^3), no clear difference
  // at 1-2.4 MB (24^3, 32^3).
  static constexpr std::size_t kStreamStoreMin = std::size_t(4) << 20;
  static constexpr std::size_t kPrefetchBlocks = 16;

  // The populations the next streaming reads (post-collision); bounce-back reads them too.
  const Real* b_ready() const { return a_.data(); }

  // Moments of the post-collision state: rho = 1 + sum g, and rho u = sum g c - F/2 (Guo).
  inline void node_moments(std::size_t n, double& rho, double j[3]) const {
    double r = 0, jx = 0, jy = 0, jz = 0;
    for (int q = 0; q < Q; ++q) {
      const double f = double(a_[std::size_t(q) * S_ + n]);
      r += f;
      jx += f * c[q][0];
      jy += f * c[q][1];
      jz += f * c[q][2];
    }
    rho = 1.0 + r;
    const double m = double(mask_[n]);
    j[0] = jx - 0.5 * m * double(F_[0]);
    j[1] = jy - 0.5 * m * double(F_[1]);
    j[2] = jz - 0.5 * m * double(F_[2]);
  }

  template <bool kForce>
  void sweep_all() {
    if (kernel_ == Kernel::simd) sweep_simd<kForce>(topo_.bulk_end());
    else sweep<kForce, -1>(0, topo_.bulk_end());
    if (topo_.face(2) == Face::pressure) {
      sweep<kForce, 0>(topo_.bulk_end(), topo_.zmin_end());
      sweep<kForce, 1>(topo_.zmin_end(), N_);
    }
  }

  // Moments, force and collision of one node, on its post-streaming f (both kernels).
  template <bool kForce>
  QS_LBM_KERNEL void collide_node(Real* f, const Coll& coll, Real m) const {
    Real drho = 0, jx = 0, jy = 0, jz = 0;
    QS_LBM_UNROLL
    for (int q = 0; q < Q; ++q) {
      drho += f[q];
      jx += f[q] * Real(c[q][0]);
      jy += f[q] * Real(c[q][1]);
      jz += f[q] * Real(c[q][2]);
    }
    const Real inv = Real(1) / (Real(1) + drho);
    Real u[3] = {jx * inv, jy * inv, jz * inv};
    Real F[3] = {0, 0, 0};
    if constexpr (kForce) {
      F[0] = m * F_[0];
      F[1] = m * F_[1];
      F[2] = m * F_[2];
      u[0] += Real(0.5) * F[0] * inv;
      u[1] += Real(0.5) * F[1] * inv;
      u[2] += Real(0.5) * F[2] * inv;
    }
    coll.template collide<Real, kForce>(f, drho, u, F);
  }

  // The reference kernel: fused pull-stream, boundary, collide, one node at a time, a branch per
  // population. Side -1: bulk; 0/1: z-min/z-max pressure layer (always this kernel: kOpen).
  template <bool kForce, int kSide>
  void sweep(std::size_t begin, std::size_t end) {
    const Real* A = a_.data();
    Real* B = b_.data();
    const int32_t* nb = topo_.nbr();
    const Link* links = topo_.links().data();
    const std::size_t S = S_;
    const Real* mask = mask_.data();
    [[maybe_unused]] const Real drho_face = kSide >= 0 ? drho_face_[kSide] : Real(0);
    const Coll coll = coll_;
#pragma omp parallel for schedule(static) if (end - begin > kParallelMin)
    for (std::size_t n = begin; n < end; ++n) {
      Real f[Q];
      for (int q = 0; q < Q; ++q) {
        const int32_t s = nb[std::size_t(q) * S + n];
        if (s >= 0) f[q] = A[std::size_t(q) * S + std::size_t(s)];
        else if (s == Topology::kOpen) f[q] = Real(0);  // set by the pressure scheme
        else f[q] = Solid::template incoming<Real>(A, S, nb, n, q, links[-s - 1]);
      }
      if constexpr (kSide >= 0) Pres::template complete<Real>(f, drho_face, kSide);
      collide_node<kForce>(f, coll, kForce ? mask[n] : Real(1));
      for (int q = 0; q < Q; ++q) B[std::size_t(q) * S + n] = f[q];
    }
  }

  // The simd kernel, on [0, end) (no pressure face node) in blocks of W nodes (one cache line per
  // direction). Per block: (1) pull every population along the topology's plan (topology.hpp):
  // per direction and group of 8 nodes one or two contiguous loads, or a gather, and halfway
  // bounce-back as a masked load of the nodes' own opposite population (pull8); no branch per
  // population; (2) a scheme other than halfway bounce-back overwrites the block's links,
  // a scalar loop over them only; (3) moments and collision, vectorized across the W nodes (one
  // node per lane, the same operations in the same order as the reference kernel, so the same
  // bits but for FMA contraction); (4) streaming (or plain) stores of the block.
  // The < W nodes past the last whole block go through the reference kernel.
  template <bool kForce>
  void sweep_simd(std::size_t end) {
    constexpr std::size_t G = Topology::kGroup;
    static_assert(W % G == 0);
    constexpr bool kPatch = !kHalfway<Solid>;
    const Real* A = a_.data();
    Real* B = b_.data();
    const int32_t* nb = topo_.nbr();
    const Link* links = topo_.links().data();
    const int32_t* lb = topo_.link_begin();
    const int32_t* plan = topo_.group_plan();
    const int32_t* gpool = topo_.group_pool();
    const std::size_t S = S_;
    const Real* mask = mask_.data();
    const bool masked = kForce && !mask_all_;
    const bool nt = stream_stores_;
    const Coll coll = coll_;
    const std::size_t nblk = end / W;
    constexpr std::size_t kAhead = kPrefetchBlocks * W;
#pragma omp parallel if (nblk * W > kParallelMin)
    {
#pragma omp for schedule(static) nowait
      for (std::size_t b = 0; b < nblk; ++b) {
        const std::size_t n0 = b * W;
        // Software prefetch, kAhead nodes ahead: the hardware prefetcher alone leaves the pulls
        // waiting on memory, with 19 rows read and 19 written at once. Own lines (a link's
        // bounce-back source) here; the pulls' lines below, where this block's source plus kAhead
        // stands for the future block's (sources move along with the nodes; exact addresses from
        // the plan measured 1.15x slower: their loads cost more than they gain).
        if (b + kPrefetchBlocks < nblk)
          for (int q = 1; q < Q; ++q) __builtin_prefetch(A + std::size_t(q) * S + n0 + kAhead);
        alignas(64) Real fb[Q][W];
        for (std::size_t l = 0; l < W; ++l) fb[0][l] = A[n0 + l];
        for (std::size_t h = 0; h < W / G; ++h) {
          const int32_t* gp = plan + 2 * (n0 / G + h) * (Q - 1);
          for (int q = 1; q < Q; ++q) {
            const int32_t code = gp[2 * (q - 1)];
            const uint32_t aux = uint32_t(gp[2 * (q - 1) + 1]);
            const Real* Aq = A + std::size_t(q) * S;
            const int32_t* ix = gpool + G * std::size_t(code >= 0 ? 0 : -code - 1);
            prefetch_run(Aq + (code >= 0 ? code : ix[0]) + kAhead);
            pull8(&fb[q][G * h], Aq, A + std::size_t(opp[q]) * S + n0 + G * h, code, aux, ix);
          }
        }
        if constexpr (kPatch) {
          for (int32_t li = lb[n0], le = lb[n0 + W]; li < le; ++li) {
            const Link& L = links[li];
            fb[L.q][std::size_t(L.node) - n0] = Solid::template incoming<Real>(A, S, nb, std::size_t(L.node), L.q, L);
          }
        }
        alignas(64) Real mb[W];
        for (std::size_t l = 0; l < W; ++l) mb[l] = masked ? mask[n0 + l] : Real(1);
        // Not omp simd: GCC 12 then fails to vectorize it ("no vectype"); as a plain loop it does.
#pragma GCC ivdep
        for (std::size_t l = 0; l < W; ++l) {
          Real f[Q];
          QS_LBM_UNROLL
          for (int q = 0; q < Q; ++q) f[q] = fb[q][l];
          collide_node<kForce>(f, coll, mb[l]);
          QS_LBM_UNROLL
          for (int q = 0; q < Q; ++q) fb[q][l] = f[q];
        }
        if (nt) {
          for (int q = 0; q < Q; ++q) stream_block(B + std::size_t(q) * S + n0, fb[q]);
        } else {
          for (int q = 0; q < Q; ++q) std::memcpy(B + std::size_t(q) * S + n0, fb[q], sizeof(fb[q]));
        }
      }
      if (nt) stream_fence();  // before the barrier: the next sweep's threads read these lines
    }
    if (nblk * W < end) sweep<kForce, -1>(nblk * W, end);
  }

  // The lines of G consecutive populations from p (two lines when G Reals fill one: the run is
  // rarely aligned).
  QS_LBM_KERNEL static void prefetch_run(const Real* p) {
    __builtin_prefetch(p);
    if constexpr (Topology::kGroup * sizeof(Real) >= 64) __builtin_prefetch(p + Topology::kGroup - 1);
  }

  const Topology& topo_;
  SchemeChoice schemes_;
  Coll coll_;
  Kernel kernel_;
  std::size_t N_, S_;  // fluid nodes, row stride of the population arrays (topo_.stride())
  AlignedVector<Real> a_, b_;
  std::vector<Real> mask_;  // 1 where the body force acts, else 0
  bool mask_all_ = true;    // mask_ is 1 everywhere (the simd kernel then does not read it)
  bool stream_stores_ = false;
  Real F_[3] = {0, 0, 0};
  Real drho_face_[2] = {0, 0};  // imposed face densities minus rho0
  long steps_ = 0;
};

// Schemes from QS_EXTRA_SCHEMES are built only with the shipped schemes of the other two lists,
// and in double: their cross products with each other and in float would multiply this file's
// compile time (each combination is a kernel) for runs nobody makes.
template <class T, class... L>
constexpr bool in_list(TypeList<L...>) {
  return (std::is_same_v<T, L> || ...);
}
template <class Real, class C, class S, class P>
constexpr bool built_combination() {
  const int extras = int(in_list<C>(ExtraSchemes::collisions{})) + int(in_list<S>(ExtraSchemes::solid_boundaries{})) +
                     int(in_list<P>(ExtraSchemes::pressure_boundaries{}));
  return extras == 0 || (extras == 1 && std::is_same_v<Real, double>);
}

// Registry dispatch: find the type whose info.name matches, once.
template <class F, class... T>
bool pick(TypeList<T...>, const std::string& name, F&& f) {
  return ((T::info.name == name ? (f(static_cast<T*>(nullptr)), true) : false) || ...);
}

}  // namespace

std::unique_ptr<FlowSolver> make_solver(const Topology& topo, const SchemeChoice& s, const CollisionParams& p) {
  std::unique_ptr<FlowSolver> out;
  auto with_real = [&](auto* real_tag) {
    using Real = std::remove_pointer_t<decltype(real_tag)>;
    const bool okc = pick(Collisions{}, s.collision, [&](auto* c) {
      using C = std::remove_pointer_t<std::remove_reference_t<decltype(c)>>;  // (GCC 12 sees a reference here)
      const bool oks = pick(SolidBoundaries{}, s.solid, [&](auto* sb) {
        using S = std::remove_pointer_t<std::remove_reference_t<decltype(sb)>>;
        const bool okp = pick(PressureBoundaries{}, s.pressure, [&](auto* pb) {
          using P = std::remove_pointer_t<std::remove_reference_t<decltype(pb)>>;
          if constexpr (built_combination<Real, C, S, P>())
            out = std::make_unique<Solver<Real, C, S, P>>(topo, s, p);
          else
            throw std::invalid_argument("the extra schemes '" + s.collision + "', '" + s.solid + "', '" + s.pressure +
                                        "' (" + s.precision + ") are not built together: an extra scheme (QS_EXTRA_SCHEMES) "
                                        "runs in double, with the shipped schemes of the other lists");
        });
        if (!okp) throw std::invalid_argument("unknown pressure boundary '" + s.pressure + "'");
      });
      if (!oks) throw std::invalid_argument("unknown solid boundary '" + s.solid + "'");
    });
    if (!okc) throw std::invalid_argument("unknown collision '" + s.collision + "'");
  };
  if (s.precision == "double") with_real(static_cast<double*>(nullptr));
  else if (s.precision == "float") with_real(static_cast<float*>(nullptr));
  else throw std::invalid_argument("unknown precision '" + s.precision + "' (double | float)");
  return out;
}

std::vector<SchemeInfo> registered_schemes() { return all_schemes(); }

const SchemeInfo& scheme_info(std::string_view kind, std::string_view name) {
  static const std::vector<SchemeInfo> all = all_schemes();
  for (const auto& i : all)
    if (i.kind == kind && i.name == name) return i;
  throw std::invalid_argument("no " + std::string(kind) + " '" + std::string(name) + "' is registered");
}

bool is_extra_scheme(std::string_view kind, std::string_view name) {
  static const std::vector<SchemeInfo> extra =
      infos_of<ExtraSchemes::collisions, ExtraSchemes::solid_boundaries, ExtraSchemes::pressure_boundaries>();
  for (const auto& i : extra)
    if (i.kind == kind && i.name == name) return true;
  return false;
}

std::vector<std::string_view> scheme_names(std::string_view kind) {
  std::vector<std::string_view> out;
  for (const auto& i : all_schemes())
    if (i.kind == kind) out.push_back(i.name);
  return out;
}

}  // namespace qs::lbm
