#include "lbm/solver.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/schemes.hpp"

namespace qs::lbm {
namespace {

using namespace d3q19;

// Below this many nodes a sweep runs on one thread: the fork/join of a parallel region costs more
// than it saves, and on a loaded machine a descheduled thread stalls every barrier.
constexpr std::size_t kParallelMin = 32768;

// The population arrays hold g_q = f_q - w_q rho0 (rho0 = 1), in Real, and every scheme works on
// g (equilibrium.hpp): in float an absolute f ~ w_q cannot resolve the ~1e-6 relative
// non-equilibrium of creeping flow, and the steady residual stalled at 1e-6 to 4e-4
// (tests/unit/lbm/test_float_shift.cpp).

template <class Real, class Coll, class Solid, class Pres>
class Solver final : public FlowSolver {
 public:
  Solver(const Topology& t, const SchemeChoice& s, const CollisionParams& p)
      : topo_(t), schemes_(s), coll_(p), N_(t.size()), a_(std::size_t(Q) * N_), b_(std::size_t(Q) * N_),
        mask_(N_, Real(1)) {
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
    for (std::size_t n = 0; n < N_; ++n) {
      const int k = topo_.coord(n)[2];
      mask_[n] = (k >= k_lo && k < k_hi) ? Real(1) : Real(0);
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
      for (int q = 0; q < Q; ++q) a_[std::size_t(q) * N_ + n] = feq_shifted<Real>(q, drho, uu, usq);
    }
    steps_ = 0;
  }

  void scale_deviation(double sc) override {
    const Real s = Real(sc);
    for (Real& g : a_) g *= s;  // g is already f - w rho0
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
      const double fin = double(Solid::template incoming<Real>(b_ready(), N_, topo_.nbr(), std::size_t(l.node), l.q, l));
      const double fout = double(a_[std::size_t(o) * N_ + std::size_t(l.node)]);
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

 private:
  // The populations the next streaming reads (post-collision); bounce-back reads them too.
  const Real* b_ready() const { return a_.data(); }

  // Moments of the post-collision state: rho = 1 + sum g, and rho u = sum g c - F/2 (Guo).
  inline void node_moments(std::size_t n, double& rho, double j[3]) const {
    double r = 0, jx = 0, jy = 0, jz = 0;
    for (int q = 0; q < Q; ++q) {
      const double f = double(a_[std::size_t(q) * N_ + n]);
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
    sweep<kForce, -1>(0, topo_.bulk_end());
    if (topo_.face(2) == Face::pressure) {
      sweep<kForce, 0>(topo_.bulk_end(), topo_.zmin_end());
      sweep<kForce, 1>(topo_.zmin_end(), N_);
    }
  }

  // Fused pull-stream, boundary, collide. Side -1: bulk; 0/1: z-min/z-max pressure layer.
  template <bool kForce, int kSide>
  void sweep(std::size_t begin, std::size_t end) {
    const Real* A = a_.data();
    Real* B = b_.data();
    const int32_t* nb = topo_.nbr();
    const Link* links = topo_.links().data();
    const std::size_t N = N_;
    const Real* mask = mask_.data();
    [[maybe_unused]] const Real drho_face = kSide >= 0 ? drho_face_[kSide] : Real(0);
    const Coll coll = coll_;
#pragma omp parallel for schedule(static) if (end - begin > kParallelMin)
    for (std::size_t n = begin; n < end; ++n) {
      Real f[Q];
      for (int q = 0; q < Q; ++q) {
        const int32_t s = nb[std::size_t(q) * N + n];
        if (s >= 0) f[q] = A[std::size_t(q) * N + std::size_t(s)];
        else if (s == Topology::kOpen) f[q] = Real(0);  // set by the pressure scheme
        else f[q] = Solid::template incoming<Real>(A, N, nb, n, q, links[-s - 1]);
      }
      if constexpr (kSide >= 0) Pres::template complete<Real>(f, drho_face, kSide);
      Real drho = 0, jx = 0, jy = 0, jz = 0;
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
        const Real m = mask[n];
        F[0] = m * F_[0];
        F[1] = m * F_[1];
        F[2] = m * F_[2];
        u[0] += Real(0.5) * F[0] * inv;
        u[1] += Real(0.5) * F[1] * inv;
        u[2] += Real(0.5) * F[2] * inv;
      }
      coll.template collide<Real, kForce>(f, drho, u, F);
      for (int q = 0; q < Q; ++q) B[std::size_t(q) * N + n] = f[q];
    }
  }

  const Topology& topo_;
  SchemeChoice schemes_;
  Coll coll_;
  std::size_t N_;
  std::vector<Real> a_, b_;
  std::vector<Real> mask_;  // 1 where the body force acts, else 0
  Real F_[3] = {0, 0, 0};
  Real drho_face_[2] = {0, 0};  // imposed face densities minus rho0
  long steps_ = 0;
};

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
      using C = std::remove_pointer_t<decltype(c)>;
      const bool oks = pick(SolidBoundaries{}, s.solid, [&](auto* sb) {
        using S = std::remove_pointer_t<decltype(sb)>;
        const bool okp = pick(PressureBoundaries{}, s.pressure, [&](auto* pb) {
          using P = std::remove_pointer_t<decltype(pb)>;
          out = std::make_unique<Solver<Real, C, S, P>>(topo, s, p);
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

}  // namespace qs::lbm
