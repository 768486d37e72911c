#pragma once
// Multiple-relaxation-time D3Q19 in d'Humieres' orthogonal moment basis:
//   f <- f + M^-1 [ -S M (f - feq) + (I - S/2) M S_Guo ]
// moments (rho, e, eps, jx, qx, jy, qy, jz, qz, 3pxx, 3pixx, pww, piww, pxy, pyz, pxz, mx, my, mz)
// of d'Humieres, Ginzburg, Krafczyk, Lallemand & Luo (2002), doi:10.1098/rsta.2001.1955, Eq. (3.4);
// the rows are orthogonal, so M^-1 = M^T diag(1/|row|^2). Rates: shear (pxx, pww, pxy, pyz, pxz)
// 1/tau; energy e (bulk viscosity) 1/bulk_tau; the others at d'Humieres et al.'s (2002) values,
// Eq. (3.7): eps and pi (3pixx, piww) 1.4, energy flux q 1.2, m 1.98. The equilibrium is the
// projection of the second-order feq shared by all operators; Guo forcing (Guo, Zheng & Shi 2002,
// doi:10.1103/PhysRevE.65.046308) is projected and relaxed moment by moment.
// Walls: with halfway bounce-back a plane channel sees the TRT slip of Lambda = 0.0871 (tau - 1/2)
// (Mrt::lambda), a tau-dependent wall like BGK's Lambda = (tau - 1/2)^2. The magic Lambda = 3/16
// (TRT) would need s_q, s_m -> 0 as tau -> 1/2 and loses the stability that is MRT's point
// (d'Humieres & Ginzburg 2009,
// doi:10.1016/j.camwa.2009.02.008); use trt for viscosity-independent walls.
#include <type_traits>

#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/scheme_info.hpp"

namespace qs::lbm::collision {

namespace mrt_detail {
struct Basis {
  int m[19][19]{};      // m[k][q]: moment k of direction q
  double inv_norm[19]{};  // 1 / sum_q m[k][q]^2
};
constexpr Basis make_basis() {
  Basis b;
  for (int q = 0; q < d3q19::Q; ++q) {
    const int x = d3q19::c[q][0], y = d3q19::c[q][1], z = d3q19::c[q][2];
    const int c2 = x * x + y * y + z * z;
    const int v[19] = {1,
                       19 * c2 - 30,
                       (21 * c2 * c2 - 53 * c2 + 24) / 2,
                       x,
                       (5 * c2 - 9) * x,
                       y,
                       (5 * c2 - 9) * y,
                       z,
                       (5 * c2 - 9) * z,
                       3 * x * x - c2,
                       (3 * c2 - 5) * (3 * x * x - c2),
                       y * y - z * z,
                       (3 * c2 - 5) * (y * y - z * z),
                       x * y,
                       y * z,
                       x * z,
                       (y * y - z * z) * x,
                       (z * z - x * x) * y,
                       (x * x - y * y) * z};
    for (int k = 0; k < 19; ++k) b.m[k][q] = v[k];
  }
  for (int k = 0; k < 19; ++k) {
    int s = 0;
    for (int q = 0; q < d3q19::Q; ++q) s += b.m[k][q] * b.m[k][q];
    b.inv_norm[k] = 1.0 / double(s);
  }
  return b;
}
inline constexpr Basis kBasis = make_basis();

// The transforms with M's structure written out (the dense rows above are the reference;
// tests/unit/lbm/test_mrt.cpp checks both against them). Opposite directions are adjacent
// (d3q19.hpp), and every row is even or odd in c: the even moments see only the pair sums
// p_i = f_{2i-1} + f_{2i}, the odd ones only the differences d_i, i = 1..9, with pairs
// x, y, z, (1,1,0), (1,0,1), (0,1,1), (1,-1,0), (1,0,-1), (0,1,-1) in that order. Entries
// are small integers: the rows cost ~70 additions instead of 19 x 19 multiply-adds.
template <class Real>
QS_LBM_KERNEL void to_moments(const Real* f, Real* m) {
  const Real p1 = f[1] + f[2], p2 = f[3] + f[4], p3 = f[5] + f[6], p4 = f[7] + f[8], p5 = f[9] + f[10],
             p6 = f[11] + f[12], p7 = f[13] + f[14], p8 = f[15] + f[16], p9 = f[17] + f[18];
  const Real d1 = f[1] - f[2], d2 = f[3] - f[4], d3 = f[5] - f[6], d4 = f[7] - f[8], d5 = f[9] - f[10],
             d6 = f[11] - f[12], d7 = f[13] - f[14], d8 = f[15] - f[16], d9 = f[17] - f[18];
  const Real sa = p1 + p2 + p3, sd = (p4 + p7) + (p5 + p8) + (p6 + p9);
  m[0] = f[0] + sa + sd;
  m[1] = Real(-30) * f[0] - Real(11) * sa + Real(8) * sd;
  m[2] = Real(12) * f[0] - Real(4) * sa + sd;
  const Real X = (d4 + d7) + (d5 + d8), Y = (d4 - d7) + (d6 + d9), Z = (d5 - d8) + (d6 - d9);
  m[3] = d1 + X;
  m[4] = Real(-4) * d1 + X;
  m[5] = d2 + Y;
  m[6] = Real(-4) * d2 + Y;
  m[7] = d3 + Z;
  m[8] = Real(-4) * d3 + Z;
  const Real A = Real(2) * p1 - p2 - p3, D = (p4 + p7) + (p5 + p8) - Real(2) * (p6 + p9);
  m[9] = A + D;
  m[10] = Real(-2) * A + D;
  const Real Wa = p2 - p3, Wd = (p4 + p7) - (p5 + p8);
  m[11] = Wa + Wd;
  m[12] = Real(-2) * Wa + Wd;
  m[13] = p4 - p7;
  m[14] = p6 - p9;
  m[15] = p5 - p8;
  m[16] = (d4 + d7) - (d5 + d8);
  m[17] = (d7 - d4) + (d6 + d9);
  m[18] = (d5 - d8) - (d6 - d9);
}

// f_q += sum_k M[k][q] m[k] (M^-1 = M^T D^-1 with the 1/|row|^2 already folded into m).
template <class Real>
QS_LBM_KERNEL void add_from_moments(const Real* m, Real* f) {
  f[0] += m[0] - Real(30) * m[1] + Real(12) * m[2];
  const Real ba = m[0] - Real(11) * m[1] - Real(4) * m[2];  // even part shared by axis pairs
  const Real bd = m[0] + Real(8) * m[1] + m[2];             // and by diagonal pairs
  const Real jqx = m[3] + m[4], jqy = m[5] + m[6], jqz = m[7] + m[8];
  const Real pp = m[9] + m[10], ww = m[11] + m[12];
  auto put = [f](int q, Real e, Real o) {
    f[q] += e + o;
    f[q + 1] += e - o;
  };
  put(1, ba + Real(2) * m[9] - Real(4) * m[10], m[3] - Real(4) * m[4]);
  put(3, ba - m[9] + Real(2) * m[10] + m[11] - Real(2) * m[12], m[5] - Real(4) * m[6]);
  put(5, ba - m[9] + Real(2) * m[10] - m[11] + Real(2) * m[12], m[7] - Real(4) * m[8]);
  put(7, bd + pp + ww + m[13], jqx + jqy + m[16] - m[17]);
  put(9, bd + pp - ww + m[15], jqx + jqz - m[16] + m[18]);
  put(11, bd - Real(2) * pp + m[14], jqy + jqz + m[17] - m[18]);
  put(13, bd + pp + ww - m[13], jqx - jqy + m[16] + m[17]);
  put(15, bd + pp - ww - m[15], jqx - jqz - m[16] - m[18]);
  put(17, bd - Real(2) * pp - m[14], jqy - jqz + m[17] + m[18]);
}
}  // namespace mrt_detail

struct Mrt {
  static constexpr SchemeInfo info{"collision", "mrt",
                                   "moments of d'Humieres' D3Q19 basis relax at s: shear 1/tau, energy 1/bulk_tau, "
                                   "eps/pi 1.4, q 1.2, m 1.98; Guo forcing in moment space",
                                   "d'Humieres et al. 2002, doi:10.1098/rsta.2001.1955",
                                   "2; halfway wall slip as TRT with Lambda = 0.0871 (tau - 1/2) (tau-dependent)",
                                   "about the cost of TRT per node; bulk viscosity set by lattice.bulk_tau",
                                   /*claimed_order=*/2};
  static constexpr double kEps = 1.4, kQ = 1.2, kPi = 1.4, kM = 1.98;  // d'Humieres et al. 2002, Eq. (3.7)
  double s[19];
  explicit Mrt(const CollisionParams& p) {
    const double sn = 1.0 / p.tau, se = 1.0 / p.bulk_tau;
    // Conserved moments (rho, j) get 0: their non-equilibrium part is -F/2 (Guo's half-force
    // shift) and (1 - 0/2) F adds the whole force, as in BGK.
    const double v[19] = {0, se, kEps, 0, kQ, 0, kQ, 0, kQ, sn, kPi, sn, kPi, sn, sn, sn, kM, kM, kM};
    for (int k = 0; k < 19; ++k) {
      s[k] = v[k];
      relax_.d[k] = v[k] * mrt_detail::kBasis.inv_norm[k];
      force_.d[k] = (1.0 - 0.5 * v[k]) * mrt_detail::kBasis.inv_norm[k];
      relax_.f[k] = float(relax_.d[k]);
      force_.f[k] = float(force_.d[k]);
    }
  }
  // The TRT-equivalent wall number of a plane channel (walls normal to x, flow along z): the odd
  // part of the crossing populations is 1/4 energy flux q_z and 3/4 m moments, so
  // Lambda = (tau - 1/2)[(1/s_q - 1/2)/4 + 3 (1/s_m - 1/2)/4] = 0.0871 (tau - 1/2);
  // tests/unit/lbm/test_mrt.cpp checks the slip it predicts to round-off.
  static double lambda(double tau) { return (tau - 0.5) * (0.25 * (1.0 / kQ - 0.5) + 0.75 * (1.0 / kM - 0.5)); }

  // f: shifted populations f - w (equilibrium.hpp), drho = rho - 1; u includes the half force.
  template <class Real, bool kForce>
  QS_LBM_KERNEL void collide(Real* f, Real drho, const Real u[3], const Real F[3]) const {
    using namespace d3q19;
    const Real usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    Real d[Q], src[Q];
    QS_LBM_UNROLL
    for (int q = 0; q < Q; ++q) {
      d[q] = f[q] - feq_shifted<Real>(q, drho, u, usq);
      if constexpr (kForce) {
        Real odd, even;
        guo_parts<Real>(q, u, F, odd, even);
        src[q] = odd + even;
      }
    }
    Real mn[Q], dm[Q];
    mrt_detail::to_moments(d, mn);
    if constexpr (kForce) {
      Real ms[Q];
      mrt_detail::to_moments(src, ms);
      QS_LBM_UNROLL
      for (int k = 0; k < Q; ++k) dm[k] = (-coef<Real>(relax_, k) * mn[k] + coef<Real>(force_, k) * ms[k]);
    } else {
      QS_LBM_UNROLL
      for (int k = 0; k < Q; ++k) dm[k] = -coef<Real>(relax_, k) * mn[k];
    }
    mrt_detail::add_from_moments(dm, f);
  }

 private:
  // Per moment k, s_k / |row k|^2 and (1 - s_k/2) / |row k|^2, in both precisions.
  struct Coef {
    double d[19];
    float f[19];
  };
  Coef relax_{}, force_{};
  template <class Real>
  static Real coef(const Coef& c, int k) {
    if constexpr (std::is_same_v<Real, float>) return c.f[k];
    else return Real(c.d[k]);
  }
};

}  // namespace qs::lbm::collision
