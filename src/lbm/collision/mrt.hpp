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
}  // namespace mrt_detail

struct Mrt {
  static constexpr SchemeInfo info{"collision", "mrt",
                                   "moments of d'Humieres' D3Q19 basis relax at s: shear 1/tau, energy 1/bulk_tau, "
                                   "eps/pi 1.4, q 1.2, m 1.98; Guo forcing in moment space",
                                   "d'Humieres et al. 2002, doi:10.1098/rsta.2001.1955",
                                   "2; halfway wall slip as TRT with Lambda = 0.0871 (tau - 1/2) (tau-dependent)",
                                   "about 2-3x the cost of BGK per node; bulk viscosity set by lattice.bulk_tau"};
  static constexpr double kEps = 1.4, kQ = 1.2, kPi = 1.4, kM = 1.98;  // d'Humieres et al. 2002, Eq. (3.7)
  double s[19];
  explicit Mrt(const CollisionParams& p) {
    const double sn = 1.0 / p.tau, se = 1.0 / p.bulk_tau;
    // Conserved moments (rho, j) get 0: their non-equilibrium part is -F/2 (Guo's half-force
    // shift) and (1 - 0/2) F adds the whole force, as in BGK.
    const double v[19] = {0, se, kEps, 0, kQ, 0, kQ, 0, kQ, sn, kPi, sn, kPi, sn, sn, sn, kM, kM, kM};
    for (int k = 0; k < 19; ++k) s[k] = v[k];
  }
  // The TRT-equivalent wall number of a plane channel (walls normal to x, flow along z): the odd
  // part of the crossing populations is 1/4 energy flux q_z and 3/4 m moments, so
  // Lambda = (tau - 1/2)[(1/s_q - 1/2)/4 + 3 (1/s_m - 1/2)/4] = 0.0871 (tau - 1/2);
  // tests/unit/lbm/test_mrt.cpp checks the slip it predicts to round-off.
  static double lambda(double tau) { return (tau - 0.5) * (0.25 * (1.0 / kQ - 0.5) + 0.75 * (1.0 / kM - 0.5)); }

  template <class Real, bool kForce>
  inline void collide(Real* f, Real rho, const Real u[3], const Real F[3]) const {
    using namespace d3q19;
    constexpr const auto& B = mrt_detail::kBasis;
    const Real usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    Real d[Q], src[Q];
    for (int q = 0; q < Q; ++q) {
      d[q] = f[q] - feq<Real>(q, rho, u, usq);
      if constexpr (kForce) {
        Real odd, even;
        guo_parts<Real>(q, u, F, odd, even);
        src[q] = odd + even;
      }
    }
    Real dm[Q];
    for (int k = 0; k < Q; ++k) {
      Real mn = 0, ms = 0;
      for (int q = 0; q < Q; ++q) {
        mn += Real(B.m[k][q]) * d[q];
        if constexpr (kForce) ms += Real(B.m[k][q]) * src[q];
      }
      const Real sk = Real(s[k]);
      dm[k] = -sk * mn;
      if constexpr (kForce) dm[k] += (Real(1) - Real(0.5) * sk) * ms;
      dm[k] *= Real(B.inv_norm[k]);
    }
    for (int q = 0; q < Q; ++q) {
      Real acc = 0;
      for (int k = 0; k < Q; ++k) acc += Real(B.m[k][q]) * dm[k];
      f[q] += acc;
    }
  }
};

}  // namespace qs::lbm::collision
